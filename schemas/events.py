"""Events (what happened, for people and the recorder) and service health."""

from __future__ import annotations

from typing import Literal

from pydantic import Field

from schemas.base import Message
from schemas.limits import Payload, Text

__all__ = ["Event", "EventKind", "Health"]

EventKind = Literal[
    "goal",
    "plan",
    "replan",
    "action_start",
    "action_end",
    "intervention",
    "collision",
    "safe_stop",
    "warning",
    "service",
]


class Event(Message):
    schema_name = "smmp.events.Event"
    kind: EventKind
    source: str
    message: Text
    stamp: float = Field(default=0.0, description="simulation time (s)")
    wall_time: float = Field(description="s since epoch")
    goal_id: str | None = None
    data: Payload = Field(default_factory=dict)


class Health(Message):
    schema_name = "smmp.events.Health"
    service: str
    status: Literal["starting", "ok", "degraded", "stopping"]
    pid: int
    uptime: float = Field(description="s")
    invalid_payloads: int = 0
    detail: Payload = Field(default_factory=dict)
