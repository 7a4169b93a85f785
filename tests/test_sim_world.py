"""The simulator's core: Eq. 1, attachments, doors, interventions, clamping, contacts."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from scipy.integrate import solve_ivp

from schemas import AddPedestrian, MoveObject, RemovePedestrian, SetJoint
from services.core.base_motion import integrate_base
from services.core.ik import solve_ik
from services.core.scene import load_scene
from services.sim.interventions import apply_intervention
from services.sim.world import Refused, World

HANDLE_GRASP = np.array([[0.0, 0, -1], [0, 1, 0], [1, 0, 0]])  # tcp z into the door


@pytest.fixture(scope="module")
def scene():
    return load_scene("household")


def _eq1(_t, z, vx, vy, w):
    th = z[2]
    return [np.cos(th) * vx - np.sin(th) * vy, np.sin(th) * vx + np.cos(th) * vy, w]


@pytest.mark.parametrize("cmd", [(0.3, -0.2, 0.4), (0.5, 0.0, 0.0), (0.0, 0.4, -0.5)])
def test_eq1_integration_matches_the_closed_form(cmd):
    start = np.array([1.0, -0.5, 0.3])
    ode = solve_ivp(_eq1, (0, 4.0), start, args=cmd, rtol=1e-11, atol=1e-12)
    pose = start.copy()
    for _ in range(800):
        pose = integrate_base(pose, np.array(cmd), 0.005)
    np.testing.assert_allclose(pose, ode.y[:, -1], atol=1e-8)
    np.testing.assert_allclose(pose, integrate_base(start, np.array(cmd), 4.0), atol=1e-12)


def test_world_step_follows_eq1_and_clamps_commands(scene):
    world = World(scene, check_contacts=False)
    world.set_command([2.0, 0.0, 0.3], [0.0, 0.0, 0.0, 0.0, 0.0, 9.0])
    report = world.step(0.01)
    assert set(report.clamped) == {"vx", "arm6"}
    for _ in range(99):  # the drives have ramped up within 0.4 s
        assert world.step(0.01).clamped == []
    np.testing.assert_allclose(world.base_velocity, [0.8, 0.0, 0.3], atol=1e-12)
    assert world.arm_velocity[5] == pytest.approx(0.5)
    start, arm6 = world.base.copy(), world.arm[5]
    for _ in range(100):  # at a steady velocity the motion is Eq. 1's, exactly
        world.step(0.01)
    np.testing.assert_allclose(
        world.base, integrate_base(start, np.array([0.8, 0, 0.3]), 1.0), atol=1e-12
    )
    assert world.arm[5] == pytest.approx(arm6 + 0.5 * 1.0)


def test_no_command_jumps_the_drives_to_speed_or_stops_them_dead(scene):
    """A cold start at full speed or a sudden zero is ramped at the acceleration bounds."""
    world = World(scene, check_contacts=False)
    accel = world.limits.acceleration()
    full = np.array([0.8, -0.8, 0.5] + [0.5] * 6)
    world.set_command(full[:3], full[3:])
    velocities = []
    for _ in range(200):
        world.step(0.005)
        velocities.append(np.concatenate([world.base_velocity, world.arm_velocity]))
    world.set_command(np.zeros(3), np.zeros(6))  # the controller stops answering
    for _ in range(200):
        world.step(0.005)
        velocities.append(np.concatenate([world.base_velocity, world.arm_velocity]))
    v = np.array(velocities)
    change = np.abs(np.diff(np.vstack([np.zeros(9), v]), axis=0)) / 0.005
    assert np.all(change <= accel + 1e-9)
    np.testing.assert_allclose(v[0], np.sign(full) * accel * 0.005)  # one step: a step's worth
    np.testing.assert_allclose(v[199], full, atol=1e-12)  # then the command, held
    np.testing.assert_allclose(v[-1], 0.0, atol=1e-12)  # and braked to zero
    assert np.all(np.abs(v[200]) > 0)  # not in one step


def test_joint_position_limit_stops_the_arm(scene):
    world = World(scene, check_contacts=False)
    world.arm[2] = np.pi - 0.01
    world.set_command([0, 0, 0], [0, 0, 0.5, 0, 0, 0])
    clamped = []
    for _ in range(20):
        clamped += world.step(0.01).clamped
    assert world.arm[2] == pytest.approx(np.pi)
    assert "q3_position" in clamped


def _grasp(world: World, target: pin.SE3, base_guess) -> None:
    q0 = world.robot.q_of(base_guess, [0.0, -1.2, 1.6, -1.9, -1.57, 0.0])
    res = solve_ik(world.robot.model, world.robot.data, world.robot.tcp_frame, target, q0)
    assert res.success
    world.base, world.arm = res.q[:3].copy(), res.q[3:].copy()


def test_attached_can_follows_the_gripper_exactly(scene):
    world = World(scene, check_contacts=False)
    apply_intervention(
        world, MoveObject(kind="move_object", object="tea_can", position=[2.2, -1.9, 0.51])
    )
    can = world.poses["tea_can"]
    grasp = pin.SE3(pin.rpy.rpyToMatrix(0, np.pi / 2, 0), np.zeros(3))
    _grasp(world, can * grasp, [1.6, -1.2, -0.8])
    world.attach("tea_can", None, tolerance=0.01)
    offset = world.tcp().actInv(world.poses["tea_can"])
    world.set_command([0.2, 0.1, 0.3], [0.2, -0.1, 0.3, 0.1, -0.2, 0.4])
    for _ in range(200):
        world.step(0.005)
        expected = world.tcp() * offset
        np.testing.assert_allclose(
            world.poses["tea_can"].homogeneous, expected.homogeneous, atol=1e-12
        )
    moved = np.linalg.norm(world.poses["tea_can"].translation - can.translation)
    assert moved > 0.1


def test_released_can_settles_on_the_surface_below(scene):
    world = World(scene, check_contacts=False)
    apply_intervention(
        world, MoveObject(kind="move_object", object="tea_can", position=[2.2, -1.9, 0.51])
    )
    can = world.poses["tea_can"]
    _grasp(
        world, can * pin.SE3(pin.rpy.rpyToMatrix(0, np.pi / 2, 0), np.zeros(3)), [1.6, -1.2, -0.8]
    )
    world.attach("tea_can", None, tolerance=0.01)
    world.set_command([0, 0, 0], [0, 0, 0, 0, 0, 0])
    world.poses["tea_can"] = pin.SE3(np.eye(3), np.array([2.2, -1.9, 0.53]))
    world.detach("tea_can")
    assert world.poses["tea_can"].translation[2] == pytest.approx(0.45 + 0.06)


def test_door_held_at_its_handle_stays_on_its_arc_and_stops_at_its_limit(scene):
    world = World(scene, check_contacts=False)
    cabinet = world.scene.object("cabinet")
    handle = world.link_pose("cabinet", "handle")
    _grasp(world, handle * pin.SE3(HANDLE_GRASP, np.zeros(3)), [3.5, 0.3, 0.0])
    world.attach("cabinet", "handle", tolerance=0.01)
    hinge = cabinet.pose * cabinet.model.jointPlacements[1]
    radius0 = np.linalg.norm(hinge.actInv(handle.translation)[:2])
    lo, hi = cabinet.joint_limits("door_joint")
    # drive the base along the arc's tangent (as an opening controller would), past the limit
    values, slipped_at = [], None
    for k in range(4000):
        value = world.joints["cabinet"]["door_joint"]
        h = hinge.actInv(world.link_pose("cabinet", "handle").translation)
        tangent = hinge.rotation @ np.array([-h[1], h[0], 0.0]) / np.linalg.norm(h[:2])
        c, s_ = np.cos(world.base[2]), np.sin(world.base[2])
        world.set_command(
            [
                0.3 * (c * tangent[0] + s_ * tangent[1]),
                0.3 * (-s_ * tangent[0] + c * tangent[1]),
                0.0,
            ],
            [0.0] * 6,
        )
        report = world.step(0.005)
        value = world.joints["cabinet"]["door_joint"]
        values.append(value)
        local = hinge.actInv(world.link_pose("cabinet", "handle").translation)
        assert np.linalg.norm(local[:2]) == pytest.approx(radius0, abs=1e-9)
        assert local[2] == pytest.approx(hinge.actInv(handle.translation)[2], abs=1e-9)
        assert lo <= value <= hi
        if report.events:
            slipped_at = k
            break
    assert max(values) == pytest.approx(hi), "the door must open up to its limit and stop there"
    assert slipped_at is not None and world.attachment is None
    assert values[-1] == pytest.approx(hi)


def test_attach_refuses_when_the_gripper_is_far(scene):
    world = World(scene, check_contacts=False)
    with pytest.raises(Refused, match="from tea_can/tea_can") as err:
        world.attach("tea_can", None, tolerance=0.03)
    assert err.value.distance > 1.0
    with pytest.raises(Refused, match="cannot be grasped"):
        world.attach("desk", None, tolerance=0.03)
    with pytest.raises(Refused, match="unknown object"):
        world.attach("teapot", None, tolerance=0.03)


def test_interventions_move_what_they_say(scene):
    world = World(scene, check_contacts=False)
    msg = apply_intervention(
        world, MoveObject(kind="move_object", object="tea_can", position=[1.8, 2.35, 0.9])
    )
    assert "moved tea_can" in msg
    np.testing.assert_allclose(world.poses["tea_can"].translation, [1.8, 2.35, 0.74 + 0.06])
    apply_intervention(world, SetJoint(kind="set_joint", object="cabinet", value=1.5))
    assert world.joints["cabinet"]["door_joint"] == 1.5
    apply_intervention(
        world,
        AddPedestrian(kind="add_pedestrian", id="p1", position=[0.0, 2.0], velocity=[0.5, 0.0]),
    )
    for _ in range(100):
        world.step(0.01)
    np.testing.assert_allclose(world.pedestrians["p1"].position, [0.5, 2.0], atol=1e-12)
    apply_intervention(world, RemovePedestrian(kind="remove_pedestrian", id="p1"))
    assert not world.pedestrians


def test_pedestrian_walks_its_waypoints_and_stops(scene):
    world = World(scene, check_contacts=False)
    apply_intervention(
        world,
        AddPedestrian(
            kind="add_pedestrian",
            id="p",
            position=[0.0, 2.0],
            waypoints=[[1.0, 2.0], [1.0, 1.0]],
            speed=0.5,
        ),
    )
    for _ in range(500):
        world.step(0.01)
    np.testing.assert_allclose(world.pedestrians["p"].position, [1.0, 1.0], atol=1e-9)
    assert np.all(world.pedestrians["p"].velocity == 0)


@pytest.mark.parametrize(
    ("intervention", "reason"),
    [
        (MoveObject(kind="move_object", object="teapot", position=[0, 0, 1]), "unknown object"),
        (
            MoveObject(kind="move_object", object="tea_can", position=[1.8, 2.35, 0.715]),
            "inside desk",
        ),
        (
            MoveObject(kind="move_object", object="tea_can", position=[1.25, 0.0, 0.2]),
            "inside robot",
        ),
        (MoveObject(kind="move_object", object="desk", position=[0, 0, 0]), "furniture"),
        (SetJoint(kind="set_joint", object="cabinet", value=3.0), "outside its limits"),
        (SetJoint(kind="set_joint", object="desk", value=1.0), "no articulated joint"),
        (AddPedestrian(kind="add_pedestrian", id="p", position=[1.0, 0.0]), "inside the robot"),
        (RemovePedestrian(kind="remove_pedestrian", id="ghost"), "unknown pedestrian"),
        (
            MoveObject(kind="move_object", object="tea_can", position=[30.0, 0.0, 0.8]),
            "outside the room",
        ),
        (AddPedestrian(kind="add_pedestrian", id="p", position=[0.0, 40.0]), "outside the room"),
        (
            AddPedestrian(
                kind="add_pedestrian",
                id="p",
                position=[3.0, 0.0],
                waypoints=[[3.0, -2.0], [900.0, 0.0]],
            ),
            "outside the room",
        ),
    ],
)
def test_interventions_refuse_what_they_must(scene, intervention, reason):
    world = World(scene, check_contacts=False)
    before = world.ground_truth()
    with pytest.raises(Refused, match=reason):
        apply_intervention(world, intervention)
    assert world.ground_truth() == before


def test_contacts_report_a_pedestrian_inside_a_sphere(scene):
    world = World(scene)
    apply_intervention(
        world,
        AddPedestrian(kind="add_pedestrian", id="p", position=[2.5, 0.0], velocity=[-1.0, 0.0]),
    )
    seen = []
    for _ in range(100):
        seen += world.step(0.01).contacts
    assert any(c.b == "pedestrian:p" and c.distance < 0 for c in seen)


def test_no_contacts_in_the_initial_scene(scene):
    world = World(scene)
    report = world.step(0.005)
    assert report.contacts == []
    assert report.min_distance > 0


def test_the_world_refuses_a_non_finite_command_and_keeps_the_last_good_one():
    world = World(load_scene("household"))
    world.set_command([0.1, 0.0, 0.0], [0.0] * 6)
    for bad in (float("nan"), float("inf")):
        with pytest.raises(ValueError, match="non-finite"):
            world.set_command([0.1, 0.0, 0.0], [bad, 0, 0, 0, 0, 0])
    world.step(0.005)
    assert np.all(np.isfinite(world.arm)) and world.base[0] > 1.0


def test_pedestrians_are_bounded_so_the_ground_truth_stays_valid():
    from schemas.limits import MAX_PEDESTRIANS

    world = World(load_scene("household"))
    for i in range(MAX_PEDESTRIANS):
        add = AddPedestrian(kind="add_pedestrian", id=f"p{i}", position=[-1.0, -2.5 + 0.05 * i])
        apply_intervention(world, add)
    with pytest.raises(Refused, match="already"):
        apply_intervention(
            world, AddPedestrian(kind="add_pedestrian", id="one_more", position=[4.0, 2.0])
        )
    truth = world.ground_truth()
    assert len(truth.pedestrians) == MAX_PEDESTRIANS
    type(truth).model_validate_json(truth.model_dump_json())


def test_a_checkpoint_restores_the_world_exactly(tmp_path):
    from services.sim.checkpoint import load_checkpoint, restore, save_checkpoint, snapshot

    scene = load_scene("household")
    world = World(scene)
    world.joints["cabinet"]["door_joint"] = 0.7
    world._moved("cabinet")
    apply_intervention(
        world,
        AddPedestrian(
            kind="add_pedestrian", id="p", position=[0.0, 2.0], waypoints=[[1, 1]], speed=0.8
        ),
    )
    world.set_command([0.2, 0.0, 0.1], [0.1, 0, 0, 0, 0, 0])
    for _ in range(300):
        world.step(0.005)
    handle = world.link_pose("cabinet", "handle")
    world.poses["tea_can"] = world.tcp()  # held: the can follows the gripper from here
    world._moved("tea_can")
    world.attach("tea_can", None, tolerance=0.05)
    path = tmp_path / "sim" / "household.json"
    save_checkpoint(snapshot(world, "household", "run-1", epoch=0), path)
    assert load_checkpoint(path, "household", "another-run") is None
    checkpoint = load_checkpoint(path, "household", "run-1")
    resumed = World(scene)
    restore(resumed, checkpoint)
    before, after = world.ground_truth(), resumed.ground_truth()
    assert after.step == before.step == 300 and after.stamp == pytest.approx(before.stamp)
    assert after.robot.base == pytest.approx(before.robot.base)
    assert after.robot.holding == "tea_can/tea_can"
    for a, b in zip(after.objects, before.objects, strict=True):
        assert a.name == b.name and a.joints == pytest.approx(b.joints)
        assert a.pose.position == pytest.approx(b.pose.position, abs=1e-12)
        assert a.pose.orientation == pytest.approx(b.pose.orientation, abs=1e-12)
    assert after.pedestrians == before.pedestrians
    assert resumed.pedestrians["p"].speed == 0.8
    assert resumed.link_pose("cabinet", "handle").isApprox(handle)
    # the held can follows the gripper in the resumed world as it did in the original
    for w in (world, resumed):
        w.set_command([0.1, 0.0, 0.0], [0.0] * 6)
        w.step(0.005)
    assert np.allclose(resumed.poses["tea_can"].translation, world.poses["tea_can"].translation)


@pytest.mark.parametrize("scene_name", ["household", "kitchen", "studio"])
def test_the_contact_check_finds_what_checking_every_pair_finds(scene_name):
    """The pruned check against coal on every pair within the horizon, at random
    configurations of the robot, some touching furniture, some near a pedestrian."""
    from services.core.collision import pair_distance
    from services.sim.contacts import GRIPPER_LINKS

    world = World(load_scene(scene_name))
    checker = world.contacts
    geoms = world.robot.geom.geometryObjects
    rng = np.random.default_rng(7)
    lo, hi = np.maximum(world.robot.lower[3:], -3.0), np.minimum(world.robot.upper[3:], 3.0)
    touching = 0
    for _ in range(60):
        q = world.q.copy()
        q[:2] += rng.normal(0.0, 1.0, 2)
        q[2] = rng.uniform(-np.pi, np.pi)
        q[3:] = rng.uniform(lo, hi)
        held = frozenset({"tea_can"}) if rng.random() < 0.3 else frozenset()
        # the steps between control ticks ask for the contacts only (asked first: the same
        # inputs asked with the nearest distance are then checked afresh)
        quick, deepest = checker.check(q, world.shapes(), [], held, nearest=False)
        contacts, smallest = checker.check(q, world.shapes(), [], held)
        gdata = world.robot.update_geometry(q)
        expected, nearest = set(), checker.horizon
        for shape in world.shapes():
            for i, geom in enumerate(geoms):
                link = world.robot.model.frames[geom.parentFrame].name
                if shape.owner in held and link in GRIPPER_LINKS:
                    continue
                d = pair_distance(geom.geometry, gdata.oMg[i], shape.shape, shape.placement)
                nearest = min(nearest, d.distance)
                if d.distance < checker.threshold:
                    expected.add((link, f"{shape.owner}/{shape.link}"))
        assert {(c.a, c.b) for c in contacts} == expected
        assert smallest == pytest.approx(nearest, abs=1e-9)
        assert quick == contacts
        if expected:  # the deepest contact is then the nearest pair
            assert deepest == pytest.approx(nearest, abs=1e-9)
        touching += bool(expected)
    assert touching >= 3, "the sample should include configurations in contact"


def test_a_person_touching_a_sphere_is_found_between_control_ticks(scene):
    """Asked for the contacts only, the check finds every sphere a person touches, and the
    deepest is the nearest pair; the nearest distance is asked for on its own."""
    world = World(scene)
    centres, radii = world.robot.sphere_centers(world.q), world.robot.sphere_radii
    assert np.all((centres[:, 2] > 0.0) & (centres[:, 2] < 1.7))  # all beside the cylinder
    seen = set()
    for gap in (-0.01, 0.6):
        xy = centres[0, :2] + [0.0, -(radii[0] + 0.2 + gap)]
        gaps = np.linalg.norm(centres[:, :2] - xy, axis=1) - radii - 0.2
        found, deepest = world.contacts.check(world.q, [], [("p", xy, 0.2, 1.7)], nearest=False)
        assert {c.a for c in found} == {
            f"{world.robot.spheres[k].link}#{k}" for k in np.flatnonzero(gaps < -0.003)
        }
        if found:
            assert deepest == pytest.approx(gaps.min(), abs=1e-6)
        nearest = world.contacts.check(world.q, [], [("p", xy, 0.2, 1.7)])[1]
        assert nearest == pytest.approx(min(gaps.min(), world.contacts.horizon), abs=1e-6)
        seen.add(bool(found))
    assert seen == {True, False}


def test_an_unchanged_world_is_not_checked_again(scene, monkeypatch):
    """While the robot waits for a plan nothing moves: the steps reuse the last answer."""
    import services.sim.contacts as contacts

    world = World(scene)
    world.step(0.005)
    calls = []
    real = contacts.ShapeBounds.__call__
    monkeypatch.setattr(contacts.ShapeBounds, "__call__", lambda *a: calls.append(1) or real(*a))
    for _ in range(20):
        world.step(0.005)
    assert calls == []
    world.set_command(np.array([0.1, 0.0, 0.0]), np.zeros(6))
    world.step(0.005)
    world.step(0.005)
    assert calls, "a moving robot is checked"


@pytest.mark.parametrize("scene_name", ["household", "kitchen", "studio"])
def test_the_broadphase_bounds_are_coals_distances_for_boxes_and_cylinders(scene_name):
    """Outside a box or a cylinder the bound is the exact distance (inside it, 0); for any
    other shape it is below the exact distance. Points all over the room and near each shape."""
    import coal

    from services.core.collision import coal_distance, distance_lower_bounds, to_coal

    shapes = World(load_scene(scene_name)).shapes()
    rng = np.random.default_rng(3)
    near = [s.placement.translation + rng.normal(0.0, 0.3, (20, 3)) for s in shapes]
    points = np.vstack([rng.uniform([-1, -1, 0], [6, 5, 2], (100, 3)), *near])
    bounds = distance_lower_bounds(points, shapes)
    point = coal.Sphere(1e-9)
    kinds = set()
    for k, shape in enumerate(shapes):
        kind = type(shape.shape)
        kinds.add(kind)
        for p, at in enumerate(points):
            exact = coal_distance(
                point, to_coal(pin.SE3(np.eye(3), at)), shape.shape, to_coal(shape.placement)
            ).distance
            if kind in (coal.Box, coal.Cylinder):
                assert bounds[k, p] == pytest.approx(max(exact, 0.0), abs=1e-6), (k, p)
            else:
                assert bounds[k, p] <= exact + 1e-9, (k, p)
    assert {coal.Box, coal.Cylinder} <= kinds
