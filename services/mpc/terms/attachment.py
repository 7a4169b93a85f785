"""Eq. 9: the attachment term of the base-only OCP (Alg. 1), keeping the held handle within
the arm's reach: the base stays within ``ATTACH_BAND`` of its planned distance to the
planned TCP."""

from __future__ import annotations

import casadi as ca
import numpy as np

from services.core.robot_model import ROBOT_DOF
from services.mpc.options import MpcOptions
from services.mpc.terms.base import OcpTerm, StageSymbols, StageWorld

__all__ = ["ATTACH_BAND", "Attachment"]

ATTACH_BAND = 0.05  # m: Eq. 9 keeps the base within this of its planned distance to the handle


class Attachment(OcpTerm):
    """sqrt(Q_a) sqrt(f_a(d_up - d_a)) and sqrt(Q_a) sqrt(f_a(d_a - d_low)), d_a the base's
    distance to the handle (Eq. 9). Parameters: the handle's planned x, y (m), d_low, d_up."""

    name = "attachment"
    width = 4

    def __init__(self, opts: MpcOptions) -> None:
        self.weight, self.barrier = opts.q_attachment, opts.attachment_barrier

    def stage(self, s: StageSymbols) -> list[ca.SX]:
        hx, hy, d_low, d_up = s.p[0], s.p[1], s.p[2], s.p[3]
        da = ca.sqrt((s.z[0] - hx) ** 2 + (s.z[1] - hy) ** 2 + 1e-9)
        root = np.sqrt(self.weight)
        return [root * self.barrier.sqrt_of(d_up - da), root * self.barrier.sqrt_of(da - d_low)]

    def values(self, w: StageWorld) -> np.ndarray:
        refs = w.z_ref[:, :ROBOT_DOF]
        tcp_xy = np.array([w.robot.tcp_pose(x).translation[:2] for x in refs])
        d_ref = np.linalg.norm(refs[:, :2] - tcp_xy, axis=1)
        return np.column_stack([tcp_xy, d_ref - ATTACH_BAND, d_ref + ATTACH_BAND])
