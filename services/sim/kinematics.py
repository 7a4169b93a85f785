"""Base kinematics of Eq. 1, the clamping of velocity commands, and the acceleration bound.

The base command [vx, vy, wz] is in the base frame. Over a step of constant command the exact
motion is the exponential map of se(2), so the integration below has no discretisation error:
composing steps equals integrating the whole interval at once.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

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


def integrate_base(pose: np.ndarray, twist: np.ndarray, dt: float) -> np.ndarray:
    """World pose [x, y, theta] after ``dt`` s of constant base-frame twist [vx, vy, wz]."""
    x, y, theta = pose
    vx, vy, w = twist
    if abs(w) < 1e-9:
        c, s = np.cos(theta), np.sin(theta)
        return np.array([x + (c * vx - s * vy) * dt, y + (s * vx + c * vy) * dt, theta])
    t1 = theta + w * dt
    int_cos = (np.sin(t1) - np.sin(theta)) / w
    int_sin = (np.cos(theta) - np.cos(t1)) / w
    return np.array([x + vx * int_cos - vy * int_sin, y + vx * int_sin + vy * int_cos, t1])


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
