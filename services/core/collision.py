"""Distances between coal shapes, with a cheap bounding-sphere broadphase in front of coal.

coal computes every exact distance; the broadphase only skips pairs whose bounding spheres are
farther apart than the query's range, which is most pairs in a room.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import coal
import numpy as np
import pinocchio as pin

__all__ = [
    "DistanceResult",
    "bounding_radius",
    "coal_distance",
    "distance_result",
    "pair_distance",
    "to_coal",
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


def distance_result(result: coal.DistanceResult) -> DistanceResult:
    """Our view of coal's answer: the normal points from b to a (moving a along it separates)."""
    pa = np.array(result.getNearestPoint1())
    pb = np.array(result.getNearestPoint2())
    normal = -np.array(result.normal)  # coal's normal points from a to b
    norm = math.sqrt(normal @ normal)
    if norm < 1e-12:
        gap = pa - pb
        norm = math.sqrt(gap @ gap)
        normal = gap / norm if norm > 1e-12 else np.array([0.0, 0.0, 1.0])
    else:
        normal = normal / norm
    return DistanceResult(float(result.min_distance), pa, pb, normal)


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
