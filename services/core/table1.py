"""Table I of the paper: the robot's velocity limits, defined once for every service.

The simulator clamps to them, the motion planner times its trajectories under them, the MPC
bounds its inputs by them. Units: m/s for the base's x and y (in the base frame), rad/s for
the base's heading and for each arm joint (the paper's "maximum angular velocity").
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["TABLE_I", "TableI"]


@dataclass(frozen=True)
class TableI:
    linear_pick: float = 0.8  # m/s, "maximum linear velocity (pick)"
    linear_place: float = 0.5  # m/s, "maximum linear velocity (place)"
    angular: float = 0.5  # rad/s, "maximum angular velocity": heading and arm joints
    control_rate: float = 20.0  # Hz

    def velocities(self, linear: float) -> np.ndarray:
        """Per-coordinate limits of u = [vx, vy, wz, qdot_1..6] at base speed ``linear``."""
        return np.array([linear, linear] + [self.angular] * 7)


TABLE_I = TableI()
