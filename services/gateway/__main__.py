import sys

from services.gateway.node import GatewayNode
from services.node import run_node

sys.exit(run_node(GatewayNode))
