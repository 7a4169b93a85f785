"""Human interventions (Fig. 6): what a person does to the world."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field

from schemas.base import Message
from schemas.geometry import Quaternion
from schemas.limits import MAX_WAYPOINTS, Text

# What a person can do to a household: numbers finite and within physical reach, lists short.
# (The simulator checks floor positions against the scene's own bounds and joints against their
# limits; these bounds keep absurd values from reaching any arithmetic at all.)
REACH = 1000.0  # m: no household coordinate is further from the origin
Coordinate = Annotated[float, Field(ge=-REACH, le=REACH, allow_inf_nan=False)]
Speed = Annotated[float, Field(ge=-5.0, le=5.0, allow_inf_nan=False, description="m/s")]
Point2 = Annotated[list[Coordinate], Field(min_length=2, max_length=2, description="m")]
Point3 = Annotated[list[Coordinate], Field(min_length=3, max_length=3, description="m")]
Velocity2 = Annotated[list[Speed], Field(min_length=2, max_length=2)]
Name = Annotated[str, Field(min_length=1, max_length=64)]

__all__ = [
    "AddPedestrian",
    "Intervention",
    "InterventionCommand",
    "InterventionReply",
    "MoveObject",
    "RemovePedestrian",
    "SetJoint",
]


class MoveObject(Message):
    schema_name = "smmp.interventions.MoveObject"
    kind: Literal["move_object"]
    object: Name
    position: Point3
    orientation: Quaternion | None = None


class SetJoint(Message):
    schema_name = "smmp.interventions.SetJoint"
    kind: Literal["set_joint"]
    object: Name
    joint: Name | None = Field(default=None, description="defaults to the object's only joint")
    value: float = Field(
        ge=-10.0, le=10.0, allow_inf_nan=False, description="rad (revolute) or m (prismatic)"
    )


class AddPedestrian(Message):
    schema_name = "smmp.interventions.AddPedestrian"
    kind: Literal["add_pedestrian"]
    id: str = Field(pattern=r"^[A-Za-z0-9_-]{1,32}$")
    position: Point2
    velocity: Velocity2 = Field(default_factory=lambda: [0.0, 0.0])
    waypoints: list[Point2] = Field(default_factory=list, max_length=MAX_WAYPOINTS)
    speed: float = Field(
        default=0.5, gt=0, le=3.0, allow_inf_nan=False, description="along waypoints (m/s)"
    )


class RemovePedestrian(Message):
    schema_name = "smmp.interventions.RemovePedestrian"
    kind: Literal["remove_pedestrian"]
    id: Name


Intervention = Annotated[
    MoveObject | SetJoint | AddPedestrian | RemovePedestrian, Field(discriminator="kind")
]


class InterventionCommand(Message):
    schema_name = "smmp.interventions.InterventionCommand"
    intervention: Intervention
    source: str = "user"


class InterventionReply(Message):
    schema_name = "smmp.interventions.InterventionReply"
    accepted: bool
    reason: Text | None = None
    stamp: float | None = None
