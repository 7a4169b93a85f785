"""A 2-D grid search for the base: the seed of the optimizer's base path around furniture.

The optimizer only refines a path locally; seeding it with a straight line through a table
would ask it to push the base out sideways through a wall of penetrations. An A* over a
0.1 m occupancy grid of the scene's footprints (inflated by the base's radius) gives it a
path in the right homotopy class.
"""

from __future__ import annotations

import heapq

import numpy as np

from services.core.scene import CollisionShape

__all__ = ["plan_base_path"]

CELL = 0.1  # m


def _footprints(shapes: list[CollisionShape], z_max: float) -> list[tuple[np.ndarray, np.ndarray]]:
    """World xy AABBs of the shapes that reach below ``z_max`` (m)."""
    boxes = []
    for s in shapes:
        shape = s.shape
        shape.computeLocalAABB()
        lo, hi = np.array(shape.aabb_local.min_), np.array(shape.aabb_local.max_)
        corners = np.array(
            [[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]
        )
        world = corners @ s.placement.rotation.T + s.placement.translation
        if world[:, 2].min() > z_max:
            continue
        boxes.append((world[:, :2].min(axis=0), world[:, :2].max(axis=0)))
    return boxes


def plan_base_path(
    shapes: list[CollisionShape],
    bounds: tuple[np.ndarray, np.ndarray],
    start: np.ndarray,
    goal: np.ndarray,
    radius: float = 0.6,
    z_max: float = 0.6,
) -> list[np.ndarray]:
    """Waypoints (xy, m) from ``start`` to ``goal`` keeping ``radius`` from footprints.

    Cells within ``radius`` of the start and the goal are freed (the robot may start near
    furniture). Falls back to the straight segment when no path exists.
    """
    lo, hi = bounds
    nx, ny = int(np.ceil((hi[0] - lo[0]) / CELL)) + 1, int(np.ceil((hi[1] - lo[1]) / CELL)) + 1
    xs = lo[0] + CELL * np.arange(nx)
    ys = lo[1] + CELL * np.arange(ny)
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    blocked = np.zeros((nx, ny), bool)
    for bmin, bmax in _footprints(shapes, z_max):
        dx = np.maximum(np.maximum(bmin[0] - gx, gx - bmax[0]), 0)
        dy = np.maximum(np.maximum(bmin[1] - gy, gy - bmax[1]), 0)
        blocked |= np.hypot(dx, dy) < radius
    for p in (start, goal):
        blocked &= np.hypot(gx - p[0], gy - p[1]) > radius

    def cell(p: np.ndarray) -> tuple[int, int]:
        return (
            int(np.clip(round((p[0] - lo[0]) / CELL), 0, nx - 1)),
            int(np.clip(round((p[1] - lo[1]) / CELL), 0, ny - 1)),
        )

    s, g = cell(start), cell(goal)
    moves = [
        (dx, dy, float(np.hypot(dx, dy))) for dx in (-1, 0, 1) for dy in (-1, 0, 1) if dx or dy
    ]
    best = {s: 0.0}
    parent: dict[tuple[int, int], tuple[int, int]] = {}
    frontier = [(0.0, s)]
    while frontier:
        _, c = heapq.heappop(frontier)
        if c == g:
            break
        for dx, dy, step in moves:
            n = (c[0] + dx, c[1] + dy)
            if not (0 <= n[0] < nx and 0 <= n[1] < ny) or blocked[n]:
                continue
            cost = best[c] + step
            if cost < best.get(n, np.inf):
                best[n] = cost
                parent[n] = c
                h = float(np.hypot(n[0] - g[0], n[1] - g[1]))
                heapq.heappush(frontier, (cost + h, n))
    if g not in best:
        return [np.asarray(start, float), np.asarray(goal, float)]
    cells = [g]
    while cells[-1] != s:
        cells.append(parent[cells[-1]])
    cells.reverse()
    pts = [np.asarray(start, float)]
    pts += [np.array([xs[i], ys[j]]) for i, j in cells[1:-1]]
    pts.append(np.asarray(goal, float))
    return _shortcut(pts, blocked, lo)


def _shortcut(pts: list[np.ndarray], blocked: np.ndarray, lo: np.ndarray) -> list[np.ndarray]:
    """Drop waypoints whose neighbours see each other across free cells."""

    def free(a: np.ndarray, b: np.ndarray) -> bool:
        n = max(2, int(np.linalg.norm(b - a) / (CELL / 2)))
        for t in np.linspace(0, 1, n):
            p = a + t * (b - a)
            i, j = round((p[0] - lo[0]) / CELL), round((p[1] - lo[1]) / CELL)
            if 0 <= i < blocked.shape[0] and 0 <= j < blocked.shape[1] and blocked[i, j]:
                return False
        return True

    out = [pts[0]]
    i = 0
    while i < len(pts) - 1:
        j = len(pts) - 1
        while j > i + 1 and not free(pts[i], pts[j]):
            j -= 1
        out.append(pts[j])
        i = j
    return out
