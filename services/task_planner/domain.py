"""The VKC planning domain and its problems: goal checking and problem generation.

Problems are generated from the scene (which objects exist and what they afford: the static
facts) and the state validator's current facts (the dynamic ones).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from schemas import parse_fact
from services.assets import pddl_dir
from services.core.goals import GOAL_PREDICATES, GoalError, check_fact, check_goal
from services.core.grasp_kinds import opening_fact
from services.core.scene import Scene

__all__ = ["DOMAIN_PATH", "GOAL_PREDICATES", "GoalError", "VkcDomain"]

DOMAIN_PATH = pddl_dir() / "vkc_domain.pddl"
STATE_PREDICATES = {
    "on",
    "inside",
    "open",
    "closed",
    "holding",
    "handempty",
    "held-from-above",
    "held-from-side",
    "deferred",
}
POSES = {"open_pose", "closed_pose"}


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
                out.append(opening_fact(name, obj.container.opening))
        return out

    def check_fact(self, fact: str) -> tuple[str, tuple[str, ...]]:
        """Parse a goal fact; raise :class:`GoalError` naming what is unknown."""
        return check_fact(self.scene, fact)

    def check_goal(self, facts: list[str]) -> list[str]:
        """The goal's facts, normalised; :class:`GoalError` for the first bad one."""
        return check_goal(self.scene, facts)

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
