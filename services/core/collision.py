"""Distances between coal shapes, with a cheap bounding-sphere broadphase in front of coal.

coal computes every exact distance; the broadphase only skips pairs whose bounding spheres are
farther apart than the query's range, which is most pairs in a room.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import coal
import numpy as np
import pinocchio as pin

if TYPE_CHECKING:
    from services.core.scene import CollisionShape

__all__ = [
    "DistanceResult",
    "ShapeBounds",
    "bounding_radius",
    "coal_distance",
    "distance_lower_bounds",
    "distance_result",
    "pair_distance",
    "to_coal",
    "unit_normals",
]


@dataclass(frozen=True)
class DistanceResult:
    """Signed distance (m; negative: penetration depth) and witness points in the world."""

    distance: float
    point_a: np.ndarray
    point_b: np.ndarray
    normal: np.ndarray  # unit, from b towards a


def to_coal(placement: pin.SE3) -> coal.Transform3s:
    return coal.Transform3s(placement.rotation, placement.translation)


def bounding_radius(shape: coal.CollisionGeometry) -> float:
    """Radius of a sphere about the shape's origin that contains it (m)."""
    if isinstance(shape, coal.Sphere):
        return float(shape.radius)
    if isinstance(shape, coal.Box):
        return float(np.linalg.norm(shape.halfSide))
    if isinstance(shape, coal.Cylinder | coal.Capsule):
        extra = shape.radius if isinstance(shape, coal.Capsule) else 0.0
        return float(np.hypot(shape.radius, shape.halfLength) + extra)
    shape.computeLocalAABB()
    aabb = shape.aabb_local
    return float(max(np.linalg.norm(aabb.min_), np.linalg.norm(aabb.max_)))


_REQUEST = coal.DistanceRequest()
_REQUEST.enable_signed_distance = True


def _unit_normal(normal: np.ndarray, gap: np.ndarray) -> np.ndarray:
    """``normal`` made unit; where it vanishes (coal gives none for some touching pairs), the
    unit ``gap`` (witness on a less witness on b), and +z where that vanishes too."""
    norm = math.sqrt(normal @ normal)
    if norm >= 1e-12:
        return normal / norm
    norm = math.sqrt(gap @ gap)
    return gap / norm if norm > 1e-12 else np.array([0.0, 0.0, 1.0])


def distance_result(result: coal.DistanceResult) -> DistanceResult:
    """Our view of coal's answer: the normal points from b to a (moving a along it separates)."""
    pa = np.array(result.getNearestPoint1())
    pb = np.array(result.getNearestPoint2())
    normal = _unit_normal(-np.array(result.normal), pa - pb)  # coal's points from a to b
    return DistanceResult(float(result.min_distance), pa, pb, normal)


def unit_normals(normals: np.ndarray, gaps: np.ndarray) -> np.ndarray:
    """``normals`` (k, 3) made unit, as :func:`distance_result` makes one (the same rule where
    a normal vanishes), all at once."""
    norms = np.sqrt((normals * normals).sum(axis=1))
    small = norms < 1e-12
    out = normals / np.where(small, 1.0, norms)[:, None]
    for k in np.flatnonzero(small) if small.any() else ():
        out[k] = _unit_normal(normals[k], gaps[k])
    return out


def coal_distance(
    shape_a: coal.CollisionGeometry,
    tf_a: coal.Transform3s,
    shape_b: coal.CollisionGeometry,
    tf_b: coal.Transform3s,
) -> DistanceResult:
    result = coal.DistanceResult()
    coal.distance(shape_a, tf_a, shape_b, tf_b, _REQUEST, result)
    return distance_result(result)


def pair_distance(
    shape_a: coal.CollisionGeometry,
    placement_a: pin.SE3,
    shape_b: coal.CollisionGeometry,
    placement_b: pin.SE3,
) -> DistanceResult:
    return coal_distance(shape_a, to_coal(placement_a), shape_b, to_coal(placement_b))


def distance_lower_bounds(points: np.ndarray, shapes: Sequence[CollisionShape]) -> np.ndarray:
    """Lower bounds (m) of the distance from each point to each shape, shapes x points: exact
    for a box or a cylinder, the shape's bounding sphere's for anything else
    (:class:`ShapeBounds`, made for these shapes)."""
    return ShapeBounds(shapes)(points)


class ShapeBounds:
    """:func:`distance_lower_bounds` for one set of shapes, their placements and sizes sorted
    by kind once: the simulator asks it for 20-40 shapes x 11 links every 5 ms step, and
    gathering them took two thirds of its time. A world that moves an object makes new
    shapes (``matches`` tells)."""

    def __init__(self, shapes: Sequence[CollisionShape]) -> None:
        self.shapes = list(shapes)
        self._origins = np.array([s.placement.translation for s in shapes]).reshape(-1, 3)
        self._rotations = np.array([s.placement.rotation for s in shapes]).reshape(-1, 3, 3)
        boxes, halves, cylinders, dims, others, radii = [], [], [], [], [], []
        for k, shape in enumerate(shapes):
            geometry = shape.shape
            if isinstance(geometry, coal.Box):
                boxes.append(k)
                halves.append(geometry.halfSide)
            elif isinstance(geometry, coal.Cylinder):
                cylinders.append(k)
                dims.append((geometry.radius, geometry.halfLength))
            else:
                others.append(k)
                radii.append(bounding_radius(geometry))
        self._boxes, self._halves = np.array(boxes, int), np.array(halves).reshape(-1, 1, 3)
        self._cylinders, self._dims = np.array(cylinders, int), np.array(dims).reshape(-1, 2)
        self._others, self._radii = np.array(others, int), np.array(radii).reshape(-1, 1)

    def matches(self, shapes: Sequence[CollisionShape]) -> bool:
        """Whether ``shapes`` are these very shapes, in this order."""
        return len(shapes) == len(self.shapes) and all(
            a is b for a, b in zip(shapes, self.shapes, strict=True)
        )

    def __call__(self, points: np.ndarray) -> np.ndarray:
        """The bounds (m), shapes x points, for ``points`` (n, 3, world frame)."""
        out = np.empty((len(self.shapes), len(points)))
        if not self.shapes:
            return out
        # R^T (p - o) for every shape and point
        local = np.matmul(points[None, :, :] - self._origins[:, None, :], self._rotations)
        if len(self._boxes):
            outside = np.maximum(np.abs(local[self._boxes]) - self._halves, 0.0)
            out[self._boxes] = np.sqrt(np.einsum("spi,spi->sp", outside, outside))
        if len(self._cylinders):
            at, size = local[self._cylinders], self._dims
            radial = np.maximum(np.hypot(at[..., 0], at[..., 1]) - size[:, :1], 0.0)
            axial = np.maximum(np.abs(at[..., 2]) - size[:, 1:], 0.0)
            out[self._cylinders] = np.hypot(radial, axial)
        if len(self._others):
            out[self._others] = np.linalg.norm(local[self._others], axis=2) - self._radii
        return out
