import sys

from services.mpc.node import MpcNode
from services.node import run_node

sys.exit(run_node(MpcNode))
