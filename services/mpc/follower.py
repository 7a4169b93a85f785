"""Alg. 1's follower: in the place of an articulated object the base OCP leads (with Eq. 9's
attachment term), and the arm follows the planned TCP by resolved-rate control.

The TCP's twist V (world-aligned, m/s and rad/s) is the reference TCP's own motion over the
period (the feed-forward) plus ``gain`` of its error to the reference now per period; the arm's
rates are what makes the TCP move at V while the base moves at its predicted rate, by damped
least squares on the arm's Jacobian J_M, with the base's Jacobian J_B, drawn towards the last
period's rates qdot_b:

    qdot = (J_M' J_M + (lambda^2 + mu) I)^-1 (J_M' (V - J_B * base_rate) + mu qdot_b).

The TCP's error then shrinks by about (1 - gain) per period, and the command is a continuous
function of the state even where the reference's TCP is out of the arm's reach from where the
base is (the damping trades the error for bounded rates there). Differencing an IK solution
against the measured arm instead reversed the command at every tick whenever that IK did not
converge: in Fig. 5b the arm's rate swung between its limits (+-0.5 rad/s) from one tick to the
next for a third of the door's motion. When the rates would exceed the arm's limits, the
headroom says how much of the reference's pace the arm can keep, so that the reference slows
down instead of the grip lagging off the handle. Given ``obstacles``
(``MpcOptions.arm_dampers``), the arm's links near the object it leads are held off it by
velocity dampers (``arm_clearance``); where the arm cannot give what they ask within its
limits (the door it drags sweeps at the forearm faster than the forearm can leave), the
reference slows, and the door with it, to the fastest pace at which the arm can (the pace
is a variable of the dampers' QP).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from services.core.robot_model import BASE_DOF, ROBOT_DOF, RobotModel
from services.mpc.arm_clearance import ArmDampers, MovingShape, arm_dampers, solve_with_dampers

__all__ = ["FOLLOW_DAMPING", "FOLLOW_GAIN", "ArmFollow", "follow_arm"]

FOLLOW_GAIN = 0.4  # of the TCP's error removed per period
FOLLOW_DAMPING = 0.05  # lambda of the damped least squares (m, and rad at 1 m)
# mu ((m/rad)^2) of |qdot - qdot_before|^2: the rates the TCP barely sees (the elbow's) stay
# near the last period's instead of flipping between the dampers' answers from tick to tick
FOLLOW_SMOOTHING = 0.1


@dataclass(frozen=True)
class ArmFollow:
    """The arm's command for one period: joint rates (rad/s, within the limits) and the
    headroom in (0, 1], the fraction of the reference's pace the arm can keep."""

    rate: np.ndarray
    headroom: float


def _twist(a: pin.SE3, b: pin.SE3) -> np.ndarray:
    """The world-aligned displacement (m, rad) that takes pose ``a`` to pose ``b``."""
    return np.concatenate(
        [b.translation - a.translation, a.rotation @ pin.log3(a.rotation.T @ b.rotation)]
    )


def follow_arm(
    robot: RobotModel,
    base_now: np.ndarray,
    base_next: np.ndarray,
    z_ref_now: np.ndarray,
    z_ref_next: np.ndarray,
    arm_now: np.ndarray,
    limits: np.ndarray,
    dt: float,
    gain: float = FOLLOW_GAIN,
    obstacles: list[MovingShape] | None = None,
    dampers: ArmDampers | None = None,
    arm_rate_before: np.ndarray | None = None,
) -> ArmFollow:
    """The arm's rates (rad/s) for the period ``dt`` (s) from the base's pose now
    (``base_now``, x y theta) and predicted (``base_next``), the reference now and next (its
    first 9 coordinates), and the measured arm ``arm_now``; ``limits`` (rad/s) per joint.
    ``obstacles``: shapes the arm's links are held off (``arm_clearance``), e.g. the door
    being led, each with where it will be a period later. ``arm_rate_before``: the last
    period's rates (rad/s), which the rates are drawn towards by ``FOLLOW_SMOOTHING``."""
    ref_now = robot.tcp_pose(np.asarray(z_ref_now[:ROBOT_DOF]))
    ref_next = robot.tcp_pose(np.asarray(z_ref_next[:ROBOT_DOF]))
    q = np.concatenate([base_now, arm_now])
    pin.computeJointJacobians(robot.model, robot.data, q)
    pin.updateFramePlacements(robot.model, robot.data)
    tcp = robot.data.oMf[robot.tcp_frame]
    J = pin.getFrameJacobian(
        robot.model, robot.data, robot.tcp_frame, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
    )
    feed_forward, feedback = _twist(ref_now, ref_next) / dt, gain * _twist(tcp, ref_now) / dt
    base_rate = (np.asarray(base_next) - np.asarray(base_now)) / dt
    J_base, J_arm = J[:, :BASE_DOF], J[:, BASE_DOF:ROBOT_DOF]
    rhs = feed_forward + feedback - J_base @ base_rate
    previous = np.zeros(6) if arm_rate_before is None else np.asarray(arm_rate_before)
    normal = J_arm.T @ J_arm + (FOLLOW_DAMPING**2 + FOLLOW_SMOOTHING) * np.eye(6)
    rate = np.linalg.solve(normal, J_arm.T @ rhs + FOLLOW_SMOOTHING * previous)
    # scaled as a whole past the limits, not clipped joint by joint: the TCP keeps its direction
    excess = max(1.0, float(np.max(np.abs(rate) / limits)))
    rows = (
        arm_dampers(robot, obstacles, base_rate, dt, dampers or ArmDampers()) if obstacles else []
    )
    if not rows:
        return ArmFollow(rate / excess, 1.0 / excess)
    # the rates and the fastest pace of the reference (and of the door it drags) at which the
    # dampers hold, in one QP
    held_off, pace, _unmet = solve_with_dampers(
        normal,
        J_arm.T @ (rhs - feed_forward) + FOLLOW_SMOOTHING * previous,
        J_arm,
        feed_forward,
        rows,
        limits,
    )
    return ArmFollow(held_off, pace)
