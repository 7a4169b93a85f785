"""Bodies of the REST front door that are not bus messages."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field

from schemas.base import Message
from schemas.events import Event
from schemas.floor_plan import Point2D
from schemas.limits import (
    MAX_ACTIONS,
    MAX_FACTS,
    MAX_JOINTS,
    MAX_OBJECTS,
    MAX_PEDESTRIANS,
    MAX_PLANS_KEPT,
    Text,
)
from schemas.task import GoalState
from schemas.world import RobotState, TrackedObject, TrackedPedestrian

MAX_PATH = 2048  # points of a path shown (the planned one is thinned to fit)

__all__ = ["GoalStatusEvent", "GoalView", "HealthView", "PlanView", "StateView", "StreamEvent"]


class PlanView(Message):
    schema_name = "smmp.rest.PlanView"
    version: int
    actions: list[str] = Field(
        max_length=MAX_ACTIONS, description='e.g. "pick tea_can", "place cabinet closed_pose"'
    )
    reason: Text
    planning_time: float = Field(description="s")


class GoalView(Message):
    schema_name = "smmp.rest.GoalView"
    id: str
    facts: list[str] = Field(max_length=MAX_FACTS)
    status: GoalState
    reason: Text | None = None
    plans: list[PlanView] = Field(max_length=MAX_PLANS_KEPT)
    current_action: str | None = None
    step: int = Field(default=0, ge=0, description="actions of the goal done so far")
    progress: float = Field(ge=0, le=1)


class StateView(Message):
    """``/v1/state``: what the robot believes now, what it is doing, and where it means to go.

    ``plan_path``: the base's planned path (x, y in m) of the action being executed;
    ``prediction``: the MPC's predicted base path over its horizon; ``goal``: the latest goal
    with its plan history."""

    schema_name = "smmp.rest.StateView"
    stamp: float | None = Field(default=None, description="simulation time (s)")
    facts: list[str] = Field(max_length=MAX_FACTS)
    objects: list[TrackedObject] = Field(max_length=MAX_OBJECTS)
    robot: RobotState | None = None
    pedestrians: list[TrackedPedestrian] = Field(max_length=MAX_PEDESTRIANS)
    goal: GoalView | None = None
    action_id: str | None = None
    plan_path: list[Point2D] = Field(default_factory=list, max_length=MAX_PATH)
    prediction: list[Point2D] = Field(default_factory=list, max_length=MAX_PATH)


class HealthView(Message):
    """``/healthz``: every service healthy (``ok``), each one's health, and its state in words
    (``up``, ``down``, or ``restarting`` while its token is back too recently after a loss)."""

    schema_name = "smmp.rest.HealthView"
    ok: bool
    services: dict[str, bool] = Field(max_length=MAX_JOINTS)
    states: dict[str, Text] = Field(default_factory=dict, max_length=MAX_JOINTS)


class GoalStatusEvent(Message):
    """On ``/v1/events``: a goal's status changed (beside the bus's :class:`Event` s)."""

    schema_name = "smmp.rest.GoalStatusEvent"
    kind: Literal["goal_status"] = "goal_status"
    goal_id: str
    status: GoalState
    current_action: str | None = None
    progress: float = Field(ge=0, le=1)
    reason: Text | None = None


StreamEvent = Annotated[Event | GoalStatusEvent, Field(discriminator="kind")]
"""What one server-sent event of ``/v1/events`` carries as its data, told apart by ``kind``."""
