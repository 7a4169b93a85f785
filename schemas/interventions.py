"""Human interventions (Fig. 6): what a person does to the world."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field

from schemas.base import Message
from schemas.geometry import Quaternion, Vec2, Vec3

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
    object: str
    position: Vec3
    orientation: Quaternion | None = None


class SetJoint(Message):
    schema_name = "smmp.interventions.SetJoint"
    kind: Literal["set_joint"]
    object: str
    joint: str | None = Field(default=None, description="defaults to the object's only joint")
    value: float


class AddPedestrian(Message):
    schema_name = "smmp.interventions.AddPedestrian"
    kind: Literal["add_pedestrian"]
    id: str = Field(pattern=r"^[A-Za-z0-9_-]{1,32}$")
    position: Vec2
    velocity: Vec2 = Field(default_factory=lambda: [0.0, 0.0])
    waypoints: list[Vec2] = Field(default_factory=list)
    speed: float = Field(default=0.5, gt=0, le=3.0, description="along waypoints (m/s)")


class RemovePedestrian(Message):
    schema_name = "smmp.interventions.RemovePedestrian"
    kind: Literal["remove_pedestrian"]
    id: str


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
    reason: str | None = None
    stamp: float | None = None
