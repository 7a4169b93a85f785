"""A planning problem: what an action's builder hands the pipeline.

A builder (``actions/``) turns an action on the world into the chain to plan on, the pairs to
keep apart and the goal candidates, best first; the pipeline (``pipeline.py``) does the rest
the same way for every action.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from services.motion_planner.collisions import CollisionModel
from services.motion_planner.goals import GoalSet
from services.motion_planner.reachability import ReachabilityMap
from services.motion_planner.vkc import Vkc

__all__ = ["PlanJob", "PlanProblem"]


@dataclass(frozen=True)
class PlanJob:
    """What one plan is for, as its trajectory will say it: the action, the object, the link
    the gripper holds or reaches, the place target, and the base's speed limit (m/s, Table I)."""

    action: str
    name: str
    link: str
    target: str | None
    speed: float  # m/s


@dataclass
class PlanProblem:
    """The chain, the collision model and the goal candidates (best first) of one action, from
    the start state ``x0`` (nq: the robot's 9 and the held object's joint, if any).

    ``retreat_lift``: back the gripper away (and up by this many m) before transit, None to
    start moving at once. ``seed_path``: a given initial trajectory for the one candidate (the
    door's arc); None to seed each candidate through goal IK and the base path.
    ``approach``: per candidate, the direction the goal is approached along (the base stands
    behind it). ``reach``: the arm's reachability map, to sample base placements for TCP goals
    from (None: the default annulus). ``nearest_turns``: the goal IK's configuration moved to
    the arm's turns nearest the start (``turns.py``); False keeps the IK's own."""

    job: PlanJob
    vkc: Vkc
    collisions: CollisionModel
    x0: np.ndarray
    goals: list[GoalSet]
    approach: list[np.ndarray]
    retreat_lift: float | None = 0.0
    seed_path: np.ndarray | None = None
    reach: ReachabilityMap | None = None
    nearest_turns: bool = True
