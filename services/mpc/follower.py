"""Alg. 1's follower: in the place of an articulated object the base OCP leads (with Eq. 9's
attachment term), and the arm follows by IK of the planned TCP at the predicted base pose.

Seeded at the planned arm posture, the IK stays on the plan's branch however the base moved
(a warm start from the current arm can drift across branches). The arm's rate is the IK's
step over one period; when it would exceed the arm's limits, the headroom says how much of
the reference's pace the arm can keep, so that the reference slows down instead of the grip
lagging off the handle.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from services.core.ik import IkOptions, solve_ik
from services.core.robot_model import BASE_DOF, ROBOT_DOF, RobotModel

__all__ = ["ArmFollow", "follow_arm"]

IK = IkOptions(max_iterations=30, damping=1e-4)


@dataclass(frozen=True)
class ArmFollow:
    """The arm's command for one period: joint rates (rad/s, within the limits) and the
    headroom in (0, 1], the fraction of the reference's pace the arm can keep."""

    rate: np.ndarray
    headroom: float


def follow_arm(
    robot: RobotModel,
    base_next: np.ndarray,
    z_ref_next: np.ndarray,
    arm_now: np.ndarray,
    limits: np.ndarray,
    dt: float,
) -> ArmFollow:
    """The arm's rates that bring the TCP to the reference's next TCP pose from the predicted
    next base pose ``base_next`` (x, y, theta), over one period ``dt`` (s); ``limits`` (rad/s)
    per joint."""
    target = robot.tcp_pose(z_ref_next[:ROBOT_DOF])
    q0 = np.concatenate([base_next, z_ref_next[BASE_DOF:ROBOT_DOF]])
    active = np.array([False] * BASE_DOF + [True] * (ROBOT_DOF - BASE_DOF))
    ik = solve_ik(robot.model, robot.data, robot.tcp_frame, target, q0, IK, active)
    rate = (ik.q[BASE_DOF:] - np.asarray(arm_now)) / dt
    excess = float(np.max(np.abs(rate) / limits))
    return ArmFollow(np.clip(rate, -limits, limits), 1.0 if excess <= 1.0 else 1.0 / excess)
