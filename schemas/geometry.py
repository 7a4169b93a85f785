"""Poses and vectors. Units: metres, radians; quaternions are [x, y, z, w]."""

from __future__ import annotations

import math
from typing import Annotated

from pydantic import AfterValidator, Field

from schemas.base import Message

__all__ = ["PHYSICAL", "Bounded", "Finite", "Pose", "Quaternion", "Vec2", "Vec3"]


PHYSICAL = 1e6  # no coordinate (m, rad) or velocity (m/s, rad/s) of a household is larger


def _finite(values: list[float]) -> list[float]:
    if not all(math.isfinite(v) for v in values):
        raise ValueError("all components must be finite numbers")
    if any(abs(v) > PHYSICAL for v in values):
        raise ValueError(f"every component must be within +-{PHYSICAL:g}")
    return values


def _unit_quaternion(q: list[float]) -> list[float]:
    norm = math.sqrt(sum(v * v for v in q))
    if not 0.9 < norm < 1.1:
        raise ValueError(f"quaternion must have unit norm, got norm {norm:.3f}")
    return [v / norm for v in q]


Finite = Annotated[float, Field(allow_inf_nan=False)]
"""A float that is neither NaN nor infinite (JSON parsers accept both)."""
Bounded = Annotated[float, Field(ge=-PHYSICAL, le=PHYSICAL, allow_inf_nan=False)]
"""A finite coordinate, joint value or velocity within physical reach (+-``PHYSICAL``)."""
Vec2 = Annotated[list[float], Field(min_length=2, max_length=2), AfterValidator(_finite)]
Vec3 = Annotated[list[float], Field(min_length=3, max_length=3), AfterValidator(_finite)]
Quaternion = Annotated[
    list[float],
    Field(min_length=4, max_length=4, description="[x, y, z, w]"),
    AfterValidator(_finite),
    AfterValidator(_unit_quaternion),
]


class Pose(Message):
    """A rigid pose in the world frame: position (m) and orientation quaternion [x, y, z, w]."""

    schema_name = "smmp.geometry.Pose"
    position: Vec3
    orientation: Quaternion = Field(default_factory=lambda: [0.0, 0.0, 0.0, 1.0])
