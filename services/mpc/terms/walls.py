"""Eq. 8: every sphere kept on the room's side of the nearest walls' planes."""

from __future__ import annotations

import casadi as ca
import numpy as np

from services.core.scene import Scene
from services.mpc.options import MpcOptions
from services.mpc.terms.base import BarrierSlots, StageSymbols, StageWorld
from services.mpc.terms.pedestrians import FAR

__all__ = ["Walls", "wall_planes"]


def wall_planes(scene: Scene, base: np.ndarray, count: int) -> np.ndarray:
    """(count, 3): n_x, n_y, c of the faces of the ``count`` walls nearest the base (n into
    the room, so that a point p is n . p - c (m) inside)."""
    planes = []
    for wall in scene.walls:
        point, normal = wall.plane(scene.room_center)
        planes.append((float(normal @ (base[:2] - point)), normal, float(normal @ point)))
    planes.sort(key=lambda p: p[0])
    out = np.tile(np.array([1.0, 0.0, -FAR]), (count, 1))
    for j, (_, n, c) in enumerate(planes[:count]):
        out[j] = [n[0], n[1], c]
    return out


class Walls(BarrierSlots):
    """sqrt(Q_pi) sqrt(f_d(n . c - c0 - r)) for each sphere and wall plane (Eq. 8).
    Parameters: (n_x, n_y, c) per wall slot."""

    name = "walls"

    per_slot = 3

    def __init__(self, opts: MpcOptions) -> None:
        super().__init__(opts.max_walls, opts.q_planar, opts.wall_barrier)

    def stage(self, s: StageSymbols) -> list[ca.SX]:
        out = []
        for nx, ny, c0 in self.slots(s.p):
            for k, r in enumerate(s.radii):
                d = nx * s.centres[0, k] + ny * s.centres[1, k] - c0 - r
                out.append(np.sqrt(self.weight) * self.barrier.sqrt_of(d))
        return out

    def values(self, w: StageWorld) -> np.ndarray:
        planes = wall_planes(w.scene, w.z, self.count).ravel()
        return np.tile(planes, (w.stages, 1))
