"""Goals, facts and task plans (Sec. II-A and II-C)."""

from __future__ import annotations

import re
from enum import StrEnum
from typing import Literal

from pydantic import Field, field_validator

from schemas.base import Message
from schemas.limits import (
    MAX_ACTIONS,
    MAX_FACTS,
    MAX_GOALS_LISTED,
    MAX_OBJECTS,
    MAX_PLANS_KEPT,
    Text,
)

__all__ = [
    "Action",
    "FactSet",
    "FactsQuery",
    "GoalAccepted",
    "GoalList",
    "GoalQuery",
    "GoalRequest",
    "GoalState",
    "GoalStatus",
    "TaskPlan",
    "parse_fact",
]

_FACT = re.compile(r"^\(\s*([A-Za-z][\w-]*)((?:\s+[A-Za-z][\w-]*)*)\s*\)$")


def parse_fact(text: str) -> tuple[str, tuple[str, ...]]:
    """``"(on tea_can desk)"`` -> ``("on", ("tea_can", "desk"))``; ValueError if malformed."""
    match = _FACT.match(text.strip())
    if match is None:
        raise ValueError(f"not a ground PDDL fact: {text!r} (expected e.g. '(on tea_can desk)')")
    return match.group(1).lower(), tuple(a.lower() for a in match.group(2).split())


class FactSet(Message):
    """The PDDL facts that hold, as the state validator computed them."""

    schema_name = "smmp.task.FactSet"
    stamp: float = Field(description="simulation time of the tracked state used (s)")
    version: int = Field(ge=0, description="increments each time the set changes")
    facts: list[str] = Field(max_length=MAX_FACTS)
    stale_objects: list[str] = Field(
        default_factory=list,
        max_length=MAX_OBJECTS,
        description="objects whose tracks are stale: facts uncertain",
    )

    @field_validator("facts")
    @classmethod
    def _well_formed(cls, facts: list[str]) -> list[str]:
        for fact in facts:
            parse_fact(fact)
        return facts


class FactsQuery(Message):
    """Ask the state validator for its facts, computed from a state at or after ``min_stamp``."""

    schema_name = "smmp.task.FactsQuery"
    min_stamp: float = Field(default=0.0, ge=0, description="simulation time (s)")


class Action(Message):
    """A VKC action: ``pick <object>`` or ``place <object> <target>``."""

    schema_name = "smmp.task.Action"
    name: Literal["pick", "place"]
    args: list[str] = Field(min_length=1, max_length=8)

    def __str__(self) -> str:
        return " ".join([self.name, *self.args])


class TaskPlan(Message):
    """One version of a goal's action sequence and why it was made."""

    schema_name = "smmp.task.TaskPlan"
    goal_id: str
    version: int = Field(ge=1)
    actions: list[Action] = Field(max_length=MAX_ACTIONS)
    reason: Text
    facts: list[str] = Field(
        default_factory=list, max_length=MAX_FACTS, description="the state it was planned from"
    )
    planning_time: float = Field(ge=0, description="wall time of the planner run (s)")
    stamp: float = Field(default=0.0, description="simulation time when made (s)")


class GoalState(StrEnum):
    queued = "queued"
    planning = "planning"
    executing = "executing"
    succeeded = "succeeded"
    failed = "failed"


class GoalRequest(Message):
    """A goal as ground PDDL facts, e.g. ``["(on tea_can tea_table)", "(closed cabinet)"]``."""

    schema_name = "smmp.task.GoalRequest"
    facts: list[str] = Field(min_length=1, max_length=64)
    id: str | None = Field(default=None, pattern=r"^[A-Za-z0-9_-]{1,64}$")

    @field_validator("facts")
    @classmethod
    def _well_formed(cls, facts: list[str]) -> list[str]:
        for fact in facts:
            parse_fact(fact)
        return facts


class GoalAccepted(Message):
    schema_name = "smmp.task.GoalAccepted"
    id: str
    status: GoalState
    accepted: bool = True
    reason: Text | None = None


class GoalQuery(Message):
    """Ask the task planner about one goal (``id``) or all of them (no id)."""

    schema_name = "smmp.task.GoalQuery"
    id: str | None = None


class GoalStatus(Message):
    """Everything known about one goal; kept on disk by the task planner."""

    schema_name = "smmp.task.GoalStatus"
    id: str
    facts: list[str] = Field(max_length=MAX_FACTS)
    status: GoalState
    reason: Text | None = None
    plans: list[TaskPlan] = Field(
        default_factory=list, max_length=MAX_PLANS_KEPT, description="the latest, oldest first"
    )
    current_action: str | None = None
    action_index: int = 0
    progress: float = Field(default=0.0, ge=0.0, le=1.0)
    created: float = Field(description="wall time (s since epoch)")
    updated: float


class GoalList(Message):
    schema_name = "smmp.task.GoalList"
    goals: list[GoalStatus] = Field(max_length=MAX_GOALS_LISTED, description="the newest")
