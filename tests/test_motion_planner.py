"""The VKC motion planner on the household's standard actions, checked independently:
densely along the timed path with coal, at the goal, against the limits, on the door's arc."""

from __future__ import annotations

import itertools

import numpy as np
import pinocchio as pin
import pytest

from schemas import GroundTruth
from services.core.collision import pair_distance
from services.core.robot_model import load_robot
from services.core.scene import load_scene
from services.core.se3 import pose_to_se3
from services.motion_planner import MotionPlanner, PlanFailure, PlannerOptions, pipeline
from services.motion_planner.grasps import handle_grasps
from services.motion_planner.seed_path import seed_violation
from tests.harness.action_cases import ACTIONS, SPOT_CLASSES, make_case, make_pick_from_support

GRIPPER = {"gripper_link", "finger_left", "finger_right", "wrist_3_link"}


@pytest.fixture(scope="module")
def scene():
    return load_scene("household")


@pytest.fixture(scope="module")
def planner(scene):
    return MotionPlanner(scene)


def _poses(world: GroundTruth):
    return (
        {o.name: pose_to_se3(o.pose.position, o.pose.orientation) for o in world.objects},
        {o.name: dict(o.joints) for o in world.objects},
    )


def _dense(positions: np.ndarray, step: float = 0.01) -> list[np.ndarray]:
    out = [positions[0]]
    for a, b in itertools.pairwise(positions):
        n = max(1, int(np.ceil(np.abs(b - a).max() / step)))
        out += [a + (b - a) * t for t in np.linspace(0, 1, n + 1)[1:]]
    return out


def _min_distance_along(case, traj, scene) -> tuple[float, str]:
    """Link geometry (and the carried can) against the scene, every 1 cm / 0.01 rad."""
    robot = load_robot()
    poses, joints = _poses(case.world)
    x0 = np.concatenate([case.world.robot.base, case.world.robot.arm])
    name = case.object
    obj = scene.object(name)
    carried = None
    if case.action == "place" and obj.movable is not None:
        grasp = robot.tcp_pose(x0).actInv(poses[name])
        carried = (obj.shapes(pin.SE3.Identity(), {})[0].shape, grasp)
    door = obj.articulated.joint if (case.action == "place" and obj.articulated) else None
    held = door is not None  # on the way to a pick the gripper must clear its target too
    worst, where = np.inf, ""
    static = scene.static_shapes()
    for x in _dense(np.asarray(traj.positions)):
        q = x[:9]
        if door is not None:
            joints[name][door] = x[9]
        shapes = list(static)
        for other, o in scene.objects.items():
            if carried is not None and other == name:
                continue
            shapes += o.shapes(poses[other], joints[other])
        gdata = robot.update_geometry(q)
        bodies = [
            (robot.model.frames[g.parentFrame].name, g.geometry, gdata.oMg[i])
            for i, g in enumerate(robot.geom.geometryObjects)
        ]
        if carried is not None:
            bodies.append(("carried", carried[0], robot.tcp_pose(q) * carried[1]))
        for label, geometry, placement in bodies:
            for s in shapes:
                if s.owner == name and (label == "carried" or (label in GRIPPER and held)):
                    continue  # the gripper holds the handle; the can leaves its shelf
                d = pair_distance(geometry, placement, s.shape, s.placement).distance
                if d < worst:
                    worst, where = d, f"{label}|{s.owner}/{s.link}"
    return worst, where


def _assert_grasps_the_cylinder(tcp: pin.SE3, can: pin.SE3, half_height: float) -> None:
    """The TCP on the can's axis (1 cm), within its height, the fingers closing across the axis
    (1 degree) and the approach not from below: a grasp whatever its yaw, pitch or side."""
    local = can.actInv(tcp.translation)
    assert np.linalg.norm(local[:2]) < 0.01 and abs(local[2]) < half_height
    axis = can.rotation[:, 2]
    assert abs(float(tcp.rotation[:, 1] @ axis)) < np.sin(np.radians(1))
    assert float(tcp.rotation[:, 2] @ axis) < 1e-6


@pytest.mark.parametrize("action", ACTIONS)
@pytest.mark.parametrize("seed", [0, 1])
def test_plan_is_collision_free_reaches_its_goal_and_keeps_the_limits(scene, planner, action, seed):
    case = make_case(scene, action, seed)
    out = planner.plan(case.action, case.object, case.target, case.world)
    traj = out.trajectory
    X = np.asarray(traj.positions)
    V = np.asarray(traj.velocities)
    # densely collision-free (coal on every link, not only at the waypoints)
    worst, where = _min_distance_along(case, traj, scene)
    assert worst > -1e-3, f"{where} penetrates by {-worst:.4f} m"
    # limits: base speed in the base frame, angular speeds, joint ranges
    limit = 0.8 if case.action == "pick" else 0.5
    c, s = np.cos(X[:, 2]), np.sin(X[:, 2])
    vb = np.stack([c * V[:, 0] + s * V[:, 1], -s * V[:, 0] + c * V[:, 1]], axis=1)
    assert np.abs(vb).max() <= limit * 1.01
    assert np.abs(V[:, 2:9]).max() <= 0.5 * 1.01
    robot = load_robot()
    assert np.all(X[:, :9] >= robot.lower - 1e-9) and np.all(X[:, :9] <= robot.upper + 1e-9)
    assert np.allclose(X[0, :9], np.concatenate([case.world.robot.base, case.world.robot.arm]))
    # the goal, within 1 cm and 1 degree
    poses, joints = _poses(case.world)
    obj = scene.object(case.object)
    tcp = robot.tcp_pose(X[-1, :9])
    if case.action == "pick" and obj.articulated is not None:
        link = obj.link_pose("handle", poses[case.object], joints[case.object])
        errors = [
            (
                np.linalg.norm(tcp.translation - (link * g).translation),
                np.linalg.norm(pin.log3((link * g).rotation.T @ tcp.rotation)),
            )
            for g in handle_grasps()
        ]
        position, angle = min(errors, key=lambda e: e[0] + e[1])
        assert position < 0.01 and angle < np.radians(1)
    elif case.action == "pick":
        _assert_grasps_the_cylinder(tcp, poses[case.object], obj.movable.half_height)
    elif obj.articulated is not None:
        target = obj.articulated.open if case.target == "open" else obj.articulated.closed
        assert abs(X[-1, 9] - target) < np.radians(1)
    else:
        x0 = np.concatenate([case.world.robot.base, case.world.robot.arm])
        grasp = robot.tcp_pose(x0).actInv(poses[case.object])
        placed = tcp * grasp
        table = scene.object(case.target)
        local = poses[case.target].actInv(placed.translation)
        assert np.all(local[:2] > table.support.min) and np.all(local[:2] < table.support.max)
        assert abs(local[2] - (table.support.height + obj.movable.half_height)) < 0.02
        assert np.degrees(np.arccos(np.clip(placed.rotation[2, 2], -1, 1))) < 1.0


@pytest.mark.parametrize("action", ["open-door", "close-door"])
def test_handle_stays_on_the_doors_arc(scene, planner, action):
    case = make_case(scene, action, 3)
    out = planner.plan(case.action, case.object, case.target, case.world)
    robot = load_robot()
    cabinet = scene.object("cabinet")
    poses, _ = _poses(case.world)
    x0 = np.concatenate([case.world.robot.base, case.world.robot.arm])
    handle0 = cabinet.link_pose(
        "handle", poses["cabinet"], {"door_joint": case.world.objects[0].joints["door_joint"]}
    )
    grasp = robot.tcp_pose(x0).actInv(handle0)
    X = np.asarray(out.trajectory.positions)
    assert abs(X[-1, 9] - X[0, 9]) > 1.4, "the door must swing through its range"
    worst = 0.0
    for x in X:
        held = (robot.tcp_pose(x[:9]) * grasp).translation
        on_arc = cabinet.link_pose("handle", poses["cabinet"], {"door_joint": x[9]}).translation
        worst = max(worst, float(np.linalg.norm(held - on_arc)))
    assert worst < 0.005, f"the gripper leaves the door's arc by {worst:.4f} m"


def test_unknown_object_is_a_typed_error(scene, planner):
    case = make_case(scene, "pick-handle", 0)
    with pytest.raises(PlanFailure) as err:
        planner.plan("pick", "teapot", None, case.world)
    assert err.value.kind == "unknown_object" and "teapot" in err.value.reason


def test_place_without_holding_is_an_invalid_request(scene, planner):
    case = make_case(scene, "pick-handle", 0)
    with pytest.raises(PlanFailure) as err:
        planner.plan("place", "tea_can", "tea_table", case.world)
    assert err.value.kind == "invalid_request" and "holds nothing" in err.value.reason


def test_can_inside_the_closed_cabinet_is_infeasible(scene, planner):
    case = make_case(scene, "pick-handle", 2)  # the door is closed, the can inside
    with pytest.raises(PlanFailure) as err:
        planner.plan("pick", "tea_can", None, case.world)
    assert err.value.kind == "infeasible"


def test_planning_budget_is_honoured(scene, planner):
    import time

    case = make_case(scene, "pick-handle", 0)
    with pytest.raises(PlanFailure) as err:
        planner.plan("pick", "cabinet", None, case.world, deadline=time.monotonic() - 1)
    assert err.value.kind == "timed_out"


def test_seeds_deep_in_collision_are_optimized_last_in_order_of_depth(scene, monkeypatch):
    tried: list[tuple[int, float]] = []  # (candidate, summed seed violation in m)
    alternates: list[int] = []  # the candidates whose other seeds were tried, in order

    def recording(problem, candidate, seed, options, deadline):
        if seed is candidate.seed:
            assert not alternates  # every candidate's own seed before any other seed
            tried.append((candidate.attempt, seed_violation(problem.collisions, seed)))
        else:
            assert any(seed is s for s in candidate.alternates)
            alternates.append(candidate.attempt)
        raise PlanFailure("infeasible", "not optimized in this test")

    monkeypatch.setattr(pipeline, "optimize_and_time", recording)
    # a start whose candidates' seeds are both shallow and deep (the places' seeds are all
    # shallow since each spot is turned to the hand's side)
    case = make_case(scene, "pick-can", 6)
    planner = MotionPlanner(scene, options=PlannerOptions(defer_violation=0.3))
    with pytest.raises(PlanFailure):
        planner.plan(case.action, case.object, case.target, case.world)
    shallow = [(a, v) for a, v in tried if v <= 0.3]
    deep = tried[len(shallow) :]
    assert tried and deep, tried
    assert all(v <= 0.3 for _, v in tried[: len(shallow)])  # the shallow ones first
    assert [a for a, _ in shallow] == sorted(a for a, _ in shallow)  # in candidate order
    assert all(v > 0.3 for _, v in deep)
    assert [v for _, v in deep] == sorted(v for _, v in deep)  # then by depth
    assert alternates, "the case has seeds with other variants: they are tried too"
    order = [a for a, _ in tried]  # the other seeds last, in the candidates' order
    assert [order.index(a) for a in alternates] == sorted(order.index(a) for a in alternates)


@pytest.mark.parametrize("support", ["tea_table", "desk"])
@pytest.mark.parametrize("kind", SPOT_CLASSES)
def test_a_can_is_picked_from_anywhere_on_a_support(scene, planner, support, kind):
    """A side grasp low over a support's top puts the wrist into it wherever the hand does
    not hang past the edge: every candidate used to end at the contact (0/5 from the tea
    table's centre, 0/5 from the desk's)."""
    for seed in (0, 1):
        case = make_pick_from_support(scene, support, kind, seed)
        out = planner.plan(case.action, case.object, case.target, case.world)
        worst, where = _min_distance_along(case, out.trajectory, scene)
        assert worst > -1e-3, f"seed {seed}: {where} penetrates by {-worst:.4f} m"
        tcp = load_robot().tcp_pose(np.asarray(out.trajectory.positions[-1][:9]))
        poses, _ = _poses(case.world)
        _assert_grasps_the_cylinder(
            tcp, poses["tea_can"], scene.object("tea_can").movable.half_height
        )


def _plan_as_the_executive_retries(planner, action, name, target, world):
    """Up to three plans, as the executive makes them: each retry with the next random seed."""
    failures = []
    for attempt in range(3):
        try:
            return planner.plan(action, name, target, world.ground_truth(), rng_seed=attempt)
        except PlanFailure as failure:
            failures.append(failure.reason)
    raise AssertionError(f"{action} {name} {target}: {failures}")


@pytest.mark.slow
def test_another_room_two_cans_of_one_urdf_picked_and_placed_across_it():
    """The cabinet on another wall, a turned desk, two cans sharing a URDF (and so its link's
    name), three supports: each can from its support to another one, then the door opened."""
    from pathlib import Path

    from services.sim.world import World

    scene = load_scene(Path(__file__).parent / "scenes" / "flat.yaml")
    planner = MotionPlanner(scene)
    world = World(scene, check_contacts=True)
    steps = [
        ("pick", "tea_can", None),
        ("place", "tea_can", "tea_table"),
        ("pick", "coffee_can", None),
        ("place", "coffee_can", "desk"),
        ("pick", "cabinet", None),
        ("place", "cabinet", "open"),
    ]
    for action, name, target in steps:
        out = _plan_as_the_executive_retries(planner, action, name, target, world)
        x = np.asarray(out.trajectory.positions[-1])
        world.set_configuration(x[:3], x[3:9])
        obj = scene.object(name)
        if action == "pick":
            world.attach(name, None, tolerance=0.01)
        elif out.trajectory.articulated:
            world.joints[name][obj.articulated.joint] = x[9]
            world._moved(name)
            world.detach(name)
        else:
            world.detach(name)
            local = scene.object(target).pose.actInv(world.poses[name].translation)
            top = scene.object(target).support
            assert np.all(local[:2] > top.min) and np.all(local[:2] < top.max)
            assert abs(local[2] - top.height - obj.movable.half_height) < 1e-6
    assert world.joints["cabinet"]["door_joint"] == pytest.approx(1.5708, abs=0.02)


def test_an_open_shelf_is_filled_and_emptied_through_the_side_it_opens_on():
    """A container with no door, its opening on its own -y side: the can from the desk into
    it, then out of it again, each plan free of collisions in the simulator's own check."""
    from pathlib import Path

    from services.sim.world import World

    scene = load_scene(Path(__file__).parent / "scenes" / "open_shelf.yaml")
    planner = MotionPlanner(scene)
    world = World(scene, check_contacts=True)
    shelf = scene.object("shelf")
    for action, target in (("pick", None), ("place", "shelf"), ("pick", None)):
        out = _plan_as_the_executive_retries(planner, action, "tea_can", target, world)
        held = frozenset({"tea_can"}) if world.attachment is not None else frozenset()
        for x in _dense(np.asarray(out.trajectory.positions)):
            world.set_configuration(x[:3], x[3:9])
            contacts, _ = world.contacts.check(world.q, world.shapes(), [], held)
            assert not contacts, (action, contacts)
        if action == "pick":
            world.attach("tea_can", None, tolerance=0.01)
        else:
            world.detach("tea_can")
            local = shelf.pose.actInv(world.poses["tea_can"].translation)
            assert np.all(local >= shelf.container.min) and np.all(local <= shelf.container.max)
            resting = [shelf.container.min[2], *shelf.container.surface_heights]
            assert min(abs(local[2] - 0.06 - h) for h in resting) < 1e-6  # on a board


def test_the_timing_does_not_crawl_where_the_grid_meets_a_sharp_end():
    """The household's handle pick (rng seed 1): toppra's grid of 100 points put its
    second-to-last point where the clamped spline turns sharply into its end, the speed there
    came out near 0 and the last 1 % of the path took 112 s (188 s in all, against 11.4 s for
    seed 0's nearly identical path)."""
    import json
    from pathlib import Path

    from services.motion_planner.timing import TimingLimits, time_parameterize

    stored = Path(__file__).parent / "scenes" / "requests" / "handle_pick_waypoints.json"
    X = np.array(json.loads(stored.read_text())["waypoints"])
    limits = TimingLimits()
    # the time the slowest coordinate needs at its speed limit alone: a floor on any timing
    floor = float((np.abs(np.diff(X, axis=0)) / limits.velocity(X.shape[1])).max(axis=1).sum())
    for shape_preserving in (False, True):
        timed = time_parameterize(X, limits, shape_preserving=shape_preserving)
        assert timed.duration < 3.0 * floor, (shape_preserving, timed.duration, floor)
        np.testing.assert_allclose(timed.positions[-1], X[-1])
