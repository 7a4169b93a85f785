"""Eq. 5-7: every sphere kept off each pedestrian's cylinder, predicted at constant velocity."""

from __future__ import annotations

import casadi as ca
import numpy as np

from schemas import TrackedPedestrian
from services.mpc.options import MpcOptions
from services.mpc.terms.base import BarrierSlots, StageSymbols, StageWorld

__all__ = ["FAR", "Pedestrians", "predict_pedestrians"]

FAR = 1e3  # m: where an unused slot is put, out of every barrier's reach


def predict_pedestrians(
    peds: list[TrackedPedestrian], base: np.ndarray, times: np.ndarray, count: int
) -> np.ndarray:
    """(len(times), count, 3): x, y (m) and radius (m) of the ``count`` pedestrians nearest
    the base, predicted at constant velocity (Eq. 6) at ``times`` (s from now)."""
    out = np.tile(np.array([FAR, FAR, 0.25]), (len(times), count, 1))
    live = [p for p in peds if not p.stale]
    live.sort(key=lambda p: float(np.hypot(p.position[0] - base[0], p.position[1] - base[1])))
    for j, ped in enumerate(live[:count]):
        pos, vel = np.asarray(ped.position), np.asarray(ped.velocity)
        out[:, j, :2] = pos + np.outer(times, vel)
        out[:, j, 2] = ped.radius
    return out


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
        predicted = predict_pedestrians(w.state.pedestrians, w.z, w.times - w.times[0], self.count)
        return predicted.reshape(w.stages, self.width)
