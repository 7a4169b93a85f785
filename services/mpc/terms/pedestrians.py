"""Eq. 5-7: every sphere kept off each pedestrian's cylinder, as ``prediction.py`` predicts
them."""

from __future__ import annotations

import casadi as ca
import numpy as np

from services.mpc.options import MpcOptions
from services.mpc.terms.base import BarrierSlots, StageSymbols, StageWorld

__all__ = ["Pedestrians"]


class Pedestrians(BarrierSlots):
    """sqrt(Q_p) sqrt(f_d(d)) for each sphere and pedestrian, d = |c_xy - r_o| - r - r_o's
    radius (Eq. 5, 7). Parameters: (x, y, radius) per pedestrian slot."""

    name = "pedestrians"

    per_slot = 3

    def __init__(self, opts: MpcOptions) -> None:
        super().__init__(opts.max_pedestrians, opts.q_pedestrian, opts.pedestrian_barrier)

    def stage(self, s: StageSymbols) -> list[ca.SX]:
        out = []
        for px, py, pr in self.slots(s.p):
            for k, r in enumerate(s.radii):
                d = ca.sqrt((s.centres[0, k] - px) ** 2 + (s.centres[1, k] - py) ** 2 + 1e-9)
                out.append(np.sqrt(self.weight) * self.barrier.sqrt_of(d - r - pr))
        return out

    def values(self, w: StageWorld) -> np.ndarray:
        return w.people[:, : self.count].reshape(w.stages, self.width)
