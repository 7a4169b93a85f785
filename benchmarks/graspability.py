"""Whether an object can be grasped at all where it stands: the oracle that decides which pick
starts a spot-class bench counts.

A spot is set aside only when no grasp of the object has a collision-free goal configuration,
searched far more thoroughly than the planner does (its goal IK draws a few hundred base
placements and tries a few dozen IK solves per candidate):

- every grasp the object offers (the planner's pick builder, with no cap on the candidates),
  its goal and its pre-grasp;
- the base's arm mount on a polar grid around the grasp: every 0.05 m of distance the arm's
  reachability map says reaches the grasp's height and pitch (and one step beyond), every
  15 deg around it, at 7 headings from facing the grasp to 1.2 rad either way;
- from every such base placement whose base spheres clear the scene, IK of the arm alone
  from each of the arm's four elbow-up postures; the pre-grasp from the grasp, the base fixed.

A spot is graspable when a goal and its pre-grasp both clear every pair's margin (the
planner's collision model, ``clearance >= 0``). The verdict depends on the start only through
the doors' and drawers' joints, so the bench asks it only for the starts its planner failed
from: a planned start is graspable by construction.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from services.core.ik import solve_ik
from services.core.robot_model import BASE_DOF, ROBOT_DOF
from services.core.scene import Scene
from services.motion_planner import MotionPlanner, PlannerOptions
from services.motion_planner.goal_ik import (
    ARM_MOUNT_X,
    ARM_POSTURES,
    IK_OPTIONS,
    approach_pitch,
    goal_mask,
)
from services.motion_planner.goals import FrameGoal
from services.motion_planner.problem import PlanProblem
from tests.harness.action_cases import ActionCase

__all__ = ["Graspability", "GraspabilityOracle", "graspability"]

RADIUS_STEP = 0.05  # m between the arm mount's distances from the grasp
ANGLES = 24  # around the grasp
HEADING_OFFSETS = np.linspace(-1.2, 1.2, 7)  # rad off facing the grasp
# a reachable goal converges in a few dozen Gauss-Newton steps from one of the postures
ORACLE_IK = replace(IK_OPTIONS, max_iterations=60)
ALL_GRASPS = 1000  # candidates: more than any object offers


@dataclass(frozen=True)
class Graspability:
    """The oracle's answer: ``graspable``; the best clearance (m) of a goal and its pre-grasp
    found (>= 0 when graspable), the pair that set it, and how many grasps and IK solves
    were tried."""

    graspable: bool
    clearance: float
    pair: str
    grasps: int
    ik_solves: int


class GraspabilityOracle:
    """The oracle of one scene (it keeps a planner that offers every grasp)."""

    def __init__(self, scene: Scene) -> None:
        options = replace(PlannerOptions(), max_candidates=ALL_GRASPS)
        self.planner = MotionPlanner(scene, options=options)

    def __call__(self, case: ActionCase) -> Graspability:
        """Whether the pick ``case`` has any collision-free grasp configuration."""
        planner = self.planner
        return graspability(planner.problem(case.action, case.object, None, case.world, None))


def graspability(problem: PlanProblem) -> Graspability:
    """Whether any goal candidate of ``problem`` has a collision-free goal configuration and
    pre-grasp from the polar grid of base placements (see the module)."""
    best, pair, solves = -np.inf, "", 0
    for goal in problem.goals:
        final, pre = goal.final[0], goal.pre[0]
        assert isinstance(final, FrameGoal) and isinstance(pre, FrameGoal)
        for x in _placements(problem, final):
            for arm in ARM_POSTURES:
                solves += 1
                clearance, label = _clearance_from(problem, final, pre, x, arm)
                if clearance > best:
                    best, pair = clearance, label
                if best >= 0.0:
                    return Graspability(True, best, pair, len(problem.goals), solves)
    return Graspability(False, float(best), pair, len(problem.goals), solves)


def _placements(problem: PlanProblem, final: FrameGoal):
    """Base states (nq) on the polar grid around ``final``'s target whose base spheres clear
    the scene."""
    target = final.target.translation
    radii = np.arange(0.2, 1.0 + 1e-9, RADIUS_STEP)
    if problem.reach is not None:
        reach = problem.reach.reachable(approach_pitch(final.target.rotation[:, 2]), target[2])
        if reach.size == 0:
            return
        radii = radii[radii <= reach.max() + RADIUS_STEP + 1e-9]
    x = problem.x0.copy()
    x[BASE_DOF:ROBOT_DOF] = ARM_POSTURES[0]
    for r in radii:
        for angle in np.linspace(0.0, 2 * np.pi, ANGLES, endpoint=False):
            mount = target[:2] + r * np.array([np.cos(angle), np.sin(angle)])
            facing = angle + np.pi
            for heading in facing + HEADING_OFFSETS:
                centre = mount - ARM_MOUNT_X * np.array([np.cos(heading), np.sin(heading)])
                x[:3] = [centre[0], centre[1], heading]
                if problem.collisions.base_clearance(x) >= 0.0:
                    yield x.copy()


def _clearance_from(
    problem: PlanProblem, final: FrameGoal, pre: FrameGoal, x: np.ndarray, arm: np.ndarray
) -> tuple[float, str]:
    """The clearance (m) of the goal and its pre-grasp by arm-only IK from base ``x`` and
    posture ``arm`` (-inf where IK fails), and the pair that sets it."""
    vkc, collisions = problem.vkc, problem.collisions
    active = np.ones(vkc.nq, bool)
    active[:BASE_DOF] = False
    q0 = x.copy()
    q0[BASE_DOF:ROBOT_DOF] = arm
    res = solve_ik(
        vkc.model, vkc.ik_data, final.frame, final.target, q0, ORACLE_IK, active, goal_mask(final)
    )
    if not res.success:
        return -np.inf, ""
    at_goal = collisions.clearance(res.q)
    if at_goal[0] < 0.0:
        return at_goal
    res_pre = solve_ik(
        vkc.model, vkc.ik_data, pre.frame, pre.target, res.q, ORACLE_IK, active, goal_mask(pre)
    )
    if not res_pre.success:
        return -np.inf, ""
    return min(at_goal, collisions.clearance(res_pre.q))
