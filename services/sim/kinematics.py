"""The clamping of velocity commands and the acceleration bound; the base's motion (Eq. 1,
:func:`services.core.base_motion.integrate_base`) is re-exported here for the simulator.

The base command [vx, vy, wz] is in the base frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from services.core.base_motion import integrate_base
from services.core.table1 import TABLE_I

__all__ = ["CommandLimits", "clamp_command", "integrate_base", "ramp_towards"]


@dataclass(frozen=True)
class CommandLimits:
    """Table I limits: base linear (m/s per axis, base frame), angular (rad/s), arm (rad/s);
    and the drives' acceleration bounds (m/s^2, rad/s^2), which the paper does not give.

    The acceleration bounds are twice the MPC's own (``MpcOptions``): a command from the
    controller is reached within half a control period, and anything else that asks for a
    jump (a cold start, another publisher, a stop) is ramped as a real base and arm would."""

    linear: float = TABLE_I.linear_pick
    angular: float = TABLE_I.angular
    arm: float = TABLE_I.angular
    linear_acceleration: float = 5.0
    angular_acceleration: float = 8.0
    arm_acceleration: float = 16.0

    def acceleration(self) -> np.ndarray:
        """Per-DoF bound [ax, ay, alpha, arm x 6]."""
        return np.array(
            [self.linear_acceleration] * 2
            + [self.angular_acceleration]
            + [self.arm_acceleration] * 6
        )


def clamp_command(
    base: np.ndarray, arm: np.ndarray, limits: CommandLimits
) -> tuple[np.ndarray, np.ndarray, list[str]]:
    """Clamp each component to its limit; return the clamped command and what was clamped."""
    bound = np.array([limits.linear, limits.linear, limits.angular])
    base_c = np.clip(base, -bound, bound)
    arm_c = np.clip(arm, -limits.arm, limits.arm)
    names = ["vx", "vy", "wz"]
    clamped = [names[i] for i in np.flatnonzero(base_c != base)]
    clamped += [f"arm{i + 1}" for i in np.flatnonzero(arm_c != arm)]
    return base_c, arm_c, clamped


def ramp_towards(velocity: np.ndarray, target: np.ndarray, max_change: np.ndarray) -> np.ndarray:
    """``velocity`` moved towards ``target`` by at most ``max_change`` per component."""
    return velocity + np.clip(target - velocity, -max_change, max_change)
