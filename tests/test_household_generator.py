"""The seeded household generator: valid by construction, deterministic, written and read
back as any scene file, every movable standing free on or in a holder, the goal well-formed."""

from __future__ import annotations

import numpy as np
import pytest

from services.core.goals import check_goal
from services.core.household_generator import HouseholdOptions, generate_household
from services.core.scene import build_scene, load_scene
from services.perception.tracker import Tracker
from services.sim.interventions import first_overlap
from services.sim.world import World
from services.state_validator.rules import facts_of

SEEDS = range(20)


@pytest.mark.parametrize("seed", SEEDS)
def test_a_generated_household_is_valid_and_reads_back_from_its_file(seed, tmp_path):
    household = generate_household(seed)
    path = household.write(tmp_path / "household.yaml")
    scene = load_scene(path)  # every key validated again, the URDFs resolved from robots/
    assert scene.name == household.scene.name
    supports = [n for n, o in scene.objects.items() if o.support is not None]
    assert 2 <= len(supports) <= 4
    assert 1 <= len(scene.movables) <= 4
    world = World(scene, check_contacts=True)
    for name in scene.objects:
        assert first_overlap(world, name) is None, (seed, name)
    report = world.step(0.005)
    assert not report.contacts and report.min_distance > 0.3  # the robot starts in the open
    facts = facts_of(scene, Tracker().update(world.ground_truth()))
    for movable in scene.movables:  # each stands on a support or in a container
        assert any(
            f.startswith(f"(on {movable} ") or f.startswith(f"(inside {movable} ") for f in facts
        ), (seed, movable, facts)
    assert check_goal(scene, household.goal) == household.goal
    for fact in household.goal:  # a goal moves things: no object's wanted place is where it is
        if fact.startswith(("(on ", "(inside ")):
            assert fact not in facts


def test_the_same_seed_gives_the_same_household_and_others_differ():
    a, b = generate_household(7), generate_household(7)
    assert a.scene == b.scene and a.goal == b.goal
    layouts = {tuple(o.name for o in generate_household(s).scene.objects) for s in SEEDS}
    assert len(layouts) > 5


def test_every_piece_stands_against_a_wall_facing_the_room():
    """Each piece's back is within a few cm of a wall and its front faces the room's inside, so
    the robot can stand in front of it."""
    for seed in SEEDS:
        household = generate_household(seed)
        scene = build_scene(household.scene)
        lo, hi = scene.bounds_min, scene.bounds_max
        for name, obj in scene.objects.items():
            if obj.movable is not None:
                continue
            x, y = obj.pose.translation[:2]
            gaps = [x - lo[0], hi[0] - x, y - lo[1], hi[1] - y]
            assert min(gaps) < 0.36, (seed, name, gaps)


def test_a_box_in_a_side_opening_stands_end_on_to_it_so_a_hand_fits_across_it():
    from services.core.grasp_kinds import opens_up

    checked = 0
    for seed in range(40):
        household = generate_household(seed, HouseholdOptions(movables=(2, 4)))
        scene = build_scene(household.scene)
        world = World(scene, check_contacts=False)
        facts = facts_of(scene, Tracker().update(world.ground_truth()))
        for name in scene.movables:
            holder = next(
                (f.split()[2][:-1] for f in facts if f.startswith(f"(inside {name} ")), None
            )
            box = scene.objects[name].movable.half_box
            if holder is None or box is None:
                continue
            opening = scene.objects[holder].container.opening
            if opens_up(opening):
                continue
            out = world.poses[holder].rotation @ opening
            long_axis = world.poses[name].rotation[:, int(np.argmax(box[:2]))]
            # within 0.35 rad of the opening's normal, either end out
            assert abs(float(long_axis @ out)) > np.cos(0.36), (seed, name, holder)
            checked += 1
    assert checked >= 3  # the draws put boxes in cabinets and shelves


def test_options_bound_the_draws():
    options = HouseholdOptions(supports=(3, 3), movables=(2, 2), container_chance=1.0)
    for seed in range(5):
        scene = build_scene(generate_household(seed, options).scene)
        assert len([o for o in scene.objects.values() if o.support is not None]) == 3
        assert len(scene.movables) == 2
        assert {"cabinet", "shelf", "drawer_unit"} <= set(scene.objects)
        assert np.all(scene.bounds_max - scene.bounds_min >= 4.5)


def test_smmp_scene_generate_writes_a_scene_and_a_story_the_checks_accept(tmp_path):
    from typer.testing import CliRunner

    from services.cli.app import app
    from services.core.story_file import load_story

    path = tmp_path / "flat.yaml"
    result = CliRunner().invoke(app, ["scene", "generate", "3", str(path)])
    assert result.exit_code == 0, result.output
    scene = load_scene(path)
    story = load_story(scene)  # beside the scene file, validated against it
    assert story.goal == generate_household(3).goal
    assert CliRunner().invoke(app, ["scene", "check", str(path)]).exit_code == 0


@pytest.mark.slow
def test_a_box_picked_with_the_base_beside_a_wall_is_placed_on_the_desk():
    """Generated household 0 (2-4 movables), as the in-process executive met it: the box just
    taken from the tea table by an arm reaching along the south wall, the base 0.7 m from the
    wall. Every seed path swung the arm through the wall on the way to its transit posture,
    and the SCO spent the whole 30 s budget on the first candidate (three times over); the
    seed that first steps the base away from the wall plans."""
    from pathlib import Path

    from schemas import MotionPlanRequest
    from services.motion_planner import MotionPlanner

    request = MotionPlanRequest.model_validate_json(
        (Path(__file__).parent / "scenes" / "requests" / "place_box_beside_a_wall.json").read_text()
    )
    scene = build_scene(generate_household(0, HouseholdOptions(movables=(2, 4))).scene)
    out = MotionPlanner(scene).plan(
        request.action, request.object, request.target, request.world, rng_seed=request.seed
    )
    assert out.trajectory.target == "desk" and out.sco.success


@pytest.mark.slow
def test_the_plan_does_not_depend_on_how_fast_the_machine_is(monkeypatch):
    """The same request gives the same plan on a machine twenty times slower (its clock run
    twenty times fast here): how long a candidate may be optimized is counted in QP solves, not
    seconds. With a 10 s budget per candidate, the household cabinet's pick (candidate 1:
    10.4 s of SCO here) went to another grasp on a slower machine, and the MPC then tracked a
    plan never seen in testing."""
    import time
    from pathlib import Path

    from schemas import MotionPlanRequest
    from services.motion_planner import MotionPlanner

    request = MotionPlanRequest.model_validate_json(
        (Path(__file__).parent / "scenes" / "requests" / "place_box_beside_a_wall.json").read_text()
    )
    scene = build_scene(generate_household(0, HouseholdOptions(movables=(2, 4))).scene)
    planner = MotionPlanner(scene)

    def plan():
        return planner.plan(
            request.action, request.object, request.target, request.world, rng_seed=request.seed
        )

    here = plan()
    real = time.monotonic
    origin = real()
    monkeypatch.setattr(time, "monotonic", lambda: origin + 20.0 * (real() - origin))
    slow = plan()
    assert slow.attempts == here.attempts
    assert slow.sco.qp_solves == here.sco.qp_solves
    np.testing.assert_allclose(slow.waypoints, here.waypoints)


def test_the_base_has_room_in_front_of_each_door_and_drawer_opened():
    """With its door or drawer open, every articulated piece has a base pose facing it (its
    centre 0.5-1.3 m out, anywhere along its width) whose collision spheres, the base as the
    motion planner and the MPC model it, keep 10 cm from everything (coal, sphere by shape).
    Generated household 16 had its cabinet 0.4 m across the corner from the counter on the
    next wall: with the door open no base pose in front of it kept these spheres off the door
    and the counter (-7 mm at best), and its goal failed on every candidate."""
    from services.core.household_generator import CONTAINERS
    from services.core.robot_model import load_robot

    robot = load_robot()
    checked = 0
    for seed in range(24):
        household = generate_household(seed, HouseholdOptions(movables=(2, 4)))
        scene = build_scene(household.scene)
        for name, obj in scene.objects.items():
            if obj.articulated is None:
                continue
            world = World(scene, check_contacts=False)
            world.set_joint(name, obj.articulated.joint, obj.articulated.open)
            shapes = world.shapes()
            piece, pose = CONTAINERS[name], world.poses[name]
            normal = pose.rotation[:2, :2] @ np.array(piece.front)
            front = pose.translation[:2] + normal * piece.depth / 2
            along = np.array([-normal[1], normal[0]])
            heading = float(np.arctan2(-normal[1], -normal[0]))

            best = max(
                _base_room(
                    robot,
                    np.array([*(front + normal * out + along * side), heading]),
                    world.arm,
                    shapes,
                )
                for out in np.arange(0.5, 1.31, 0.1)
                for side in np.linspace(-piece.width / 2, piece.width / 2, 5)
            )
            assert best >= 0.1, (seed, name, best)
            checked += 1
    assert checked >= 10


def _base_room(robot, base: np.ndarray, arm: np.ndarray, shapes) -> float:
    """The smallest distance (m) from the base's collision spheres at ``base`` (x, y, yaw) to
    any of ``shapes``."""
    import coal
    import pinocchio as pin

    from services.core.collision import pair_distance

    robot.forward(np.array([*base, *arm]))
    return min(
        pair_distance(
            coal.Sphere(s.radius),
            pin.SE3(np.eye(3), robot.data.oMf[s.frame_id].act(np.array(s.center))),
            shape.shape,
            shape.placement,
        ).distance
        for s in robot.spheres
        if s.link == "base_link"
        for shape in shapes
    )
