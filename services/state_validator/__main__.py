import sys

from services.node import run_node
from services.state_validator.node import StateValidatorNode

sys.exit(run_node(StateValidatorNode))
