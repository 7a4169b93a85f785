"""What a goal may say: the domain's goal predicates over the scene's objects.

Shared by the task planner (which plans for the goal) and the gateway (which refuses a bad
goal before it reaches the bus), so both refuse the same goals with the same words.
"""

from __future__ import annotations

from schemas import parse_fact
from services.core.scene import Scene

__all__ = ["GOAL_PREDICATES", "GoalError", "check_fact", "check_goal"]

# predicates a goal may use, with their arity
GOAL_PREDICATES = {"on": 2, "inside": 2, "open": 1, "closed": 1, "holding": 1, "handempty": 0}


class GoalError(ValueError):
    """A goal names something the domain or the scene does not have."""

    def __init__(self, fact: str, reason: str) -> None:
        super().__init__(f"{fact}: {reason}")
        self.fact, self.reason = fact, reason


def check_fact(scene: Scene, fact: str) -> tuple[str, tuple[str, ...]]:
    """Parse a goal fact; raise :class:`GoalError` naming what is unknown."""
    try:
        predicate, args = parse_fact(fact)
    except ValueError as exc:
        raise GoalError(fact, str(exc)) from None
    if predicate not in GOAL_PREDICATES:
        raise GoalError(
            fact,
            f"unknown predicate {predicate!r}; goals may use {', '.join(sorted(GOAL_PREDICATES))}",
        )
    if len(args) != GOAL_PREDICATES[predicate]:
        raise GoalError(
            fact, f"{predicate} takes {GOAL_PREDICATES[predicate]} argument(s), not {len(args)}"
        )
    for arg in args:
        if arg not in scene.objects:
            known = ", ".join(sorted(scene.objects))
            raise GoalError(fact, f"unknown object {arg!r}; the scene has {known}")
    if predicate == "closed" and scene.objects[args[0]].articulated is None:
        raise GoalError(fact, f"{args[0]} has no door or drawer: it cannot be closed")
    return predicate, args


def check_goal(scene: Scene, facts: list[str]) -> list[str]:
    """The goal's facts, normalised; :class:`GoalError` for the first bad one."""
    out = []
    for fact in facts:
        predicate, args = check_fact(scene, fact)
        out.append("(" + " ".join([predicate, *args]) + ")")
    return out
