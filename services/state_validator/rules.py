"""Geometric rules that turn tracked poses into PDDL facts (Sec. II-C, the state validator).

- ``(on o s)``: o's bottom rests on s's top surface (within ``height_tolerance``) and o's
  centre is inside s's footprint;
- ``(inside o c)``: o's centre is within c's interior volume;
- ``(open a)`` / ``(closed a)``: a's joint above ``open_above`` / below ``closed_below``
  (in between, neither: a door ajar is not open enough to reach through); a container with
  no door (not articulated: an open shelf, a bin) is always open;
- ``(holding o)``: o is attached to the gripper (a held object is on or inside nothing);
  ``(held-from-above o)`` / ``(held-from-side o)``: the openings its grasp cannot pass, from
  the TCP's approach axis at the tracked configuration (``services.core.grasp_kinds``);
Facts change only after holding for ``debounce`` consecutive frames, so that measurement noise
at a threshold does not make them flicker.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from schemas import TrackedState
from services.core.grasp_kinds import held_facts
from services.core.robot_model import RobotModel
from services.core.scene import Scene
from services.core.se3 import pose_to_se3

__all__ = ["FactRules", "RuleOptions", "facts_of"]


@dataclass(frozen=True)
class RuleOptions:
    height_tolerance: float = 0.03  # m
    footprint_margin: float = 0.0  # m the centre may stand outside the footprint
    debounce: int = 3  # frames


def facts_of(
    scene: Scene,
    state: TrackedState,
    options: RuleOptions | None = None,
    robot: RobotModel | None = None,
) -> set[str]:
    """The facts that hold in ``state`` by the rules above (no debouncing); without ``robot``
    no held-from facts."""
    o = options or RuleOptions()
    poses = {t.name: pose_to_se3(t.pose.position, t.pose.orientation) for t in state.objects}
    joints = {t.name: t.joints for t in state.objects}
    facts: set[str] = set()
    held = state.robot.holding.split("/", 1)[0] if state.robot.holding else None
    if held is not None:
        facts.add(f"(holding {held})")
        held_obj = scene.objects.get(held)
        if robot is not None and held_obj is not None and held_obj.movable is not None:
            q = robot.q_of(state.robot.base, state.robot.arm)
            facts |= held_facts(held, robot.tcp_pose(q).rotation[:, 2])
    else:
        facts.add("(handempty)")
    for name, obj in scene.objects.items():
        if obj.container is not None and obj.articulated is None:
            facts.add(f"(open {name})")
        if obj.articulated is not None and name in joints:
            value = joints[name].get(obj.articulated.joint)
            if value is not None:
                if value > obj.articulated.open_above:
                    facts.add(f"(open {name})")
                elif value < obj.articulated.closed_below:
                    facts.add(f"(closed {name})")
        if obj.movable is None or name not in poses or name == held:
            continue
        center = poses[name].translation
        bottom = center[2] - obj.movable.half_height
        for other, target in scene.objects.items():
            if other == name or other not in poses:
                continue
            local = poses[other].actInv(center)
            if target.contains(center, poses[other], joints.get(other, {})):
                facts.add(f"(inside {name} {other})")
            s = target.support
            if s is None:
                continue
            top = poses[other].translation[2] + s.height
            m = o.footprint_margin
            if (
                abs(bottom - top) <= o.height_tolerance
                and np.all(local[:2] >= s.min - m)
                and np.all(local[:2] <= s.max + m)
            ):
                facts.add(f"(on {name} {other})")
    return facts


@dataclass
class FactRules:
    """Debounced facts over a stream of tracked states."""

    scene: Scene
    options: RuleOptions = field(default_factory=RuleOptions)
    robot: RobotModel | None = None  # for the held-from facts

    def __post_init__(self) -> None:
        self.facts: set[str] = set()
        self.version = 0
        self._candidate: set[str] | None = None
        self._count = 0
        self.stale: list[str] = []

    @property
    def settled(self) -> bool:
        """No change is waiting out its debounce."""
        return self._candidate is None

    def update(self, state: TrackedState) -> bool:
        """Feed a frame; True when the published facts changed."""
        self.stale = sorted(t.name for t in state.objects if t.stale)
        now = facts_of(self.scene, state, self.options, self.robot)
        if now == self.facts:
            self._candidate, self._count = None, 0
            return False
        if now != self._candidate:
            self._candidate, self._count = now, 0
        self._count += 1
        if self._count < self.options.debounce and self.version > 0:
            return False
        self.facts, self._candidate, self._count = now, None, 0
        self.version += 1
        return True
