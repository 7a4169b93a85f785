"""The MPC's detour around people its reference walks into (services/mpc/detour.py), and the
encounters bench's oracle of which crowds a robot could have avoided
(benchmarks/avoidability.py)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import ndimage

from benchmarks.avoidability import CELL, avoidability
from schemas import AddPedestrian
from services.core.clearance_grid import ClearanceGrid
from services.core.robot_model import load_robot
from services.core.scene import load_scene
from services.mpc.box_clearance import BoxClearance, base_box
from services.mpc.detour import (
    SUBCELLS,
    BaseBody,
    DetourSettings,
    _disc,
    _grown,
    base_body,
    conflicts,
    detour,
    subcells,
)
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
def floor(household, robot) -> BoxClearance:
    world = World(household)
    return BoxClearance(
        ClearanceGrid.of_scene(household, world.poses, world.joints, 0.08), base_box(robot)
    )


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
    assert gaps.min() >= settings.clearance - floor.grid.cell  # the grid's resolution
    steps = np.linalg.norm(np.diff(path, axis=0), axis=1)
    assert steps.max() <= 0.8 * settings.speed_fraction * DT + floor.grid.cell
    assert np.linalg.norm(path[-1] - ref[-1, :2]) <= floor.grid.cell
    # without the detour the robot would be inside the person
    standing = np.array(
        [body.gaps(r[:2], 0.0, ped).min() for r, ped in zip(ref, person, strict=True)]
    )
    assert standing.min() < 0


def test_the_floor_clearance_of_many_points_is_each_points_cell(floor):
    """``ClearanceGrid.clearance_at`` (the detour's reference, all stages at once) reads the
    cells :meth:`ClearanceGrid.index` finds one by one, clipped at the grid's edges."""
    rng = np.random.default_rng(5)
    lo, hi = (
        floor.grid.origin - 1.0,
        floor.grid.origin + np.array(floor.grid.shape) * floor.grid.cell + 1.0,
    )
    points = np.column_stack([rng.uniform(lo, hi, size=(300, 2)), rng.normal(size=300)])
    one_by_one = [floor.grid.clearance[floor.grid.index(p)] for p in points]
    np.testing.assert_array_equal(floor.grid.clearance_at(points), one_by_one)


def test_a_stamp_is_the_same_when_asked_again_and_differs_with_its_reach(robot):
    """The stamps kept from tick to tick: the same cells for the same heading and reach, the
    person's reach honoured (a larger one covers more)."""
    fresh = base_body(robot)  # its own cache
    first = fresh.stamp(0.3, 0.4, 0.08)
    assert fresh.stamp(0.3, 0.4, 0.08) is first
    np.testing.assert_array_equal(first, fresh._stamp(0.3, 0.4, 0.08, (0, 0)))
    wider = fresh.stamp(0.3, 0.6, 0.08)
    assert wider.sum() > first.sum()


def test_a_stamp_is_exact_to_the_person_s_sub_cell(body):
    """For people anywhere in a cell: every base centre the stamp leaves free keeps every
    sphere ``reach`` off the person's exact place, and every one it blocks comes within
    ``reach`` and the sub-cell's half diagonal (1.4 cm at 0.08 m cells, against the 5.7 cm
    of a stamp drawn for anywhere in the cell, which in a corner between two standing people
    left no room where there was 0.1 m)."""
    cell, reach, heading = 0.08, 0.28, 0.7
    rng = np.random.default_rng(5)
    c, s = np.cos(heading), np.sin(heading)
    world_centres = body.centres @ np.array([[c, s], [-s, c]])
    slack = cell * np.sqrt(0.5) / SUBCELLS
    for person in rng.uniform(-3.0, 3.0, size=(40, 2)):
        (ci, cj), (si, sj) = (a.tolist() for a in subcells(person / cell))
        stamp = body.stamp(heading, reach, cell, (si, sj))
        k = stamp.shape[0] // 2
        ii, jj = np.mgrid[-k : k + 1, -k : k + 1]
        base = np.stack([(ci + ii) * cell, (cj + jj) * cell], axis=-1)  # cell centres
        gaps = np.min(
            [
                np.linalg.norm(base + o - person, axis=-1) - r
                for o, r in zip(world_centres, body.radii, strict=True)
            ],
            axis=0,
        )
        assert gaps[~stamp].min() >= reach
        assert gaps[stamp].max() < reach + 2 * slack + 1e-12


def test_every_point_lies_in_its_nearest_cell_s_sub_cell():
    """The search works out every person's cell and sub-cell at every stage at once: each
    point's cell is the nearest one, and the point lies in the sub-cell it is given, on the
    cells' edges as well (the half, the sub-cells' quarters)."""
    rng = np.random.default_rng(3)
    edges = np.arange(-40, 40) / SUBCELLS - 0.5
    fractional = np.concatenate([rng.uniform(-60.0, 60.0, 400), edges, edges + 1e-12])
    cells, subs = subcells(fractional.reshape(4, -1))
    cells, subs = cells.ravel(), subs.ravel()
    assert cells.dtype.kind == subs.dtype.kind == "i"
    offset = fractional - cells + 0.5  # in [0, 1) within the nearest cell
    assert np.all((offset >= 0.0) & (offset < 1.0))
    assert np.all((subs >= 0) & (subs < SUBCELLS))
    assert np.all(subs / SUBCELLS <= offset) and np.all(offset < (subs + 1) / SUBCELLS)
    # a point on a sub-cell's lower edge is in that sub-cell
    on_edges = subcells(edges)[1]
    assert on_edges.tolist() == (np.arange(-40, 40) % SUBCELLS).tolist()


@pytest.mark.parametrize("reach", [0.03, 0.084, 0.12, 0.168, 0.3])
def test_a_search_step_grows_the_reached_cells_by_the_disc_of_its_reach(reach):
    """A step reaches every cell within its reach and half a cell: the reached set grown by
    rows of the disc is scipy's dilation by the disc, up to the window's edges."""
    cell = 0.08
    k = int(np.ceil(reach / cell))
    disc = np.hypot(*np.mgrid[-k : k + 1, -k : k + 1]) * cell <= reach + cell / 2
    rng = np.random.default_rng(int(reach * 1000))
    for density in (0.01, 0.1, 0.5):
        mask = rng.random((37, 52)) < density
        mask[0, :3] = mask[-1, -2:] = True  # reached cells on the edges too
        expected = ndimage.binary_dilation(mask, structure=disc)
        np.testing.assert_array_equal(_grown(mask, _disc(reach, cell)), expected)


def test_a_reference_clear_of_people_does_not_conflict(body):
    ref = _standing_reference(1.5, 0.0)
    passing = _walker([4.0, 2.2], [-0.6, 0.0])  # 2.2 m to the side
    assert not conflicts(ref, passing, body, DetourSettings().trigger)


def test_the_detour_stays_off_the_furniture_and_inside_the_room(body, floor, household, robot):
    """Backed against the south wall, a person coming straight at the robot along the wall:
    the detour never brings the base's box nearer a wall or a footprint than
    ``box_margin``, at the reference's heading (the box, not its centre: the box reaches
    0.40-0.62 m from its centre as it turns)."""
    settings = DetourSettings()
    y = household.bounds_min[1] + 0.75  # the box 0.15-0.36 m off the wall at the start
    for heading in (0.0, 0.6, np.pi / 2):
        ref = _standing_reference(1.0, y, heading)
        person = _walker([3.5, y], [-0.6, 0.0])
        path = detour(ref[0, :2], ref, person, DT, 0.8, floor, body, settings)
        assert np.linalg.norm(path - ref[:, :2], axis=1).max() > 0.3  # it did step aside
        half = base_box(robot)
        c, s = np.cos(heading), np.sin(heading)
        corners = np.array([[sx * half[0], sy * half[1]] for sx in (-1, 1) for sy in (-1, 1)])
        world_corners = path[:, None, :] + corners @ np.array([[c, s], [-s, c]])
        assert world_corners[..., 1].min() >= household.bounds_min[1] + settings.box_margin
        assert np.all(floor.at_points(np.column_stack([path, ref[:, 2]])) >= settings.box_margin)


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


def _corner_trap(household, stop: float) -> tuple[World, np.ndarray]:
    """The robot in the room's south-west corner, three people arriving from the north, the
    east and the north-east and stopping ``stop`` (m) from its centre (the third at 0.75 of
    that along each axis)."""
    corner = household.bounds_min[:2] + 0.6

    def at(dx: float, dy: float) -> list[float]:
        return list(corner + np.array([dx, dy]))

    world = _with_people(
        household,
        corner,
        [
            (at(0.0, 2.0), [at(0.0, stop)], 0.7),
            (at(2.0, 0.0), [at(stop, 0.0)], 0.7),
            (at(1.6, 1.6), [at(0.75 * stop, 0.75 * stop)], 0.7),
        ],
    )
    return world, np.array([*corner, 0.0])


def test_the_oracle_counts_a_passer_by_as_avoidable_and_a_corner_trap_as_not(robot, household):
    """One person walking through the robot's spot in the open: avoidable (step aside). The
    robot in the room's corner with people stopping against it 0.55 m off: no robot could
    have kept clear. Stopping 0.7 m off they leave room for the largest disc the base always
    covers (0.52 m), which the oracle used to count as the robot, but not for the base's own
    spheres and box at any heading: set aside too. Stopping 0.9 m off they leave a refuge,
    and the pose the oracle gives for it keeps the base's box in the room and its spheres off
    every person (to the grid's favour: a half cell's diagonal)."""
    world = _with_people(household, [1.5, 0.0], [([4.0, 0.0], [[1.5, 0.0], [-1.0, 0.0]], 0.6)])
    assert avoidability(world, robot, np.array([1.5, 0.0, 0.0]), until=20.0).avoidable
    for stop in (0.55, 0.7):
        world, start = _corner_trap(household, stop)
        answer = avoidability(world, robot, start, until=20.0)
        assert not answer.avoidable, stop
        assert answer.trapped_at is not None and answer.trapped_at < 4.0
    world, start = _corner_trap(household, 0.9)
    answer = avoidability(world, robot, start, until=20.0)
    assert answer.avoidable and answer.refuge is not None
    slack = CELL * np.sqrt(0.5)
    x, y, heading = answer.refuge
    for p in world.pedestrians.values():
        p.step(20.0)
    standing = np.array([[*p.position, p.radius] for p in world.pedestrians.values()])
    assert base_body(robot).gaps(np.array([x, y]), heading, standing).min() >= -slack
    c, s = np.cos(heading), np.sin(heading)
    half = base_box(robot)
    corners = np.array([[a * half[0], b * half[1]] for a in (-1, 1) for b in (-1, 1)])
    corners = corners @ np.array([[c, s], [-s, c]]) + [x, y]
    assert np.all(corners >= household.bounds_min[:2] - slack)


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
    start = np.asarray(plan.trajectory.positions)[0, :3]
    until = float(plan.trajectory.times[-1]) + 30.0
    assert avoidability(world, robot, start, until=until).avoidable
    options = MpcOptions() if with_detour else MpcOptions(detour=None)
    out = track(world, Controller(robot, scene, options), plan.trajectory, limit_s=until)
    touched = [c for c in out.contacts if "pedestrian:" in c]
    if with_detour:
        assert not touched and out.nearest_pedestrian > 0.03, out.nearest_pedestrian
    else:
        assert touched and out.nearest_pedestrian < -0.1, out.nearest_pedestrian


@pytest.mark.parametrize("offset", [(0.11, -0.20), (0.05, 0.05), (-0.17, 0.03), (0.3, 0.25)])
def test_after_a_detour_the_base_rejoins_its_reference_from_any_offset(body, floor, offset):
    """A detour has left the base ``offset`` (m) off its standing reference, the people
    gone by: ticking on (the base where the last tick's detour put it a stage later), the
    detour brings it back within ``rejoined`` of the reference, so that the detour ends.
    Drawing each tick's path a share of the way from the last one to the reference (on the
    grid's cells) stalled it for good 0.23 m off in the encounters bench: a fifth of the way
    was less than half a cell, so the nearest cell stayed the same."""
    settings = DetourSettings()
    ref = _standing_reference(1.5, 0.0)
    far_away = _walker([4.5, 2.5], [0.0, 0.0])  # standing, so the detour is still asked
    base = ref[0, :2] + np.asarray(offset)
    last = np.tile(base, (STAGES, 1))
    for _tick in range(60):  # 3 s
        if np.linalg.norm(base - ref[0, :2]) <= settings.rejoined:
            break
        previous = np.vstack([last[1:], last[-1:]])
        last = detour(base, ref, far_away, DT, 0.8, floor, body, settings, previous)
        base = last[1]
    assert np.linalg.norm(base - ref[0, :2]) <= settings.rejoined, base


def test_the_disc_search_is_not_taken_where_the_real_body_finds_a_way(body, floor):
    """A person stands 0.85 m from the robot's goal, in line with a corner of the base (its
    spheres reach 0.71 m out there, the inscribed disc 0.52 m): at the goal the base is 0.11 m
    inside them, the disc 0.08 m clear. The base's own searches get through by backing off,
    from inside the margin (the clearance they ask opens from the gap they start at); the
    disc's ends nearer the goal, but only a smaller robot could follow it. Preferring the
    nearer end took the robot 0.13 m into a person in the encounters bench, and before the
    opening margin the base's searches could not start from inside a margin at all."""
    settings = DetourSettings()
    corner = float(np.arctan2(*body.centres[0][::-1]))  # the heading that points one ahead
    ref = _standing_reference(1.5, 0.0, corner)
    standing = _walker([2.35, 0.0], [0.0, 0.0])
    assert body.gaps(ref[0, :2], corner, standing[0]).min() < -0.1
    assert body.inscribed.gaps(ref[0, :2], corner, standing[0]).min() > 0.05
    path = detour(ref[0, :2], ref, standing, DT, 0.8, floor, body, settings)
    gaps = np.array(
        [body.gaps(p, corner, ped).min() for p, ped in zip(path, standing, strict=True)]
    )
    assert gaps[20:].min() >= settings.tight_clearance, gaps[20:].min()  # clear within 1 s


@pytest.mark.slow
@pytest.mark.parametrize(
    "scene_name, seed", [("household", 4), ("household", 8), ("household", 14)]
)
def test_a_crowd_converging_on_the_robot_is_kept_off(scene_name, seed):
    """Five (seed 4), three (seed 8) and four (seed 14) people walking from all sides through
    the base's planned pick by the tea table, as the encounters bench puts them; the oracle
    counts them avoidable. Every sphere stays off every person. Before the detour took the
    base's own searches over the inscribed disc's and the OCP's warm start was moved onto the
    detour, the robot ended 0.165 m and 0.158 m inside a person (seeds 4, 8); before the
    search at the full speed limit was tried ahead of the disc's, 0.60 m (seed 14)."""
    from benchmarks.encounters import run_encounter

    out = run_encounter(scene_name, seed)
    assert out.outcome == "run" and out.avoidable
    assert not out.collided and out.nearest > 0.0, out.nearest


def test_the_box_clearance_is_the_base_boxs_distance_to_the_furniture(floor, robot):
    """``BoxClearance``: where it reads clear by 0.1 m, every point of the base's box at that
    pose lies in free cells; where it reads 0, some point of the box grown by half a cell's
    diagonal (and half a cell more for the sampling) lies in an obstacle's cell; and many
    poses at once read as one by one."""
    rng = np.random.default_rng(3)
    grid, half = floor.grid, base_box(robot)
    lo, hi = grid.origin + 0.5, grid.origin + np.array(grid.shape) * grid.cell - 0.5
    poses = np.column_stack([rng.uniform(lo, hi, size=(400, 2)), rng.uniform(-4, 4, 400)])
    field = floor.at_points(poses)
    one_by_one = [floor.at(h)[grid.index(p[:2])] for p, h in zip(poses, poses[:, 2], strict=True)]
    np.testing.assert_array_equal(field, one_by_one)
    u, v = np.meshgrid(np.linspace(-1, 1, 25), np.linspace(-1, 1, 25))
    clear = far = 0
    for (x, y, h), d in zip(poses, field, strict=True):
        i, j = grid.index([x, y])
        centre = grid.origin + (np.array([i, j]) + 0.5) * grid.cell  # the field is per cell
        for grow, expect_free in ((0.0, True), (grid.cell * (np.sqrt(0.5) + 0.5), False)):
            if (expect_free and d < 0.1) or (not expect_free and d > 0.0):
                continue
            c, s = np.cos(h), np.sin(h)
            a, b = u.ravel() * (half[0] + grow), v.ravel() * (half[1] + grow)
            points = centre + np.column_stack([c * a - s * b, s * a + c * b])
            inside = grid.clearance_at(points) > 0.0
            if expect_free:
                assert inside.all()
                clear += 1
            else:
                assert not inside.all()
                far += 1
    assert clear > 50 and far > 20  # both kinds of pose were checked
