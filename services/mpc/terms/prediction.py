"""Eq. 6: where the pedestrians will be over the horizon, at constant velocity up to the
room's walls, where a person stops."""

from __future__ import annotations

import numpy as np

from schemas import TrackedPedestrian
from services.core.clearance_grid import ClearanceGrid

__all__ = ["FAR", "predict_pedestrians"]

FAR = 1e3  # m: where an unused slot is put, out of every barrier's reach


def predict_pedestrians(
    peds: list[TrackedPedestrian],
    base: np.ndarray,
    times: np.ndarray,
    count: int,
    walls: ClearanceGrid | None = None,
) -> np.ndarray:
    """(len(times), count, 3): x, y (m) and radius (m) of the ``count`` pedestrians nearest
    the base, predicted at constant velocity (Eq. 6) at ``times`` (s from now).

    ``walls``: the clearance of the room's walls and bounds alone. A person is then predicted
    to stop where their cylinder would reach a wall (or, if nearer one now, come nearer than
    now). Walking on through it, a person by the wall was predicted to leave the room, and the
    detour led the robot into the corner where the person then stood (the encounters bench,
    household seed 8). Furniture does not stop a prediction: people walk round it."""
    out = np.tile(np.array([FAR, FAR, 0.25]), (len(times), count, 1))
    live = [p for p in peds if not p.stale]
    live.sort(key=lambda p: float(np.hypot(p.position[0] - base[0], p.position[1] - base[1])))
    for j, ped in enumerate(live[:count]):
        pos, vel = np.asarray(ped.position), np.asarray(ped.velocity)
        path = pos + np.outer(times, vel)
        if walls is not None and np.any(vel):
            room = walls.clearance_at(path)
            stopped = np.flatnonzero(room < min(ped.radius, room[0]))
            if stopped.size:
                path[stopped[0] :] = path[max(stopped[0] - 1, 0)]
        out[:, j, :2] = path
        out[:, j, 2] = ped.radius
    return out
