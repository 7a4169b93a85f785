"""How large anything on the bus or at the REST door may be.

A household has a few dozen things in it and a plan a few dozen actions; one absurd list or
string must not ride on every 200 Hz message, fill a goal file or stall a parser. Every list,
dict and string of every message is bounded by one of these (``tests/test_schemas.py`` walks
every model's JSON Schema to check it); free text that the services write themselves (reasons,
event messages) is cut to ``MAX_TEXT`` rather than refused, so that a long explanation can
never make its own message invalid.
"""

from __future__ import annotations

import json
from typing import Annotated, Any

from pydantic import AfterValidator, BeforeValidator, Field

__all__ = [
    "MAX_ACTIONS",
    "MAX_CONTACTS",
    "MAX_DOF",
    "MAX_FACTS",
    "MAX_GOALS_LISTED",
    "MAX_HORIZON",
    "MAX_JOINTS",
    "MAX_OBJECTS",
    "MAX_PEDESTRIANS",
    "MAX_PLANS_KEPT",
    "MAX_STRING",
    "MAX_TEXT",
    "MAX_TRAJECTORY_POINTS",
    "MAX_WAYPOINTS",
    "Payload",
    "Text",
]

MAX_STRING = 8192  # characters of any string (names, facts, ids, text)
MAX_TEXT = 4096  # characters of a reason or an event's message; longer ones are cut
MAX_OBJECTS = 256  # scene objects in a world state
MAX_PEDESTRIANS = 64
MAX_WAYPOINTS = 64  # of one pedestrian
MAX_JOINTS = 64  # named joints of one object (or one JointState)
MAX_DOF = 32  # columns of a trajectory or a prediction: the robot's 9 and the object's
MAX_TRAJECTORY_POINTS = 20_000  # a minute at the timing's finest grid
MAX_HORIZON = 1024  # stages of an MPC prediction
MAX_CONTACTS = 4096  # sphere-shape pairs in contact at one step
MAX_FACTS = 4096  # ground facts of a state
MAX_ACTIONS = 1024  # of one task plan
MAX_PLANS_KEPT = 64  # plan history of a goal (the oldest are dropped first)
MAX_GOALS_LISTED = 256  # goals in a list reply (the newest)
MAX_PAYLOAD = 65_536  # bytes of an event's data or a health report's detail, as JSON


def _cut(value: Any) -> Any:
    if isinstance(value, str) and len(value) > MAX_TEXT:
        return value[: MAX_TEXT - 1] + "…"
    return value


def _small(value: dict[str, Any]) -> dict[str, Any]:
    size = len(json.dumps(value, default=str))
    if size > MAX_PAYLOAD:
        raise ValueError(f"{size} bytes as JSON, more than {MAX_PAYLOAD}")
    return value


Text = Annotated[str, BeforeValidator(_cut)]
"""Free text the services write: cut to ``MAX_TEXT`` characters."""
Payload = Annotated[dict[str, Any], Field(max_length=MAX_JOINTS), AfterValidator(_small)]
"""Free-form structured data: at most ``MAX_JOINTS`` keys and ``MAX_PAYLOAD`` bytes."""
