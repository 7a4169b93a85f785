"""Whole turns of the arm's joints: a revolute joint whose range spans more than a turn (the
UR5e's are +-2 pi but the elbow's) reaches the same pose at q and q +- 2 pi. The goal IK ends
wherever its iterations took it, and a posture such as the tuck is written once; the path
between two of them is shortest with each joint at the turn nearest where it comes from.
"""

from __future__ import annotations

import numpy as np

from services.core.robot_model import BASE_DOF, ROBOT_DOF

__all__ = ["nearest_turns"]

TURN = 2.0 * np.pi
MAX_TURNS = 2  # a range of +-2 pi holds a pose at most three ways


def nearest_turns(
    x: np.ndarray, reference: np.ndarray, lower: np.ndarray, upper: np.ndarray
) -> np.ndarray:
    """``x`` with each arm joint moved by the whole turns (2 pi k rad) that bring it nearest
    ``reference`` within ``[lower, upper]``: the same pose of every link. The base and an
    object's joint are left as they are."""
    out = np.array(x, dtype=float)
    arm = slice(BASE_DOF, ROBOT_DOF)
    q, ref = out[arm].copy(), np.asarray(reference, dtype=float)[arm]
    lo, hi = np.asarray(lower)[arm], np.asarray(upper)[arm]
    best = q.copy()
    for k in range(-MAX_TURNS, MAX_TURNS + 1):
        moved = q + k * TURN
        better = (moved >= lo) & (moved <= hi) & (np.abs(moved - ref) < np.abs(best - ref))
        best = np.where(better, moved, best)
    out[arm] = best
    return out
