"""The reference the MPC tracks: a motion planner's trajectory, sampled at any time. (What
the other stage parameters are made of is with each term, in ``services/mpc/terms``.)"""

from __future__ import annotations

import numpy as np

from schemas import Trajectory

__all__ = ["Reference"]


class Reference:
    """A time-parameterized trajectory sampled at arbitrary times (held at its end)."""

    def __init__(self, trajectory: Trajectory) -> None:
        self.trajectory = trajectory
        self.times = np.asarray(trajectory.times)
        self.positions = np.asarray(trajectory.positions)
        self.velocities = np.asarray(trajectory.velocities)

    @property
    def duration(self) -> float:
        """The trajectory's duration (s)."""
        return float(self.times[-1])

    def at(self, t: np.ndarray | float) -> np.ndarray:
        """The reference state(s) at time(s) ``t`` (s), held at the ends; one row per time."""
        t = np.clip(np.atleast_1d(t), 0.0, self.duration)
        return np.stack([np.interp(t, self.times, col) for col in self.positions.T], axis=1)

    def velocity_at(self, t: float) -> np.ndarray:
        """The reference velocity at time ``t`` (s); zero after the end."""
        if t >= self.duration:
            return np.zeros(self.velocities.shape[1])
        return np.array([np.interp(t, self.times, col) for col in self.velocities.T])
