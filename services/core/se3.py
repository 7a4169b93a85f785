"""Small rigid-transform helpers on top of pinocchio's SE3 (units: m, rad)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pinocchio as pin

__all__ = [
    "planar_se3",
    "pose_to_se3",
    "quat_xyzw",
    "rpy_se3",
    "se3_to_pose_lists",
    "yaw_of",
]


def rpy_se3(xyz: Sequence[float], rpy: Sequence[float] = (0.0, 0.0, 0.0)) -> pin.SE3:
    return pin.SE3(pin.rpy.rpyToMatrix(*map(float, rpy)), np.asarray(xyz, dtype=float))


def planar_se3(x: float, y: float, theta: float, z: float = 0.0) -> pin.SE3:
    return pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, float(theta)), np.array([x, y, z], dtype=float))


def quat_xyzw(rotation: np.ndarray) -> list[float]:
    q = pin.Quaternion(rotation)
    q.normalize()
    return [float(q.x), float(q.y), float(q.z), float(q.w)]


def pose_to_se3(position: Sequence[float], orientation: Sequence[float]) -> pin.SE3:
    """Position (m) and quaternion [x, y, z, w] to SE3."""
    x, y, z, w = (float(v) for v in orientation)
    quat = pin.Quaternion(w, x, y, z)
    quat.normalize()
    return pin.SE3(quat.matrix(), np.asarray(position, dtype=float))


def se3_to_pose_lists(placement: pin.SE3) -> tuple[list[float], list[float]]:
    return [float(v) for v in placement.translation], quat_xyzw(placement.rotation)


def yaw_of(rotation: np.ndarray) -> float:
    return float(np.arctan2(rotation[1, 0], rotation[0, 0]))
