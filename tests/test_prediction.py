"""Eq. 6's prediction of the pedestrians (``services/mpc/terms/prediction.py``): constant
velocity, up to the room's walls, where a person stops."""

from __future__ import annotations

import numpy as np
import pytest

from schemas import TrackedPedestrian
from services.core.clearance_grid import ClearanceGrid
from services.core.scene import load_scene
from services.mpc.terms import predict_pedestrians

TIMES = np.arange(101) * 0.05  # the MPC's 5 s horizon


@pytest.fixture(scope="module")
def household():
    return load_scene("household")


@pytest.fixture(scope="module")
def walls(household):
    return ClearanceGrid.of_scene(household, {}, {}, 0.05, roles=("wall",))


def _person(position, velocity, radius=0.25) -> TrackedPedestrian:
    return TrackedPedestrian(
        id="p", position=list(position), velocity=list(velocity), radius=radius, last_seen=0.0
    )


def test_a_person_walking_at_a_wall_is_predicted_to_stop_at_it(household, walls):
    """A person 1 m from the south wall walking at it at 0.5 m/s: at constant velocity they
    would be 1.5 m beyond it at the horizon's end; predicted, they stop with their cylinder
    within a grid cell of the wall, and stay there."""
    south = household.bounds_min[1]
    person = _person([1.5, south + 1.0], [0.0, -0.5])
    free = predict_pedestrians([person], np.zeros(3), TIMES, 1)
    stopped = predict_pedestrians([person], np.zeros(3), TIMES, 1, walls)
    assert free[-1, 0, 1] == pytest.approx(south - 1.5)
    y = stopped[:, 0, 1]
    assert y.min() >= south + 0.25 - 0.05 - 1e-9
    assert y[-1] <= south + 0.25 + 0.1
    assert np.all(np.diff(y) <= 1e-12)  # it never turns back
    assert np.allclose(stopped[40:, 0, :2], stopped[-1, 0, :2])  # standing from 2 s on
    assert np.allclose(stopped[:10, 0, :2], free[:10, 0, :2])  # as before, while clear


def test_a_person_walking_along_a_wall_or_through_the_furniture_walks_on(household, walls):
    """Only walls stop a prediction: along the wall a person keeps their velocity, and
    furniture does not stop them (people walk round it)."""
    south = household.bounds_min[1]
    along = _person([0.0, south + 0.5], [0.5, 0.0])
    np.testing.assert_allclose(
        predict_pedestrians([along], np.zeros(3), TIMES, 1, walls),
        predict_pedestrians([along], np.zeros(3), TIMES, 1),
    )
    grid = ClearanceGrid.of_scene(household, {}, {}, 0.05)  # walls and furniture
    blocked = np.argwhere((grid.clearance <= 0.0) & (walls.clearance > 0.5))
    assert len(blocked), "the household has furniture away from the walls"
    inside = grid.origin + (blocked[len(blocked) // 2] + 0.5) * grid.cell
    toward = _person(inside - [1.0, 0.0], [0.5, 0.0])  # through a piece of furniture
    np.testing.assert_allclose(
        predict_pedestrians([toward], np.zeros(3), TIMES[:41], 1, walls),
        predict_pedestrians([toward], np.zeros(3), TIMES[:41], 1),
    )


def test_a_person_already_nearer_a_wall_than_their_radius_is_not_frozen(household, walls):
    """Tracking noise can put a person's cylinder into the wall: they are stopped only
    where they would come nearer still, so walking away from it they walk on."""
    south = household.bounds_min[1]
    person = _person([1.5, south + 0.2], [0.0, 0.5])
    np.testing.assert_allclose(
        predict_pedestrians([person], np.zeros(3), TIMES, 1, walls),
        predict_pedestrians([person], np.zeros(3), TIMES, 1),
    )
