"""The VKC planning domain and its problems: goal checking and problem generation.

Problems are generated from the scene (which objects exist and what they afford: the static
facts) and the state validator's current facts (the dynamic ones).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from schemas import parse_fact
from services.assets import pddl_dir
from services.core.scene import Scene

__all__ = ["DOMAIN_PATH", "GOAL_PREDICATES", "GoalError", "VkcDomain"]

DOMAIN_PATH = pddl_dir() / "vkc_domain.pddl"
# predicates a goal may use, with their arity
GOAL_PREDICATES = {"on": 2, "inside": 2, "open": 1, "closed": 1, "holding": 1, "handempty": 0}
STATE_PREDICATES = {"on", "inside", "open", "closed", "holding", "handempty"}
POSES = {"open_pose", "closed_pose"}


class GoalError(ValueError):
    """A goal names something the domain or the scene does not have."""

    def __init__(self, fact: str, reason: str) -> None:
        super().__init__(f"{fact}: {reason}")
        self.fact, self.reason = fact, reason


@dataclass
class VkcDomain:
    scene: Scene
    path: Path = DOMAIN_PATH

    @property
    def text(self) -> str:
        return self.path.read_text()

    @property
    def objects(self) -> list[str]:
        return sorted(self.scene.objects)

    def static_facts(self) -> list[str]:
        out = []
        for name, obj in sorted(self.scene.objects.items()):
            if obj.movable is not None:
                out.append(f"(movable {name})")
            if obj.articulated is not None:
                out.append(f"(articulated {name})")
            if obj.support is not None:
                out.append(f"(support {name})")
            if obj.container is not None:
                out.append(f"(container {name})")
        return out

    def check_fact(self, fact: str) -> tuple[str, tuple[str, ...]]:
        """Parse a goal fact; raise :class:`GoalError` naming what is unknown."""
        try:
            predicate, args = parse_fact(fact)
        except ValueError as exc:
            raise GoalError(fact, str(exc)) from None
        if predicate not in GOAL_PREDICATES:
            raise GoalError(
                fact,
                f"unknown predicate {predicate!r}; goals may use "
                f"{', '.join(sorted(GOAL_PREDICATES))}",
            )
        if len(args) != GOAL_PREDICATES[predicate]:
            raise GoalError(
                fact, f"{predicate} takes {GOAL_PREDICATES[predicate]} argument(s), not {len(args)}"
            )
        for arg in args:
            if arg not in self.scene.objects:
                raise GoalError(
                    fact, f"unknown object {arg!r}; the scene has {', '.join(self.objects)}"
                )
        return predicate, args

    def check_goal(self, facts: list[str]) -> list[str]:
        """The goal's facts, normalised; :class:`GoalError` for the first bad one."""
        out = []
        for fact in facts:
            predicate, args = self.check_fact(fact)
            out.append("(" + " ".join([predicate, *args]) + ")")
        return out

    def problem(self, facts: list[str] | set[str], goal: list[str], name: str = "task") -> str:
        """PDDL problem text from the current facts and a goal."""
        state = []
        for fact in sorted(set(facts)):
            predicate, args = parse_fact(fact)
            if predicate in STATE_PREDICATES and all(a in self.scene.objects for a in args):
                state.append(fact)
        objects = " ".join(self.objects)
        init = "\n    ".join(self.static_facts() + state)
        goals = " ".join(goal)
        return (
            f"(define (problem {name}) (:domain vkc)\n"
            f"  (:objects {objects} - entity)\n"
            f"  (:init\n    {init})\n"
            f"  (:goal (and {goals})))\n"
        )
