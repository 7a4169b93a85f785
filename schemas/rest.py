"""Bodies of the REST front door that are not bus messages."""

from __future__ import annotations

from pydantic import Field

from schemas.base import Message
from schemas.task import GoalState
from schemas.world import RobotState, TrackedObject, TrackedPedestrian

__all__ = ["GoalView", "HealthView", "PlanView", "StateView"]


class PlanView(Message):
    schema_name = "smmp.rest.PlanView"
    version: int
    actions: list[str] = Field(description='e.g. "pick tea_can", "place cabinet closed_pose"')
    reason: str
    planning_time: float = Field(description="s")


class GoalView(Message):
    schema_name = "smmp.rest.GoalView"
    id: str
    facts: list[str]
    status: GoalState
    reason: str | None = None
    plans: list[PlanView]
    current_action: str | None = None
    progress: float = Field(ge=0, le=1)


class StateView(Message):
    schema_name = "smmp.rest.StateView"
    stamp: float | None = Field(default=None, description="simulation time (s)")
    facts: list[str]
    objects: list[TrackedObject]
    robot: RobotState | None = None
    pedestrians: list[TrackedPedestrian]


class HealthView(Message):
    schema_name = "smmp.rest.HealthView"
    ok: bool
    services: dict[str, bool]
