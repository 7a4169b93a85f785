import sys

from services.node import run_node
from services.perception.node import PerceptionNode

sys.exit(run_node(PerceptionNode))
