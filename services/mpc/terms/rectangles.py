"""Distances from points on the floor to rectangles: a wall's or a piece of furniture's
footprint, (cx, cy) its centre (m), yaw its heading (rad), (hx, hy) its half sizes (m).

The symbolic one is signed: outside, the distance, smoothed by 1e-6 m^2 under the root so
that its derivative exists on the boundary; inside, less the depth to the nearest side (a
point inside used to read 1 mm with no gradient, so nothing pushed a sphere out)."""

from __future__ import annotations

import casadi as ca
import numpy as np

from services.mpc.terms.prediction import FAR

__all__ = [
    "FAR_RECTANGLE",
    "box_distance",
    "clearance_weights",
    "rectangle_distance",
    "reference_clearance",
    "reference_sphere_weights",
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


def box_distance(boxes: np.ndarray, points: np.ndarray) -> np.ndarray:
    """(T, count): distance (m) from the nearest of ``points`` (T, n, 2) to each rectangle
    of ``boxes`` (count, 5)."""
    out = np.empty((points.shape[0], boxes.shape[0]))
    for j, (cx, cy, yaw, hx, hy) in enumerate(boxes):
        c, s = np.cos(yaw), np.sin(yaw)
        dx, dy = points[..., 0] - cx, points[..., 1] - cy
        lx, ly = c * dx + s * dy, -s * dx + c * dy
        d = np.hypot(np.maximum(np.abs(lx) - hx, 0), np.maximum(np.abs(ly) - hy, 0))
        out[:, j] = d.min(axis=1)
    return out


def reference_clearance(boxes: np.ndarray, base_refs: np.ndarray, spheres: list) -> np.ndarray:
    """(T, count): the clearance (m) the reference keeps from each rectangle, the distance of
    its nearest base sphere's centre less the largest radius, at each stage's base pose
    ``base_refs`` (T, 3: x, y, theta)."""
    c, s = np.cos(base_refs[:, 2]), np.sin(base_refs[:, 2])
    pts, radii = [], []
    for sp in spheres:
        pts.append(
            np.stack(
                [
                    base_refs[:, 0] + c * sp.center[0] - s * sp.center[1],
                    base_refs[:, 1] + s * sp.center[0] + c * sp.center[1],
                ],
                axis=1,
            )
        )
        radii.append(sp.radius)
    points = np.stack(pts, axis=1)  # (T, n, 2)
    return box_distance(boxes, points) - max(radii)


def clearance_weights(
    boxes: np.ndarray, base_refs: np.ndarray, spheres: list, near: float = 0.12, full: float = 0.3
) -> np.ndarray:
    """(T, count) weights in [0, 1]: 0 where the reference's base spheres come within
    ``near`` (m) of a rectangle (less their radius), 1 beyond ``full`` (m). Where the plan
    itself runs that close, its own clearance governs; a barrier would only hold the robot
    off its goal."""
    clearance = reference_clearance(boxes, base_refs, spheres)
    return np.clip((clearance - near) / (full - near), 0.0, 1.0)


def reference_sphere_weights(
    boxes: np.ndarray,
    robot,
    z_ref: np.ndarray,
    near: float,
    full: float,
    every: int = 10,
) -> np.ndarray:
    """(T, count) weights in [0, 1] as :func:`clearance_weights`, from all the robot's spheres
    (arm and gripper too) at the reference's configurations ``z_ref`` (T, >= 9): 0 where any
    comes within ``near`` (m) of a rectangle, less its radius. The spheres are placed at every
    ``every``-th stage and each stage takes the least weight of the two placed around it (the
    forward kinematics of every stage would cost more than the solve)."""
    T = z_ref.shape[0]
    sampled = sorted({*range(0, T, every), T - 1})
    radii = robot.sphere_radii
    points = np.stack([robot.sphere_centers(z_ref[k, :9])[:, :2] for k in sampled])
    out = np.empty((len(sampled), boxes.shape[0]))
    for j, (cx, cy, yaw, hx, hy) in enumerate(boxes):
        c, s = np.cos(yaw), np.sin(yaw)
        dx, dy = points[..., 0] - cx, points[..., 1] - cy
        lx, ly = c * dx + s * dy, -s * dx + c * dy
        d = np.hypot(np.maximum(np.abs(lx) - hx, 0), np.maximum(np.abs(ly) - hy, 0)) - radii
        out[:, j] = d.min(axis=1)
    weights = np.clip((out - near) / (full - near), 0.0, 1.0)
    index = np.searchsorted(sampled, np.arange(T))  # the sample at or after each stage
    before = np.maximum(index - 1, 0)
    at = np.minimum(index, len(sampled) - 1)
    return np.minimum(weights[before], weights[at])
