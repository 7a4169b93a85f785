"""Eq. 4: tracking the reference and smooth inputs; the terminal term at the horizon's end."""

from __future__ import annotations

import casadi as ca
import numpy as np

from services.mpc.options import MpcOptions
from services.mpc.terms.base import OcpTerm, StageSymbols, StageWorld

__all__ = ["Tracking"]


class Tracking(OcpTerm):
    """sqrt(Q_z) (z - z_ref) and sqrt(Q_du) (u - u_prev) at each stage; sqrt(Q_N) (z - z_ref)
    at the last. Parameters: z_ref (nz)."""

    name = "tracking"

    def __init__(self, opts: MpcOptions, nz: int) -> None:
        self.width = nz
        o = opts
        self.q_z = np.array([o.q_position, o.q_position, o.q_heading] + [o.q_arm] * (nz - 3))
        self.q_du = np.array([o.q_du_linear, o.q_du_linear] + [o.q_du_angular] * (nz - 2))
        self.q_terminal = o.q_terminal

    def stage(self, s: StageSymbols) -> list[ca.SX]:
        return [np.sqrt(self.q_z) * (s.z - s.p), np.sqrt(self.q_du) * (s.u - s.u_prev)]

    def terminal(self, s: StageSymbols) -> list[ca.SX]:
        return [np.sqrt(self.q_terminal) * (s.z - s.p)]

    def values(self, w: StageWorld) -> np.ndarray:
        return w.z_ref[:, : self.width]
