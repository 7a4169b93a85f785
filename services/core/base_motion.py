"""The omnidirectional base's motion (Eq. 1): a base-frame twist integrated over a step.

Over a step of constant twist [vx, vy, wz] the exact motion is the exponential map of se(2),
so :func:`integrate_base` has no discretisation error: composing steps equals integrating the
whole interval at once. The simulator moves the base with it, and the MPC predicts with it
where a replayed command takes the base.
"""

from __future__ import annotations

import numpy as np

__all__ = ["integrate_base"]


def integrate_base(pose: np.ndarray, twist: np.ndarray, dt: float) -> np.ndarray:
    """World pose [x, y, theta] (m, m, rad) after ``dt`` s of constant base-frame twist
    [vx, vy, wz] (m/s, m/s, rad/s)."""
    x, y, theta = pose
    vx, vy, w = twist
    if abs(w) < 1e-9:
        c, s = np.cos(theta), np.sin(theta)
        return np.array([x + (c * vx - s * vy) * dt, y + (s * vx + c * vy) * dt, theta])
    t1 = theta + w * dt
    int_cos = (np.sin(t1) - np.sin(theta)) / w
    int_sin = (np.cos(theta) - np.cos(t1)) / w
    return np.array([x + vx * int_cos - vy * int_sin, y + vx * int_sin + vy * int_cos, t1])
