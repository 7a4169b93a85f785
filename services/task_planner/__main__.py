import sys

from services.node import run_node
from services.task_planner.node import TaskPlannerNode

sys.exit(run_node(TaskPlannerNode))
