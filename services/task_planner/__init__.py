"""The task_planner service."""
