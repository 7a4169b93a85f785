"""The motion_planner node (not yet built: it only announces its health)."""

from __future__ import annotations

from services.node import Node


class MotionPlannerNode(Node):
    name = "motion_planner"
