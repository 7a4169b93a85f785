"""Which way a grasp comes in, and which container openings it can pass: shared by the motion
planner's pick (to rank grasps for the place that follows), the state validator (facts about
the grasp the robot holds) and the task domain (a regrasp where the two do not fit).

A grasp is named by its approach, the TCP's z axis in the world (unit). Into a container open
at the top (a drawer, a bin) the hand must come down steeply: ``approach_z < -STEEP_ABOVE``;
into one open at a side (a cabinet, a shelf) it must come level enough to pass under what is
over the opening: ``approach_z > -SIDE_BELOW``. An object inside a drawer can only be taken
from above, and one inside a cabinet only from the side, so carrying it from one to the
other takes a regrasp on a support. The facts:

- ``(opens-up c)`` / ``(opens-aside c)``: static, the side container ``c`` opens on;
- ``(held-from-above o)``: ``o`` is held by a grasp that cannot go in through a side;
- ``(held-from-side o)``: ``o`` is held by a grasp that cannot go down into an opening.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "SIDE_BELOW",
    "STEEP_ABOVE",
    "fits_opening",
    "held_facts",
    "opening_fact",
    "opens_up",
]

# sin of the angle below horizontal: the steepest approach that still passes a side opening
# (the planner's 0.45 rad side pitch is one), and the least steep that passes a top one
SIDE_BELOW = 0.5
STEEP_ABOVE = 0.7


def opens_up(opening: np.ndarray) -> bool:
    """Whether a container whose open side faces ``opening`` (unit, world or object frame of
    an upright container) is open at the top."""
    return abs(float(opening[2])) > 0.5


def opening_fact(name: str, opening: np.ndarray) -> str:
    """The static fact of which side container ``name`` opens on."""
    return f"(opens-up {name})" if opens_up(opening) else f"(opens-aside {name})"


def fits_opening(approach: np.ndarray, opening: np.ndarray) -> bool:
    """Whether a grasp with ``approach`` (the TCP's z, world, unit) can put its object in
    through a container opening facing ``opening``."""
    if opens_up(opening):
        return float(approach[2]) < -STEEP_ABOVE
    return float(approach[2]) > -SIDE_BELOW


_SIDE_OPENING = np.array([1.0, 0.0, 0.0])
_TOP_OPENING = np.array([0.0, 0.0, 1.0])


def held_facts(name: str, approach: np.ndarray) -> set[str]:
    """The facts of holding ``name`` by a grasp with ``approach``: what it cannot pass."""
    facts = set()
    if not fits_opening(approach, _SIDE_OPENING):
        facts.add(f"(held-from-above {name})")
    if not fits_opening(approach, _TOP_OPENING):
        facts.add(f"(held-from-side {name})")
    return facts
