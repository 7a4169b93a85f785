"""Distances from points on the floor to rectangles: a wall's or a piece of furniture's
footprint, (cx, cy) its centre (m), yaw its heading (rad), (hx, hy) its half sizes (m).

The symbolic one is signed: outside, the distance, smoothed by 1e-6 m^2 under the root so
that its derivative exists on the boundary; inside, less the depth to the nearest side (a
point inside used to read 1 mm with no gradient, so nothing pushed a sphere out)."""

from __future__ import annotations

from typing import TYPE_CHECKING

import casadi as ca
import numpy as np

from services.mpc.terms.prediction import FAR

if TYPE_CHECKING:
    from services.mpc.detour import BaseBody

__all__ = [
    "FAR_RECTANGLE",
    "box_distance",
    "fade",
    "rectangle_distance",
    "reference_clearance",
    "reference_sphere_weights",
    "stage_clearance",
]

FAR_RECTANGLE = np.array([FAR, FAR, 0.0, 0.1, 0.1])  # an empty slot: nothing within reach


def rectangle_distance(cx, cy, yaw, hx, hy, px, py) -> ca.SX:
    """Signed distance (m) from (px, py) to the rectangle (negative inside), as a casadi
    expression."""
    c, s = ca.cos(yaw), ca.sin(yaw)
    dx, dy = px - cx, py - cy
    lx, ly = c * dx + s * dy, -s * dx + c * dy
    ex, ey = ca.fabs(lx) - hx, ca.fabs(ly) - hy
    ox, oy = ca.fmax(ex, 0), ca.fmax(ey, 0)
    return ca.sqrt(ox**2 + oy**2 + 1e-6) + ca.fmin(ca.fmax(ex, ey), 0)


def _outside(cx, cy, yaw, hx, hy, px, py) -> np.ndarray:
    """Distance (m, 0 inside) from (px, py) to the rectangles, all arguments broadcast."""
    c, s = np.cos(yaw), np.sin(yaw)
    dx, dy = px - cx, py - cy
    lx, ly = c * dx + s * dy, -s * dx + c * dy
    return np.hypot(np.maximum(np.abs(lx) - hx, 0.0), np.maximum(np.abs(ly) - hy, 0.0))


def _to_points(boxes: np.ndarray, points: np.ndarray) -> np.ndarray:
    """(..., count): the distance from each of ``points`` (..., 2) to each of ``boxes``
    (count, 5), every pair in one broadcast (a box at a time cost a fifth of an MPC tick's
    parameters)."""
    cx, cy, yaw, hx, hy = np.asarray(boxes, float).T
    return _outside(cx, cy, yaw, hx, hy, points[..., 0, None], points[..., 1, None])


def box_distance(boxes: np.ndarray, points: np.ndarray) -> np.ndarray:
    """(T, count): distance (m) from the nearest of ``points`` (T, n, 2) to each rectangle
    of ``boxes`` (count, 5)."""
    return _to_points(boxes, points).min(axis=1)


def reference_clearance(boxes: np.ndarray, base_refs: np.ndarray, body: BaseBody) -> np.ndarray:
    """(T, count): the clearance (m) the reference keeps from each rectangle, the distance of
    its nearest base sphere's centre less the largest radius, at each stage's base pose
    ``base_refs`` (T, 3: x, y, theta); ``body``: the base's spheres."""
    x, y = body.points(base_refs[:, :2], base_refs[:, 2])
    return box_distance(boxes, np.stack([x, y], axis=2)) - body.radii.max()


def stage_clearance(boxes: np.ndarray, base_refs: np.ndarray, body: BaseBody) -> np.ndarray:
    """(T,): as :func:`reference_clearance`, with stage k's own rectangle ``boxes[k]`` (T, 5):
    a held door's footprint at each stage against the base at that stage."""
    x, y = body.points(base_refs[:, :2], base_refs[:, 2])
    cx, cy, yaw, hx, hy = (column[:, None] for column in np.asarray(boxes, float).T)
    return _outside(cx, cy, yaw, hx, hy, x, y).min(axis=1) - body.radii.max()


def fade(clearance: np.ndarray, near: float, full: float) -> np.ndarray:
    """Weights in [0, 1] of clearances (m): 0 where the reference comes within ``near`` of a
    rectangle, 1 beyond ``full``. Where the plan itself runs that close, its own clearance
    governs; a barrier would only hold the robot off its goal."""
    return np.clip((clearance - near) / (full - near), 0.0, 1.0)


def reference_sphere_weights(
    boxes: np.ndarray,
    robot,
    z_ref: np.ndarray,
    near: float,
    full: float,
    every: int = 10,
) -> np.ndarray:
    """(T, count) weights in [0, 1] as :func:`fade`'s, from all the robot's spheres
    (arm and gripper too) at the reference's configurations ``z_ref`` (T, >= 9): 0 where any
    comes within ``near`` (m) of a rectangle, less its radius. The spheres are placed at every
    ``every``-th stage and each stage takes the least weight of the two placed around it (the
    forward kinematics of every stage would cost more than the solve)."""
    T = z_ref.shape[0]
    sampled = sorted({*range(0, T, every), T - 1})
    radii = robot.sphere_radii
    points = np.stack([robot.sphere_centers(z_ref[k, :9])[:, :2] for k in sampled])
    out = (_to_points(boxes, points) - radii[:, None]).min(axis=1)  # (samples, count)
    weights = fade(out, near, full)
    index = np.searchsorted(sampled, np.arange(T))  # the sample at or after each stage
    before = np.maximum(index - 1, 0)
    at = np.minimum(index, len(sampled) - 1)
    return np.minimum(weights[before], weights[at])
