"""``/v1/map``: the household seen from above at the latest tracked state, for the console.

Every outline is in the world frame (m); a footprint is a polygon or a circle (x, y, radius)."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field

from schemas.base import Message
from schemas.geometry import Finite
from schemas.limits import MAX_OBJECTS, MAX_STRING

__all__ = [
    "FootprintView",
    "MapView",
    "PredicateView",
    "SceneObjectView",
    "SurfaceView",
    "SwingView",
]

MAX_OUTLINE = 64  # vertices of one outline
MAX_SHAPES = 4096  # footprints of one map
Point2D = Annotated[list[Finite], Field(min_length=2, max_length=2, description="x, y (m)")]
Outline = Annotated[list[Point2D], Field(max_length=MAX_OUTLINE)]
Label = Annotated[str, Field(max_length=MAX_STRING)]


class FootprintView(Message):
    schema_name = "smmp.rest.FootprintView"
    owner: Label = Field(description='the object, "walls" or "robot"')
    link: Label
    role: Literal["wall", "furniture", "movable", "articulated", "robot"]
    top: Finite = Field(description="highest point (m)")
    polygon: Outline = Field(default_factory=list)
    circle: Annotated[list[Finite], Field(min_length=3, max_length=3)] | None = Field(
        default=None, description="x, y, radius (m)"
    )


class SurfaceView(Message):
    schema_name = "smmp.rest.SurfaceView"
    owner: Label
    name: Label = Field(description='"top" or "shelf k"')
    height: Finite = Field(description="world height (m)")
    polygon: Outline


class SwingView(Message):
    schema_name = "smmp.rest.SwingView"
    object: Label
    joint: Label
    closed: Finite = Field(description="rad or m")
    open: Finite
    value: Finite
    path: Outline = Field(description="the handle's path from closed to open")


class SceneObjectView(Message):
    schema_name = "smmp.rest.SceneObjectView"
    name: Label
    kinds: list[Literal["movable", "support", "container", "articulated"]] = Field(max_length=4)
    half_height: Finite | None = Field(default=None, description="a movable's (m)")


class PredicateView(Message):
    schema_name = "smmp.rest.PredicateView"
    name: Label
    arity: int = Field(ge=0, le=8)


class MapView(Message):
    schema_name = "smmp.rest.MapView"
    scene: Label
    stamp: Finite | None = Field(default=None, description="simulation time drawn (s)")
    bounds: Annotated[list[Finite], Field(min_length=4, max_length=4)] = Field(
        description="x_min, y_min, x_max, y_max (m)"
    )
    footprints: list[FootprintView] = Field(max_length=MAX_SHAPES)
    surfaces: list[SurfaceView] = Field(max_length=MAX_OBJECTS)
    swings: list[SwingView] = Field(max_length=MAX_OBJECTS)
    objects: list[SceneObjectView] = Field(max_length=MAX_OBJECTS)
    predicates: list[PredicateView] = Field(max_length=64, description="a goal's predicates")
