import sys

from services.node import run_node
from services.sim.node import SimNode

sys.exit(run_node(SimNode))
