"""Drawers (a prismatic articulated object whose box holds things) and boxes (movables with
faces): the scene format, the VKC's inverted prismatic joint, the simulator, the validator, the
grasps, and the kitchen's drawer and box actions planned one after the other."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from schemas import Action, MoveObject
from services.core.robot_model import load_robot
from services.core.scene import SceneError, load_scene
from services.motion_planner import MotionPlanner
from services.motion_planner.actions.pick import bar_axis, place_suitability
from services.motion_planner.grasps import MAX_GRASP_OFFSET, TOP_CLEARANCE, box_grasps
from services.motion_planner.hand import HandModel
from services.motion_planner.vkc import build_vkc
from services.perception.tracker import Tracker
from services.sim.interventions import apply_intervention
from services.sim.world import World
from services.state_validator.rules import facts_of
from services.task_planner.executive import _place_target_after

DRAWER = "drawer_unit"


@pytest.fixture(scope="module")
def kitchen():
    return load_scene("kitchen")


@pytest.fixture(scope="module")
def robot():
    return load_robot()


def _facts(scene, world: World) -> set[str]:
    return facts_of(scene, Tracker().update(world.ground_truth()))


def test_a_drawer_loads_as_a_prismatic_joint_with_its_volume_in_the_drawer(kitchen):
    drawer = kitchen.object(DRAWER)
    assert drawer.articulated.prismatic
    axis, prismatic = drawer.joint_axis(drawer.articulated.joint)
    assert prismatic and axis == pytest.approx([1.0, 0.0, 0.0])
    assert drawer.container.link == "drawer" and drawer.container.opening[2] == 1.0
    assert not kitchen.object("cabinet").articulated.prismatic
    # the volume slides out with the drawer: 0.38 m along the drawer's axis (world -y here)
    closed = drawer.container_frame(drawer.pose, {"drawer_joint": 0.0})
    out = drawer.container_frame(drawer.pose, {"drawer_joint": 0.38})
    shift = out.translation - closed.translation
    np.testing.assert_allclose(shift, drawer.pose.rotation @ [0.38, 0.0, 0.0], atol=1e-12)


def test_a_box_loads_with_its_half_sizes_and_the_radius_of_its_footprint(kitchen):
    box = kitchen.object("tea_box").movable
    np.testing.assert_allclose(box.half_box, [0.07, 0.035, 0.05])
    assert box.half_height == pytest.approx(0.05)
    assert box.radius == pytest.approx(np.hypot(0.07, 0.035))
    assert kitchen.object("tea_can").movable.half_box is None


def _kitchen_with(tmp_path, old: str, new: str) -> str:
    from services.core.robot_model import ROBOTS_DIR

    text = (ROBOTS_DIR / "scenes" / "kitchen.yaml").read_text()
    assert old in text
    path = tmp_path / "kitchen.yaml"
    path.write_text(
        text.replace(old, new).replace("urdf: objects/", f"urdf: {ROBOTS_DIR}/objects/")
    )
    return str(path)


@pytest.mark.parametrize(
    "old,new,key",
    [
        ("movable: {box: [0.14, 0.07, 0.10]}", "movable: {box: [0.14, 0.07]}", "movable.box"),
        (
            "movable: {box: [0.14, 0.07, 0.10]}",
            "movable: {box: [0.14, 0.07, 0.10], radius: 0.04}",
            "movable",
        ),
        ("movable: {box: [0.14, 0.07, 0.10]}", "movable: {half_height: 0.05}", "movable"),
        ("link: drawer ", "link: drawr ", "container.link"),
        ("opening: +z", "opening: -z", "container.opening"),
    ],
)
def test_a_broken_drawer_or_box_is_refused_naming_its_key(tmp_path, old, new, key):
    with pytest.raises(SceneError) as err:
        load_scene(_kitchen_with(tmp_path, old, new))
    assert key in str(err.value), str(err.value)


def test_a_joint_that_neither_turns_nor_slides_cannot_be_articulated(kitchen, tmp_path):
    """A floating or planar joint is no door and no drawer: refused at load, by its key."""
    from services.core.robot_model import ROBOTS_DIR

    urdf = (ROBOTS_DIR / "objects" / "drawer_unit.urdf").read_text()
    (tmp_path / "drawer_unit.urdf").write_text(urdf.replace('type="prismatic"', 'type="planar"'))
    path = _kitchen_with(tmp_path, "urdf: objects/drawer_unit.urdf", "urdf: drawer_unit.urdf")
    with pytest.raises(SceneError, match=r"articulated\.joint"):
        load_scene(path)


def test_the_inverted_prismatic_chain_gives_the_drawers_own_poses(kitchen, robot):
    """The VKC's drawer: at every joint value the handle is where the original model puts it,
    the chest's root placed where the chain puts it, and at the grasp from the TCP."""
    drawer = kitchen.object(DRAWER)
    spec = drawer.articulated
    from services.motion_planner.grasps import handle_grasps

    grasp = handle_grasps(bar_axis(drawer, spec.handle))[0].inverse()
    vkc = build_vkc(robot, drawer, grasp, drawer.pose)
    assert vkc.nq == 10
    rng = np.random.default_rng(3)
    for _ in range(30):
        x = np.concatenate(
            [rng.uniform(-2, 2, 2), rng.uniform(-np.pi, np.pi, 7), rng.uniform(0.0, 0.4, 1)]
        )
        root = vkc.frame_pose(x, vkc.object_frame)
        handle = vkc.frame_pose(x, vkc.handle_frame)
        original = drawer.link_pose(spec.handle, root, {spec.joint: x[9]})
        np.testing.assert_allclose(original.homogeneous, handle.homogeneous, atol=1e-12)
        tcp = vkc.frame_pose(x, vkc.tcp_frame)
        np.testing.assert_allclose((tcp * grasp).homogeneous, handle.homogeneous, atol=1e-12)
    # the hand holding still, the drawer out by d puts the chest d back along the rail
    x = np.zeros(10)
    shut = vkc.frame_pose(x, vkc.object_frame)
    out = vkc.frame_pose(x + 0.3 * np.eye(10)[9], vkc.object_frame)
    np.testing.assert_allclose(
        shut.translation - out.translation, shut.rotation @ [0.3, 0, 0], atol=1e-12
    )


def test_the_drawers_chain_moves_no_point_faster_than_its_lever_arms(kitchen, robot):
    """The sweep bounds (``lever_arms.py``) on the inverted prismatic chain: no point of the
    robot's or the held drawer's shapes moves faster than its lever arm, per unit of each
    coordinate, the slide included."""
    from services.motion_planner.grasps import handle_grasps
    from services.motion_planner.lever_arms import lever_arms
    from tests.harness.levers import fastest_over_lever

    drawer = kitchen.object(DRAWER)
    grasp = handle_grasps(bar_axis(drawer, drawer.articulated.handle))[0].inverse()
    vkc = build_vkc(robot, drawer, grasp, drawer.pose)
    levers = lever_arms(vkc.model, list(vkc.geom.geometryObjects))
    rng = np.random.default_rng(8)
    configurations = [
        np.concatenate(
            [rng.uniform(-2, 2, 2), rng.uniform(-np.pi, np.pi, 7), rng.uniform(0.0, 0.4, 1)]
        )
        for _ in range(8)
    ]
    assert fastest_over_lever(vkc, levers, configurations) > 0.3
    # the held drawer is on the chain (the chest stays in the scene: nothing moves with the
    # slide's coordinate, the chest's root only)
    assert "drawer" in set(vkc.object_geoms.values())
    assert not levers[:, 9].any()


def test_a_drawers_handle_bar_is_horizontal_and_the_fingers_close_across_it(kitchen):
    drawer = kitchen.object(DRAWER)
    assert bar_axis(drawer, "drawer_handle") == pytest.approx([0.0, 1.0, 0.0])
    assert bar_axis(kitchen.object("cabinet"), "handle") == pytest.approx([0.0, 0.0, 1.0])
    from services.motion_planner.grasps import handle_grasps

    for g in handle_grasps(np.array([0.0, 1.0, 0.0])):
        assert g.rotation[:, 2] == pytest.approx([-1.0, 0.0, 0.0])  # into the drawer's front
        assert abs(g.rotation[1, 1]) < 1e-12  # the fingers close across the bar, not along it


def _held_drawer(kitchen, robot) -> World:
    """The kitchen with the gripper on the drawer's handle (the arm solved by IK)."""
    from services.core.ik import IkOptions, solve_ik
    from services.motion_planner.grasps import handle_grasps

    world = World(kitchen, check_contacts=False)
    handle = world.link_pose(DRAWER, "drawer_handle")
    target = handle * handle_grasps(np.array([0.0, 1.0, 0.0]))[0]
    q0 = robot.q_of([0.6, 1.2, -np.pi / 2], [0.0, -1.26, 2.34, -1.09, 1.17, -1.57])
    res = solve_ik(robot.model, robot.data, robot.tcp_frame, target, q0, IkOptions(150))
    assert res.success
    world.set_configuration(res.q[:3], res.q[3:])
    world.attach(DRAWER, "drawer_handle", tolerance=0.005)
    return world


def test_a_drawer_held_at_its_handle_slides_with_the_hand_and_stops_at_its_limit(kitchen, robot):
    world = _held_drawer(kitchen, robot)
    axis = world.link_pose(DRAWER, "drawer").rotation[:, 0]  # world: out of the chest
    start = world.link_pose(DRAWER, "drawer_handle").translation.copy()
    base = world.base.copy()
    for pull in (0.1, 0.25, 0.6):  # the last one past the 0.4 m limit
        moved = base.copy()
        moved[:2] += pull * axis[:2]
        world.set_configuration(moved, world.arm)
        value = world.joints[DRAWER]["drawer_joint"]
        assert value == pytest.approx(min(pull, 0.4), abs=1e-9)
        handle = world.link_pose(DRAWER, "drawer_handle").translation
        np.testing.assert_allclose(handle - start, value * axis, atol=1e-9)


def test_what_stands_in_a_drawer_moves_with_it_and_is_inside_it(kitchen):
    world = World(kitchen, check_contacts=False)
    world.set_joint(DRAWER, "drawer_joint", 0.38)
    box_spot = (
        kitchen.object(DRAWER)
        .container_frame(world.poses[DRAWER], world.joints[DRAWER])
        .act(np.array([0.07, 0.0, 0.39 + 0.05]))
    )
    world.poses["tea_box"] = pin.SE3(np.eye(3), box_spot)
    world._moved("tea_box")
    assert "(inside tea_box drawer_unit)" in _facts(kitchen, world)
    assert "(open drawer_unit)" in _facts(kitchen, world)
    world.set_joint(DRAWER, "drawer_joint", 0.0)
    moved = world.poses["tea_box"].translation - box_spot
    axis = world.link_pose(DRAWER, "drawer").rotation[:, 0]
    np.testing.assert_allclose(moved, -0.38 * axis, atol=1e-12)
    facts = _facts(kitchen, world)
    assert {"(inside tea_box drawer_unit)", "(closed drawer_unit)"} <= facts
    # the can on the desk does not ride along
    assert world.poses["coffee_can"].translation == pytest.approx(
        kitchen.object("coffee_can").pose.translation
    )


def test_box_grasps_close_across_the_faces_the_gripper_spans(robot):
    hand = HandModel(robot)
    half = np.array([0.07, 0.035, 0.05])  # 0.14 x 0.07 x 0.10: spanned across y only
    width = hand.finger_gap - 0.02
    grasps = box_grasps(half, hand.finger_reach, width, (0.0, 0.45, 0.9))
    assert len(grasps) == 2 * 3 * 2 + 2  # two faces x three pitches x two senses, and above
    import coal

    from services.core.collision import pair_distance

    body = next(s for s in hand.shapes if s.link == "gripper_link")
    shape = coal.Box(*(2 * half))
    for g in grasps:
        closing = g.rotation[:, 1]
        assert abs(closing[0]) < 1e-12 and abs(closing[2]) < 1e-12  # across y, the 7 cm
        assert np.linalg.norm(g.translation) <= MAX_GRASP_OFFSET + 1e-12
        d = pair_distance(body.shape, g * body.in_tcp, shape, pin.SE3.Identity()).distance
        assert d >= TOP_CLEARANCE - 1e-9 or np.linalg.norm(g.translation) == pytest.approx(
            MAX_GRASP_OFFSET
        )
    # a box wider than the gripper opens, every way round, has no grasp
    assert box_grasps(np.array([0.1, 0.1, 0.05]), hand.finger_reach, width) == []


def test_a_pick_whose_place_is_a_drawer_comes_from_above_and_into_a_cabinet_from_the_side(
    kitchen,
):
    down, flat = np.array([0.0, 0.0, -1.0]), np.array([1.0, 0.0, 0.0])
    steep = np.array([np.cos(0.9), 0.0, -np.sin(0.9)])
    into_drawer = place_suitability(kitchen, DRAWER)
    assert into_drawer(down) and into_drawer(steep) and not into_drawer(flat)
    into_cabinet = place_suitability(kitchen, "cabinet")
    assert into_cabinet(flat) and not into_cabinet(down)
    onto_table = place_suitability(kitchen, "tea_table")
    assert onto_table(flat) and onto_table(down)


def test_the_executive_tells_a_pick_where_its_object_goes_next():
    pick = Action(name="pick", args=["tea_box"])
    assert _place_target_after(pick, Action(name="place", args=["tea_box", DRAWER])) == DRAWER
    assert _place_target_after(pick, Action(name="place", args=["coffee_can", "desk"])) is None
    assert _place_target_after(pick, None) is None
    handle = Action(name="pick", args=[DRAWER])
    after = Action(name="place", args=[DRAWER, "closed_pose"])
    assert _place_target_after(handle, after) == "closed"


def test_a_can_sharing_its_urdf_with_another_is_carried_with_its_geometry(kitchen, robot):
    """The coffee can uses the tea can's URDF (link ``tea_can``): on the place VKC it must
    carry its cylinder, or the planner carries nothing through the shelf."""
    grasp = pin.SE3(np.eye(3), np.zeros(3))
    vkc = build_vkc(robot, kitchen.object("coffee_can"), grasp)
    assert len(vkc.object_geoms) == 1


@pytest.mark.slow
@pytest.mark.parametrize("movable", ["tea_box", "tea_can"])
def test_the_kitchens_drawer_is_opened_filled_and_closed(kitchen, movable):
    """Each action planned from where the one before ended (the world set to the plan's last
    state): the drawer pulled out, the box from the desk (or the can, taller than the drawer's
    walls, from its table) into it (the pick told where it goes, so from above), the drawer
    pushed shut with it inside (a can had no placement in a drawer: its rim was taken for a
    ceiling, where only the chest's top, 7 cm above it, closes over)."""
    planner = MotionPlanner(kitchen)
    world = World(kitchen, check_contacts=True)
    if movable == "tea_can":  # out of the cabinet (held from its side there) onto the desk
        desk = kitchen.objects["desk"]
        top = desk.support.height + kitchen.objects[movable].movable.half_height
        spot = desk.pose.act(np.array([-0.3, 0.1, top + 0.002]))
        apply_intervention(world, MoveObject(kind="move_object", object=movable, position=spot))
    steps = [
        ("pick", DRAWER, None, None),
        ("place", DRAWER, "open", None),
        ("pick", movable, None, DRAWER),
        ("place", movable, DRAWER, None),
        ("pick", DRAWER, None, None),
        ("place", DRAWER, "closed", None),
    ]
    for action, name, target, then in steps:
        out = planner.plan(action, name, target, world.ground_truth(), then_target=then)
        for x in np.asarray(out.trajectory.positions):
            world.set_configuration(x[:3], x[3:9])
            assert not world.step(0.0).contacts, (action, name)
        if action == "pick":
            world.attach(name, None, tolerance=0.03)
        else:
            world.detach(name)
        if name == movable and action == "pick":
            approach = world.tcp().rotation[:, 2]
            assert approach[2] < -0.7, "into a drawer it is taken from above"
    facts = _facts(kitchen, world)
    assert {f"(inside {movable} drawer_unit)", "(closed drawer_unit)"} <= facts


def test_a_drawers_volume_slides_out_with_it():
    """``SceneObject.contains`` (the simulator's, the planner's and the validator's one test of
    "inside"): the drawer's volume is in its link's frame, so a point at its centre with the
    drawer shut is outside it once the drawer is 0.38 m out, and the new centre is inside;
    ``moving_body`` names the drawer; an object that is no container contains nothing."""
    scene = load_scene("kitchen")
    chest = scene.objects["drawer_unit"]
    shut, out = {"drawer_joint": 0.0}, {"drawer_joint": 0.38}
    middle = (chest.container.min + chest.container.max) / 2
    centre_shut = chest.container_frame(chest.pose, shut).act(middle)
    centre_out = chest.container_frame(chest.pose, out).act(middle)
    assert chest.contains(centre_shut, chest.pose, shut)
    assert not chest.contains(centre_shut, chest.pose, out)
    assert chest.contains(centre_out, chest.pose, out)
    assert np.linalg.norm(centre_out - centre_shut) == pytest.approx(0.38)
    assert chest.moving_body == "drawer"
    assert not scene.objects["desk"].contains(centre_shut, chest.pose, {})


def test_a_place_lifts_the_object_off_the_support_it_rests_on_without_its_margin(kitchen):
    """The kitchen bench's place into the drawer from seed 1: the box rests on the tea table
    when the place starts. Every candidate failed (constraints unmet, 0.017-0.02 m) with the
    samples early in the first segment 4.6 mm above the table, inside the box's 1 cm margin: a
    penalty no step removes, since the start is fixed. Along the first segment a pair already
    inside its margin at the start is now held to its start distance, and to its margin from
    the first free waypoint on."""
    from services.motion_planner.sco import ScoOptions, _Problem
    from tests.harness.action_cases import make_place_after_pick

    planner = MotionPlanner(kitchen)
    world = make_place_after_pick(kitchen, "tea_table", "centre", 1, planner, "tea_box", DRAWER)
    assert world is not None
    problem = planner.problem("place", "tea_box", DRAWER, world)
    collisions = problem.collisions
    sco = _Problem(problem.vkc, collisions, problem.goals[0], 10, ScoOptions())
    first = sco.first_margins(np.tile(problem.x0, (10, 1)))
    start = collisions.pair_distances(problem.x0, 0.1)
    on_table = "tea_box/tea_box|tea_table/tea_table"
    resting = [i for i, p in enumerate(collisions.pairs) if p.label == on_table]
    assert resting and start[resting[0]] < collisions.margins[resting[0]]
    assert first[resting[0]] == pytest.approx(max(start[resting[0]], 0.0))
    clear = start >= collisions.margins
    np.testing.assert_array_equal(first[clear], collisions.margins[clear])
    planner.plan("place", "tea_box", DRAWER, world)  # raises PlanFailure if no candidate does
