"""Base kinematics of Eq. 1 and the clamping of velocity commands.

The base command [vx, vy, wz] is in the base frame. Over a step of constant command the exact
motion is the exponential map of se(2), so the integration below has no discretisation error:
composing steps equals integrating the whole interval at once.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["CommandLimits", "clamp_command", "integrate_base"]


@dataclass(frozen=True)
class CommandLimits:
    """Table I limits: base linear (m/s per axis, base frame), angular (rad/s), arm (rad/s)."""

    linear: float = 0.8
    angular: float = 0.5
    arm: float = 0.5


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
