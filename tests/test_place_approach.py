"""A place into a container that opens at a side comes in through the opening: its pre-place
stands in front of the opening, as a pick's pre-grasp stands back from the object, and not
straight above the spot, inside the container, where the transit swept the object through the
container's side to reach it. A place on a support or into a drawer still comes from above."""

from __future__ import annotations

import time

import numpy as np
import pytest

from services.core.scene import load_scene
from services.motion_planner import MotionPlanner
from services.motion_planner.actions.place import PRE_PLACE_BACKOFF, PRE_PLACE_HEIGHT
from tests.harness.action_cases import make_place_after_pick


@pytest.fixture(scope="module")
def kitchen():
    return load_scene("kitchen")


@pytest.fixture(scope="module")
def planner(kitchen):
    return MotionPlanner(kitchen)


@pytest.fixture(scope="module")
def holding_the_coffee_can(kitchen, planner):
    """The coffee can taken from the desk's corner (the kitchen bench's start of seed 9),
    told it goes into the shelf next."""
    world = make_place_after_pick(kitchen, "desk", "corner", 9, planner, "coffee_can", "shelf")
    assert world is not None
    return world


def _pre_and_spot(problem):
    for goal in problem.goals:
        yield goal.pre[0].target.translation, goal.final[0].target.translation


def test_a_pre_place_for_a_shelf_stands_in_front_of_its_opening(
    kitchen, planner, holding_the_coffee_can
):
    shelf = kitchen.object("shelf")
    problem = planner.problem("place", "coffee_can", "shelf", holding_the_coffee_can)
    outward = shelf.pose.rotation @ shelf.container.opening  # world: out of the opening
    assert outward[0] == pytest.approx(1.0)  # the kitchen's shelf opens into the room (+x)
    for pre, spot in _pre_and_spot(problem):
        assert shelf.contains(spot, shelf.pose, {})
        np.testing.assert_allclose(pre - spot, [PRE_PLACE_BACKOFF, 0, PRE_PLACE_HEIGHT], atol=1e-12)


def test_a_pre_place_on_a_support_or_into_a_drawer_is_straight_above(
    kitchen, planner, holding_the_coffee_can
):
    for target in ("tea_table", "counter"):
        problem = planner.problem("place", "coffee_can", target, holding_the_coffee_can)
        for pre, spot in _pre_and_spot(problem):
            np.testing.assert_allclose(pre - spot, [0, 0, PRE_PLACE_HEIGHT], atol=1e-12)


def test_the_coffee_can_goes_into_the_shelf_from_the_desks_corner(planner, holding_the_coffee_can):
    """Every candidate of this place ended 5-10 cm deep in the shelf's side with the
    pre-place inside the shelf."""
    outcome = planner.plan(
        "place", "coffee_can", "shelf", holding_the_coffee_can, deadline=time.monotonic() + 60
    )
    assert outcome.attempts <= 2
    assert outcome.trajectory.positions
