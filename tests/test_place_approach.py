"""A place into a container that opens at a side comes in through the opening: its pre-place
stands in front of the opening, as a pick's pre-grasp stands back from the object, and not
straight above the spot, inside the container, where the transit swept the object through the
container's side to reach it. A place on a support or into a drawer still comes from above."""

from __future__ import annotations

import time
from functools import cache

import numpy as np
import pytest

from services.core.scene import load_scene
from services.motion_planner import MotionPlanner
from services.motion_planner.actions.place import PRE_PLACE_BACKOFF, PRE_PLACE_HEIGHT
from tests.harness.action_cases import make_place_after_pick

# (scene, where it goes): the movable, the support it is picked from, spot class, seed. The
# kitchen bench's start of seed 9 for its shelf (opening +x in the world), cabinets that open
# -x (the household's) and another way again (the studio's)
SIDE_OPENINGS = {
    ("kitchen", "shelf"): ("coffee_can", "desk", "corner", 9),
    ("household", "cabinet"): ("tea_can", "desk", "centre", 0),
    ("studio", "cabinet"): ("tea_can", "desk", "centre", 1),
}
# and the kitchen bench's start of seed 1 for its drawer (open at the top)
HOLDING = {**SIDE_OPENINGS, ("kitchen", "drawer_unit"): ("tea_box", "tea_table", "centre", 1)}


@cache
def _holding(scene_name: str, target: str):
    """(scene, planner, the world at the end of the pick that was told ``target``)."""
    movable, support, kind, seed = HOLDING[(scene_name, target)]
    scene = load_scene(scene_name)
    planner = MotionPlanner(scene)
    world = make_place_after_pick(scene, support, kind, seed, planner, movable, target)
    assert world is not None, "the pick before the place failed"
    return scene, planner, world, movable


def _pre_and_spot(problem):
    for goal in problem.goals:
        yield goal.pre[0].target.translation, goal.final[0].target.translation


@pytest.mark.parametrize(("scene_name", "target"), sorted(SIDE_OPENINGS))
def test_a_pre_place_in_a_side_opening_stands_in_front_of_it(scene_name, target):
    scene, planner, world, movable = _holding(scene_name, target)
    container = scene.object(target)
    problem = planner.problem("place", movable, target, world)
    frame = container.container_frame(container.pose, {})
    outward = frame.rotation @ container.container.opening  # world: out of the opening
    assert abs(outward[2]) < 1e-9, "an opening at a side"
    expected = PRE_PLACE_BACKOFF * outward + np.array([0.0, 0.0, PRE_PLACE_HEIGHT])
    assert problem.goals
    for pre, spot in _pre_and_spot(problem):
        assert container.contains(spot, container.pose, {})
        np.testing.assert_allclose(pre - spot, expected, atol=1e-12)


def test_the_openings_face_three_ways():
    """The cases above are not one orientation three times."""
    faces = set()
    for scene_name, target in SIDE_OPENINGS:
        container = load_scene(scene_name).object(target)
        out = container.container_frame(container.pose, {}).rotation @ container.container.opening
        faces.add(tuple(np.round(out, 6)))
    assert len(faces) == 3


@pytest.mark.parametrize(
    ("held_for", "target"),
    [("shelf", "tea_table"), ("shelf", "counter"), ("drawer_unit", "drawer_unit")],
)
def test_a_pre_place_on_a_support_or_into_a_drawer_is_straight_above(held_for, target):
    _, planner, world, movable = _holding("kitchen", held_for)
    problem = planner.problem("place", movable, target, world)
    assert problem.goals
    for pre, spot in _pre_and_spot(problem):
        np.testing.assert_allclose(pre - spot, [0, 0, PRE_PLACE_HEIGHT], atol=1e-12)


def test_the_coffee_can_goes_into_the_shelf_from_the_desks_corner():
    """Every candidate of this place ended 3-25 cm deep in the shelf's side, in the transit's
    last segment, with the pre-place inside the shelf."""
    _, planner, world, movable = _holding("kitchen", "shelf")
    outcome = planner.plan("place", movable, "shelf", world, deadline=time.monotonic() + 60)
    assert outcome.attempts <= 2
    assert outcome.trajectory.positions
