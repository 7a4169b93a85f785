"""The MPC's detour around people its reference walks into (services/mpc/detour.py), and the
encounters bench's oracle of which crowds a robot could have avoided
(benchmarks/avoidability.py)."""

from __future__ import annotations

import numpy as np
import pytest

from benchmarks.avoidability import avoidability, inscribed_base_radius
from schemas import AddPedestrian
from services.core.clearance_grid import ClearanceGrid
from services.core.robot_model import load_robot
from services.core.scene import load_scene
from services.mpc.detour import BaseBody, DetourSettings, conflicts, detour
from services.mpc.detouring import base_body
from services.sim.interventions import apply_intervention
from services.sim.world import World

DT, STAGES = 0.05, 101  # the MPC's stage period (s) and its horizon's stages


@pytest.fixture(scope="module")
def robot():
    return load_robot()


@pytest.fixture(scope="module")
def body(robot) -> BaseBody:
    return base_body(robot)


@pytest.fixture(scope="module")
def household():
    return load_scene("household")


@pytest.fixture(scope="module")
def floor(household) -> ClearanceGrid:
    world = World(household)
    return ClearanceGrid.of_scene(household, world.poses, world.joints, 0.08)


def _walker(start, velocity, radius=0.25) -> np.ndarray:
    """(STAGES, 1, 3): one person at constant velocity, as Eq. 6 predicts them."""
    t = DT * np.arange(STAGES)
    out = np.empty((STAGES, 1, 3))
    out[:, 0, :2] = np.asarray(start) + np.outer(t, velocity)
    out[:, 0, 2] = radius
    return out


def _standing_reference(x: float, y: float, heading: float = 0.0) -> np.ndarray:
    return np.tile([x, y, heading], (STAGES, 1))


def test_a_person_walking_through_a_standing_robot_gets_a_detour_that_keeps_the_margin(body, floor):
    """The robot waits at (1.5, 0) (the household's open middle) while a person walks at it
    from 2.1 m away at 0.8 m/s: the reference conflicts; the detour starts at the robot,
    keeps every base sphere Eq. 5's margin (0.15 m) off the person at every stage, within
    the search's speed, and comes back to the reference once the person has passed."""
    settings = DetourSettings()
    ref = _standing_reference(1.5, 0.0)
    person = _walker([3.6, 0.05], [-0.8, 0.0])
    assert conflicts(ref, person, body, settings.trigger)
    path = detour(ref[0, :2], ref, person, DT, 0.8, floor, body, settings)
    assert np.allclose(path[0], ref[0, :2])
    gaps = np.array([body.gaps(p, 0.0, ped).min() for p, ped in zip(path, person, strict=True)])
    assert gaps.min() >= settings.clearance - floor.cell  # the grid's resolution
    steps = np.linalg.norm(np.diff(path, axis=0), axis=1)
    assert steps.max() <= 0.8 * settings.speed_fraction * DT + floor.cell
    assert np.linalg.norm(path[-1] - ref[-1, :2]) <= floor.cell
    # without the detour the robot would be inside the person
    standing = np.array(
        [body.gaps(r[:2], 0.0, ped).min() for r, ped in zip(ref, person, strict=True)]
    )
    assert standing.min() < 0


def test_the_floor_clearance_of_many_points_is_each_points_cell(floor):
    """``ClearanceGrid.clearance_at`` (the detour's reference, all stages at once) reads the
    cells :meth:`ClearanceGrid.index` finds one by one, clipped at the grid's edges."""
    rng = np.random.default_rng(5)
    lo, hi = floor.origin - 1.0, floor.origin + np.array(floor.shape) * floor.cell + 1.0
    points = np.column_stack([rng.uniform(lo, hi, size=(300, 2)), rng.normal(size=300)])
    one_by_one = [floor.clearance[floor.index(p)] for p in points]
    np.testing.assert_array_equal(floor.clearance_at(points), one_by_one)


def test_a_stamp_is_the_same_when_asked_again_and_differs_with_its_reach(robot):
    """The stamps kept from tick to tick: the same cells for the same heading and reach, the
    person's reach honoured (a larger one covers more)."""
    fresh = base_body(robot)  # its own cache
    first = fresh.stamp(0.3, 0.4, 0.08)
    assert fresh.stamp(0.3, 0.4, 0.08) is first
    np.testing.assert_array_equal(first, fresh._stamp(0.3, 0.4, 0.08))
    wider = fresh.stamp(0.3, 0.6, 0.08)
    assert wider.sum() > first.sum()


def test_a_reference_clear_of_people_does_not_conflict(body):
    ref = _standing_reference(1.5, 0.0)
    passing = _walker([4.0, 2.2], [-0.6, 0.0])  # 2.2 m to the side
    assert not conflicts(ref, passing, body, DetourSettings().trigger)


def test_the_detour_stays_off_the_furniture_and_inside_the_room(body, floor, household):
    """Backed against the south wall, a person coming straight at the robot along the wall:
    the detour never takes the base's centre nearer a wall or a footprint than the base
    fits (the floor of DetourSettings)."""
    settings = DetourSettings()
    y = household.bounds_min[1] + 0.6
    ref = _standing_reference(1.0, y)
    person = _walker([3.5, y], [-0.6, 0.0])
    path = detour(ref[0, :2], ref, person, DT, 0.8, floor, body, settings)
    clearance = np.array([floor.clearance[floor.index(p)] for p in path])
    assert clearance.min() >= settings.furniture_floor - floor.cell
    assert np.all(path[:, 1] >= household.bounds_min[1] + settings.furniture_floor - floor.cell)


def test_with_no_way_out_the_detour_keeps_clear_as_long_as_it_can_then_stands(body, floor):
    """Eight people closing in from every side at once: no path keeps clear to the end; the
    detour is the one that lasts longest and it ends standing, never None."""
    settings = DetourSettings()
    ref = _standing_reference(1.5, 0.0)
    angles = np.linspace(0, 2 * np.pi, 8, endpoint=False)
    ring = np.stack([np.cos(angles), np.sin(angles)], 1)
    people = np.concatenate(
        [_walker(np.array([1.5, 0.0]) + 2.0 * d, -0.5 * d) for d in ring], axis=1
    )
    path = detour(ref[0, :2], ref, people, DT, 0.8, floor, body, settings)
    assert path.shape == (STAGES, 2)
    assert np.allclose(path[-10:], path[-1])


def test_the_oracle_disc_is_what_the_base_spheres_cover(robot):
    """Four 0.4 m spheres at (+-0.24, +-0.2) m: the disc they cover at every heading reaches
    0.2 + sqrt(0.4^2 - 0.24^2) = 0.52 m (across the base)."""
    assert inscribed_base_radius(robot) == pytest.approx(0.2 + np.sqrt(0.4**2 - 0.24**2), abs=2e-3)


def _with_people(scene, base, people) -> World:
    world = World(scene)
    world.set_configuration(np.array([*base, 0.0]), world.q[3:])
    for k, (start, waypoints, speed) in enumerate(people):
        apply_intervention(
            world,
            AddPedestrian(
                kind="add_pedestrian", id=f"p{k}", position=start, waypoints=waypoints, speed=speed
            ),
        )
    return world


def test_the_oracle_counts_a_passer_by_as_avoidable_and_a_corner_trap_as_not(robot, household):
    """One person walking through the robot's spot in the open: avoidable (step aside). The
    robot in the room's south-west corner with people arriving from the north and the east and
    stopping against it: no robot could have kept clear."""
    world = _with_people(household, [1.5, 0.0], [([4.0, 0.0], [[1.5, 0.0], [-1.0, 0.0]], 0.6)])
    assert avoidability(world, robot, np.array([1.5, 0.0]), until=20.0).avoidable
    lo = household.bounds_min[:2]
    corner = lo + 0.6
    world = _with_people(
        household,
        corner,
        [
            (list(corner + np.array([0.0, 2.0])), [list(corner + np.array([0.0, 0.55]))], 0.7),
            (list(corner + np.array([2.0, 0.0])), [list(corner + np.array([0.55, 0.0]))], 0.7),
            (list(corner + np.array([1.6, 1.6])), [list(corner + np.array([0.5, 0.5]))], 0.7),
        ],
    )
    answer = avoidability(world, robot, corner, until=20.0)
    assert not answer.avoidable
    assert answer.trapped_at is not None and answer.trapped_at < 4.0


@pytest.fixture(scope="module")
def kitchen_pick():
    """A pick of the kitchen's tea box from the desk's corner, and one person who walks
    straight through the base's planned path while the arm reaches (the encounters bench's
    crowd for this seed: the bench's own generator, not a hand-placed person)."""
    from benchmarks.encounters import _crowd, _load
    from services.motion_planner import MotionPlanner
    from tests.harness.action_cases import make_pick_from

    scene, robot = load_scene("kitchen"), load_robot()
    case = make_pick_from(scene, "tea_box", "desk", "corner", 7)
    plan = MotionPlanner(scene, robot).plan("pick", "tea_box", None, case.world, rng_seed=7)

    def world() -> World:
        w = World(scene, check_contacts=True)
        _load(w, case.world)
        positions, times = np.asarray(plan.trajectory.positions), np.asarray(plan.trajectory.times)
        people = _crowd(w, positions[:, :2], times, np.random.default_rng(1007))
        assert len(people) == 1
        return w

    return scene, robot, plan, world


@pytest.mark.slow
# the barrier-only run shows the test can fail without the detour: left to `make test-full`
@pytest.mark.parametrize("with_detour", [True, pytest.param(False, marks=pytest.mark.full)])
def test_the_detour_keeps_the_robot_off_a_person_that_the_barrier_alone_lets_it_walk_into(
    kitchen_pick, with_detour
):
    """The oracle says a robot could have kept clear. With the detour the MPC does, every
    sphere 3 cm or more off the person; with the barriers alone (MpcOptions.detour = None) the
    robot stood still while the person walked into it, 0.5 m deep."""
    from services.mpc.controller import Controller
    from services.mpc.options import MpcOptions
    from tests.harness.closed_loop import track

    scene, robot, plan, make_world = kitchen_pick
    world = make_world()
    start = np.asarray(plan.trajectory.positions)[0, :2]
    until = float(plan.trajectory.times[-1]) + 30.0
    assert avoidability(world, robot, start, until=until).avoidable
    options = MpcOptions() if with_detour else MpcOptions(detour=None)
    out = track(world, Controller(robot, scene, options), plan.trajectory, limit_s=until)
    touched = [c for c in out.contacts if "pedestrian:" in c]
    if with_detour:
        assert not touched and out.nearest_pedestrian > 0.03, out.nearest_pedestrian
    else:
        assert touched and out.nearest_pedestrian < -0.1, out.nearest_pedestrian
