"""A dense collision check of a timed path: continuous, not only at its samples."""

from __future__ import annotations

import numpy as np

from services.motion_planner.collisions import CollisionModel

__all__ = ["first_contact"]


class _Hit(Exception):
    """A dense check met a penetration."""


def first_contact(
    collisions: CollisionModel, positions: np.ndarray, dense_step: float = 0.015
) -> str | None:
    """The first contact along the whole timed path (a label and depth), or None if clear.

    Checks the path between its samples too, by conservative advancement: between samples
    i and j a pair's distance changes by at most w . L(i, j), where L is
    the per-joint path length from i to j and w the pair's sweep weights; the stretch is
    clear when d(i) + d(j) exceeds that. Stretches not proven clear are split, and a
    single step is subdivided down to ``dense_step``.
    """
    horizon = 0.5
    weights = collisions.sweep_weights
    travel = np.vstack(
        [np.zeros(positions.shape[1]), np.cumsum(np.abs(np.diff(positions, axis=0)), axis=0)]
    )
    # a contact the world started in (a released handle between the fingers) may stay,
    # but not deepen
    floor = np.minimum(collisions.pair_distances(positions[0], horizon) - 1e-3, 0.0)
    cache: dict[tuple[int, float], np.ndarray] = {}

    def at(i: int, t: float = 0.0) -> np.ndarray:
        key = (i, t)
        if key not in cache:
            x = positions[i] if t == 0.0 else positions[i] + t * (positions[i + 1] - positions[i])
            d = collisions.pair_distances(x, horizon) - floor
            if d.min() < 0.0:
                k = int(np.argmin(d))
                raise _Hit(f"{collisions.pairs[k].label} at {d[k] + floor[k]:.3f} m")
            cache[key] = d
        return cache[key]

    stack: list[tuple[int, float, int, float]] = []
    step = 16
    for i in range(0, len(positions) - 1, step):
        stack.append((i, 0.0, min(i + step, len(positions) - 1), 0.0))
    try:
        while stack:
            i, ti, j, tj = stack.pop()
            di, dj = at(i, ti), at(j, tj)
            xi = positions[i] + ti * (positions[min(i + 1, len(positions) - 1)] - positions[i])
            xj = positions[j] + tj * (positions[min(j + 1, len(positions) - 1)] - positions[j])
            if j > i + 1 or (j == i + 1 and ti == 0.0 and tj == 0.0):
                sweep = weights @ (travel[j] - travel[i])
            else:
                sweep = weights @ np.abs(xj - xi)
            if np.all(di + dj > sweep):
                continue
            if j - i >= 2:
                m = (i + j) // 2
                stack += [(i, ti, m, 0.0), (m, 0.0, j, tj)]
            elif np.abs(xj - xi).max() >= dense_step:
                # one step: subdivide the chord between the two samples
                if j == i + 1 and tj == 0.0:
                    j, tj = i, 1.0
                mid = (ti + tj) / 2
                stack += [(i, ti, i, mid), (i, mid, i, tj)]
    except _Hit as hit:
        return str(hit)
    return None
