"""A reachability map of the arm: where its base may stand relative to a TCP goal.

For a goal's approach pitch (rad below horizontal) and height above the floor (m), the
horizontal distances from the arm's base at which IK of the arm alone (the base fixed, facing
the goal) reaches it, from any of the elbow-up postures. Base placements are drawn from these
distances instead of one annulus for every goal: a grasp from above a desk is reachable only
from closer than a grasp from the side of a low table (Zacharias et al., capability maps).

Each (pitch, height) cell is computed the first time a goal needs it (about 17 IK solves per
posture) and kept for the planner's life.
"""

from __future__ import annotations

import functools

import numpy as np
import pinocchio as pin

from services.core.ik import IkOptions, solve_ik
from services.core.robot_model import BASE_DOF, ROBOT_DOF, RobotModel
from services.motion_planner.goal_ik import ARM_MOUNT_X, ARM_POSTURES, DEFAULT_ANNULUS

__all__ = ["ReachabilityMap", "reachability_of"]

REACH_MARGIN = 0.05  # m kept inside the farthest reachable distance
_IK = IkOptions(max_iterations=120, damping=1e-4, position_tolerance=1e-3, rotation_tolerance=1e-2)


class ReachabilityMap:
    """Reachable horizontal distances (m) from the arm's base, per (pitch, height) cell."""

    def __init__(
        self,
        robot: RobotModel,
        pitch_step: float = np.pi / 8,  # rad
        height_step: float = 0.1,  # m
        radii: np.ndarray | None = None,  # m, the distances tried
    ) -> None:
        self.robot = robot
        self.pitch_step, self.height_step = pitch_step, height_step
        self.radii = np.arange(0.2, 1.01, 0.05) if radii is None else np.asarray(radii, float)
        self._cells: dict[tuple[int, int], np.ndarray] = {}
        self._data = robot.model.createData()

    def reachable(self, pitch: float, height: float) -> np.ndarray:
        """The distances (m) of :attr:`radii` from which a TCP goal at ``height`` (m), approaching
        ``pitch`` rad below horizontal, is reached (empty if none)."""
        cell = (round(pitch / self.pitch_step), round(height / self.height_step))
        if cell not in self._cells:
            self._cells[cell] = self._compute(cell[0] * self.pitch_step, cell[1] * self.height_step)
        return self._cells[cell]

    def annulus(
        self, pitch: float, height: float, within: tuple[float, float] = DEFAULT_ANNULUS
    ) -> tuple[float, float]:
        """The distances (m) to sample the arm's base at for such a goal: ``within``, cut to
        the reachable ones less :data:`REACH_MARGIN` at the far end (IK at full stretch is
        singular); ``within`` itself where nothing is reachable (IK will say so)."""
        radii = self.reachable(pitch, height)
        if radii.size == 0:
            return within
        lo = max(within[0], float(radii.min()))
        hi = min(within[1], float(radii.max()) - REACH_MARGIN)
        return (lo, hi) if hi > lo else within

    def _compute(self, pitch: float, height: float) -> np.ndarray:
        robot = self.robot
        active = np.zeros(robot.nq, bool)
        active[BASE_DOF:ROBOT_DOF] = True
        # the approach along +x (the base's heading), tilted down; fingers horizontal
        z = np.array([np.cos(pitch), 0.0, -np.sin(pitch)])
        y = np.array([0.0, -1.0, 0.0])
        rotation = np.column_stack([np.cross(y, z), y, z])
        out = []
        for r in self.radii:
            target = pin.SE3(rotation, np.array([ARM_MOUNT_X + r, 0.0, height]))
            for arm in ARM_POSTURES:
                q0 = robot.q_of([0.0, 0.0, 0.0], arm)
                res = solve_ik(robot.model, self._data, robot.tcp_frame, target, q0, _IK, active)
                if res.success:
                    out.append(r)
                    break
        return np.array(out)


@functools.lru_cache(maxsize=4)
def reachability_of(robot: RobotModel) -> ReachabilityMap:
    """The reachability map of ``robot``, one per robot model (its cells fill as used)."""
    return ReachabilityMap(robot)
