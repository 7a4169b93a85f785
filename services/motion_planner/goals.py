"""Goal terms of an action on the VKC: what must hold at the last waypoint (and before it).

- pick: the TCP at a grasp of the attachable link, after a pre-grasp on the approach line;
- place (rigid): the carried object upright at a placement on the support or in the container,
  after a pre-place above it;
- place (articulated): the object's joint at its target (open or closed); the closure keeps
  the object's root at its world pose all along.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from services.motion_planner.kinematics import Kinematics

__all__ = ["FrameGoal", "GoalSet", "JointGoal", "residual", "residual_and_jacobian"]


@dataclass(frozen=True)
class FrameGoal:
    """A frame at a target: position (3 rows) and either full orientation (3) or upright (2)."""

    frame: int
    target: pin.SE3
    orientation: str = "full"  # "full" | "upright" | "none"

    @property
    def rows(self) -> int:
        """Residual rows of the term: 3 of position (m) and 3, 2 or 0 of orientation (rad)."""
        return 3 + {"full": 3, "upright": 2, "none": 0}[self.orientation]


@dataclass(frozen=True)
class JointGoal:
    """A coordinate of the chain's state at a value: ``index`` into x, ``value`` (m or rad)."""

    index: int  # index into x
    value: float

    rows: int = 1


@dataclass
class GoalSet:
    """Terms at the last waypoint, and at the pre-goal waypoint ``pre_index`` from the end."""

    final: list[FrameGoal | JointGoal]
    pre: list[FrameGoal | JointGoal]
    pre_index: int = 4
    closure: FrameGoal | None = None  # at every waypoint


def residual_and_jacobian(
    term: FrameGoal | JointGoal, kinematics: Kinematics
) -> tuple[np.ndarray, np.ndarray]:
    """Residual r(x) (m, rad) of ``term`` and dr/dx, at the configuration of ``kinematics``
    (computed with Jacobians; reading stale kinematics raises)."""
    x = kinematics.x
    if isinstance(term, JointGoal):
        J = np.zeros((1, kinematics.vkc.model.nv))
        J[0, term.index] = 1.0
        return np.array([x[term.index] - term.value]), J
    pose = kinematics.frame_pose(term.frame)
    Jw = kinematics.frame_jacobian(term.frame)
    res = [pose.translation - term.target.translation]
    jac = [Jw[:3]]
    if term.orientation == "full":
        err = pin.log3(term.target.rotation.T @ pose.rotation)
        res.append(err)
        jac.append(pin.Jlog3(term.target.rotation.T @ pose.rotation) @ pose.rotation.T @ Jw[3:])
    elif term.orientation == "upright":
        z = pose.rotation[:, 2]
        res.append(z[:2] - term.target.rotation[:2, 2])
        dz = -np.array([[0, -z[2], z[1]], [z[2], 0, -z[0]], [-z[1], z[0], 0]]) @ Jw[3:]
        jac.append(dz[:2])
    return np.concatenate(res), np.vstack(jac)


def residual(term: FrameGoal | JointGoal, kinematics: Kinematics) -> np.ndarray:
    """Residual r(x) (m, rad) of ``term`` at the configuration of ``kinematics``."""
    if isinstance(term, JointGoal):
        return np.array([kinematics.x[term.index] - term.value])
    pose = kinematics.frame_pose(term.frame)
    res = [pose.translation - term.target.translation]
    if term.orientation == "full":
        res.append(pin.log3(term.target.rotation.T @ pose.rotation))
    elif term.orientation == "upright":
        res.append(pose.rotation[:2, 2] - term.target.rotation[:2, 2])
    return np.concatenate(res)
