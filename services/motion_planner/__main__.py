import sys

from services.motion_planner.node import MotionPlannerNode
from services.node import run_node

sys.exit(run_node(MotionPlannerNode))
