"""The VKC's forward kinematics at one configuration, as a value that knows when it is stale.

Pinocchio keeps the results of a forward pass (placements, joint Jacobians) in one mutable
``Data``; a reader that assumes it holds "the configuration I computed last" silently reads
another configuration's numbers once anything else has used it. :class:`Kinematics` names that
assumption: it is returned by :meth:`Vkc.kinematics`, reads the chain's data only while it is
the chain's latest computation, and raises :class:`StaleKinematics` after that.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

if TYPE_CHECKING:
    from services.motion_planner.vkc import Vkc

__all__ = ["Kinematics", "StaleKinematics"]


class StaleKinematics(RuntimeError):
    """A :class:`Kinematics` was read after its chain computed another configuration."""

    def __init__(self, read: np.ndarray, current: np.ndarray | None) -> None:
        super().__init__(
            f"kinematics at x={np.round(read, 4).tolist()} read after the chain computed "
            f"x={None if current is None else np.round(current, 4).tolist()}"
        )
        self.read, self.current = read, current


@dataclass(frozen=True, eq=False)
class Kinematics:
    """Frame and geometry placements of the chain at ``x`` (nq), and, if ``jacobians``, the
    joint Jacobians (LOCAL_WORLD_ALIGNED: linear rows in m per unit of x, angular in rad)."""

    vkc: Vkc
    x: np.ndarray
    jacobians: bool

    def _data(self, jacobians: bool = False) -> pin.Data:
        if self.vkc.current_kinematics is not self:
            latest = self.vkc.current_kinematics
            raise StaleKinematics(self.x, None if latest is None else latest.x)
        if jacobians and not self.jacobians:
            raise ValueError("these kinematics were computed without Jacobians")
        return self.vkc.kinematics_data

    def frame_pose(self, frame: int) -> pin.SE3:
        """The world pose of ``frame``."""
        return self._data().oMf[frame].copy()

    def frame_jacobian(self, frame: int) -> np.ndarray:
        """d(frame twist)/dx, 6 x nv, LOCAL_WORLD_ALIGNED."""
        data = self._data(jacobians=True)
        return pin.getFrameJacobian(
            self.vkc.model, data, frame, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        )

    def joint_jacobian(self, joint: int) -> tuple[np.ndarray, np.ndarray]:
        """``joint``'s Jacobian (6 x nv, LOCAL_WORLD_ALIGNED: linear rows first; zeros for the
        world) and its origin in the world (m)."""
        data = self._data(jacobians=True)
        if joint == 0:
            return np.zeros((6, self.vkc.model.nv)), np.zeros(3)
        J = pin.getJointJacobian(
            self.vkc.model, data, joint, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        )
        return J, data.oMi[joint].translation.copy()

    def world_jacobian(self) -> np.ndarray:
        """The joints' motion axes in the world frame (6 x nv: linear rows first): column k is
        the twist, at the world's origin, of coordinate k's joint. A point p fixed to a body moves
        by J_v + [J_w] x p, over the columns of the joints that support the body."""
        return self._data(jacobians=True).J.copy()

    def geometry_data(self) -> pin.GeometryData:
        """The chain's geometry data, holding this configuration's geometry placements."""
        self._data()
        return self.vkc.geom_data
