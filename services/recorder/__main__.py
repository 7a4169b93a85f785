import sys

from services.node import run_node
from services.recorder.node import RecorderNode

sys.exit(run_node(RecorderNode))
