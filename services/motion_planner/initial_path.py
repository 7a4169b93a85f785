"""The optimizer's initial trajectory for one goal candidate.

IK of the goal and its pre-pose (``seed.find_goal``), the grid base path to the pre-pose, and
interpolation along it; where straight joint-space interpolation folds the arm into the
base, the arm is carried tucked instead (tuck, drive, unfold).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from services.core.robot_model import BASE_DOF, ROBOT_DOF
from services.motion_planner.base_path import plan_base_path
from services.motion_planner.collisions import CollisionModel
from services.motion_planner.goals import FrameGoal, GoalSet
from services.motion_planner.seed import base_placements, find_goal, interpolate
from services.motion_planner.vkc import Vkc

__all__ = ["TUCK", "Seed", "SeedOptions", "initial_trajectory", "seed_violation"]

TUCK = np.array([0.0, -2.0, 2.2, -1.77, -1.57, 0.0])  # rad: the arm folded over the base


@dataclass(frozen=True)
class SeedOptions:
    """How finely the initial path is sampled, and when the tucked-arm seed is tried."""

    transit_spacing: float = 0.15  # m of base path per waypoint
    joint_spacing: float = 0.25  # rad of the largest joint motion per waypoint
    max_transit: int = 26  # waypoints of the transit segment at most
    tuck_above: float = 0.05  # m of summed violation past which the tucked seed is tried


@dataclass(frozen=True)
class Seed:
    """An initial path for the SCO: T x nq waypoints, and its summed violation (m)."""

    waypoints: np.ndarray  # T x nq
    violation: float  # m, summed over the waypoints after the start (``seed_violation``)


def seed_violation(collisions: CollisionModel, seed: np.ndarray) -> float:
    """Summed constraint violation (m) of the waypoints after the fixed start."""
    return float(sum(collisions.violation(x) for x in seed[1:]))


def initial_trajectory(
    vkc: Vkc,
    collisions: CollisionModel,
    goal: GoalSet,
    keys0: list[np.ndarray],
    counts0: list[int],
    approach: np.ndarray,
    bounds: tuple[np.ndarray, np.ndarray],
    options: SeedOptions,
    rng: np.random.Generator,
) -> Seed | None:
    """Waypoints from ``keys0`` (the start, and a retreat if any, ``counts0`` apart) through
    the pre-goal to the goal, with their violation; None if the goal has no collision-free IK.

    ``approach``: the direction the base should face the target from; ``bounds``: the room.
    """
    final, pre = goal.final[0], goal.pre[0]
    assert isinstance(final, FrameGoal) and isinstance(pre, FrameGoal)
    bases = base_placements(final.target, approach, keys0[-1], collisions, rng)
    found = find_goal(vkc, final, pre, keys0[-1], collisions, bases)
    if found is None:
        return None
    path = plan_base_path(collisions.scene, bounds, keys0[-1][:2], found.x_pre[:2])
    length = float(sum(np.linalg.norm(b - a) for a, b in itertools.pairwise(path)))
    joint_span = float(np.abs(found.x_pre[2:ROBOT_DOF] - keys0[-1][2:ROBOT_DOF]).max())
    n_transit = int(
        np.clip(
            np.ceil(max(length / options.transit_spacing, joint_span / options.joint_spacing)),
            6,
            options.max_transit,
        )
    )
    keys = [*keys0, found.x_pre, found.x_goal]
    counts = [*counts0, n_transit, goal.pre_index]
    seed = interpolate(keys, counts, path, base_segment=len(counts0))
    violation = seed_violation(collisions, seed)
    if violation > options.tuck_above:
        tucked = _tucked(keys0, counts0, found.x_pre, found.x_goal, path, length, goal, options)
        tucked_violation = seed_violation(collisions, tucked)
        if tucked_violation < violation:
            seed, violation = tucked, tucked_violation
    return Seed(seed, violation)


def _tucked(
    keys0: list[np.ndarray],
    counts0: list[int],
    x_pre: np.ndarray,
    x_goal: np.ndarray,
    path: list[np.ndarray],
    length: float,
    goal: GoalSet,
    options: SeedOptions,
) -> np.ndarray:
    start, end = keys0[-1].copy(), x_pre.copy()
    tuck_start, tuck_end = start.copy(), end.copy()
    tuck_start[BASE_DOF:ROBOT_DOF] = TUCK
    tuck_end[BASE_DOF:ROBOT_DOF] = TUCK
    spacing = options.joint_spacing

    def n_arm(a: np.ndarray, b: np.ndarray) -> int:
        return int(
            np.clip(
                np.ceil(np.abs(b[BASE_DOF:ROBOT_DOF] - a[BASE_DOF:ROBOT_DOF]).max() / spacing), 2, 8
            )
        )

    n_transit = int(
        np.clip(
            np.ceil(max(length / options.transit_spacing, abs(end[2] - start[2]) / spacing)),
            4,
            options.max_transit - 8,
        )
    )
    keys = [*keys0, tuck_start, tuck_end, x_pre, x_goal]
    counts = [
        *counts0,
        n_arm(start, tuck_start),
        n_transit,
        n_arm(tuck_end, end),
        goal.pre_index,
    ]
    return interpolate(keys, counts, path, base_segment=len(counts0) + 1)
