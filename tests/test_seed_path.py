"""The seed paths' variants: each keeps its waypoints within the SCO's step limits where it
has the waypoints to, and the planner tries the goal at more than one turn of the arm's
joints where the straight seed collides."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from schemas import MotionPlanRequest
from services.core.robot_model import BASE_DOF, ROBOT_DOF
from services.core.scene import load_scene
from services.motion_planner import MotionPlanner
from services.motion_planner.goals import FrameGoal, GoalSet
from services.motion_planner.sco import ScoOptions
from services.motion_planner.seed_path import SeedOptions, _Route
from tests.harness.action_cases import make_place_after_pick


def test_the_base_first_seed_moves_the_arm_within_the_step_limits():
    """The arm's segment after the base has arrived gets the waypoints its largest joint
    motion needs at the seed's joint spacing. It had a third of the transit's, at least 4:
    2.9 rad of wrist over 5 waypoints (0.58 rad a step against the SCO's 0.35) in a place
    into the kitchen's drawer."""
    options = SeedOptions()
    spacing = options.joint_spacing
    start = np.zeros(ROBOT_DOF)
    x_pre = np.zeros(ROBOT_DOF)
    x_pre[:3] = [1.5, -0.4, 0.3]
    x_pre[BASE_DOF:] = [0.4, -1.0, 1.2, -2.9, 2.9, 1.0]
    x_goal = x_pre.copy()
    x_goal[BASE_DOF + 1] += 0.1
    goal = GoalSet([FrameGoal(0, None, "upright")], [FrameGoal(0, None, "upright")], pre_index=4)
    path = [start[:2], x_pre[:2]]
    length = float(np.linalg.norm(x_pre[:2] - start[:2]))
    seed = _Route([start], [], path, length, goal, options).base_first(x_pre, x_goal)
    arm_steps = np.abs(np.diff(seed[:, BASE_DOF:], axis=0))
    assert arm_steps.max() <= spacing + 1e-9
    assert arm_steps.max() <= ScoOptions().step_limit_joint
    np.testing.assert_allclose(seed[-1], x_goal)


def test_a_drawer_place_whose_straight_seed_collides_at_the_nearest_turns_is_planned():
    """After a pick of the tea box from the tea table's corner, the place into the drawer
    has its goal at the turns nearest the start; the straight seed there sweeps the box
    through the drawer, and so does the tuck at the nearest turns. The seed at the goal's
    mid-range turns, tucked as written, is clear enough (0.156 against 0.319 m summed), and
    the plan succeeds (every candidate failed without it)."""
    kitchen = load_scene("kitchen")
    planner = MotionPlanner(kitchen)
    world = make_place_after_pick(
        kitchen, "tea_table", "corner", 2, planner, "tea_box", "drawer_unit"
    )
    assert world is not None
    out = planner.plan("place", "tea_box", "drawer_unit", world)
    assert out.sco.success


def test_a_place_whose_least_colliding_seed_does_not_converge_tries_its_other_seeds():
    """The studio's story, after the pick from the desk (the wrist wound by turns): every
    candidate's least colliding seed, the arm tucked with the can held, sweeps the can
    through the forearm and the SCO ends there (0.068 m unmet on all five, the CI run of
    2026-12-22), while the straight seed of the same goal, more colliding (0.125 against
    0.040 m summed), converges in 4 iterations."""
    studio = load_scene("studio")
    stored = Path(__file__).parent / "scenes" / "requests" / "studio_place_after_desk_pick.json"
    req = MotionPlanRequest.model_validate_json(stored.read_text())
    out = MotionPlanner(studio).plan(req.action, req.object, req.target, req.world)
    assert out.sco.success
    assert out.attempts == 1  # the first candidate's goal, from another of its seeds
