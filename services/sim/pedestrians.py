"""Pedestrians: vertical cylinders (r = 0.25 m, h = 2.0 m) moving in the plane."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = ["Pedestrian"]


@dataclass
class Pedestrian:
    """Constant velocity (Eq. 6), or along waypoints at ``speed`` (m/s), stopping at the last."""

    id: str
    position: np.ndarray
    velocity: np.ndarray
    radius: float = 0.25
    height: float = 2.0
    waypoints: list[np.ndarray] = field(default_factory=list)
    speed: float = 0.5

    def step(self, dt: float) -> None:
        if not self.waypoints:
            self.position = self.position + self.velocity * dt
            return
        remaining = dt
        while remaining > 0 and self.waypoints:
            target = self.waypoints[0]
            gap = target - self.position
            dist = float(np.linalg.norm(gap))
            if dist <= self.speed * remaining:
                self.position = target.copy()
                remaining -= dist / self.speed
                self.waypoints.pop(0)
                continue
            direction = gap / dist
            self.velocity = direction * self.speed
            self.position = self.position + self.velocity * remaining
            remaining = 0.0
        if not self.waypoints:
            self.velocity = np.zeros(2)
