"""The motion_planner service."""
