"""Grasp frames: where the TCP goes to take a handle or a can (TCP z = approach direction,
TCP y = the fingers' closing direction)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

__all__ = ["APPROACH_DISTANCE", "handle_grasps", "side_grasps"]

APPROACH_DISTANCE = 0.10  # m: the pre-grasp stands this far back along the approach


def _frame(x_axis: np.ndarray, z_axis: np.ndarray) -> np.ndarray:
    y_axis = np.cross(z_axis, x_axis)
    return np.column_stack([x_axis, y_axis, z_axis])


def handle_grasps() -> list[pin.SE3]:
    """TCP poses in a vertical bar handle's frame: approach along -x of the door (into it),
    fingers across the bar; two candidates, one per sense of the wrist."""
    z = np.array([-1.0, 0.0, 0.0])
    return [pin.SE3(_frame(np.array([0, 0, s]), z), np.zeros(3)) for s in (1.0, -1.0)]


def side_grasps(n_yaw: int = 12) -> list[pin.SE3]:
    """TCP poses in an upright can's frame: horizontal approaches every 360/n_yaw degrees,
    fingers horizontal; for each yaw both senses of the wrist."""
    out = []
    for k in range(n_yaw):
        yaw = 2 * np.pi * k / n_yaw
        z = np.array([np.cos(yaw), np.sin(yaw), 0.0])
        for s in (-1.0, 1.0):
            out.append(pin.SE3(_frame(np.array([0, 0, s]), z), np.zeros(3)))
    return out
