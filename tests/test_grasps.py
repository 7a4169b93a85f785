"""Grasp sets, the hand model and the reachability map: what a pick's candidates are made of,
checked against the robot's own geometry and IK."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from services.core.collision import pair_distance
from services.core.ik import solve_ik
from services.core.robot_model import BASE_DOF, ROBOT_DOF, load_robot
from services.core.scene import load_scene
from services.motion_planner.goal_ik import ARM_MOUNT_X
from services.motion_planner.grasps import SIDE_PITCHES, TOP_CLEARANCE, side_grasps, top_grasps
from services.motion_planner.hand import SWEPT_LINK, HandModel
from services.motion_planner.reachability import _IK, ReachabilityMap


@pytest.fixture(scope="module")
def robot():
    return load_robot()


@pytest.fixture(scope="module")
def hand(robot):
    return HandModel(robot)


def test_side_grasps_close_across_the_axis_at_every_pitch():
    grasps = side_grasps(pitches=SIDE_PITCHES)
    assert len(grasps) == 12 * 2 * len(SIDE_PITCHES)
    for g in grasps:
        R = g.rotation
        np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-12)
        assert np.linalg.det(R) == pytest.approx(1.0)
        assert abs(R[2, 1]) < 1e-12  # the fingers close horizontally, across the axis
        pitch = np.arcsin(-R[2, 2])  # the approach is tilted down, never up
        assert min(abs(pitch - p) for p in SIDE_PITCHES) < 1e-9
    # pitch 0 is the horizontal set the planner has always had
    flat = side_grasps()
    assert all(abs(g.rotation[2, 2]) < 1e-12 for g in flat)


def test_a_top_grasp_leaves_the_gripper_body_its_clearance_above_the_can(robot, hand):
    scene = load_scene("household")
    can = scene.object("tea_can")
    h = can.movable.half_height
    shape = can.shapes(pin.SE3.Identity(), {})[0].shape
    for g in top_grasps(h, hand.finger_reach):
        assert g.rotation[2, 2] == pytest.approx(-1.0)  # straight down the axis
        body = next(s for s in hand.shapes if s.link == "gripper_link")
        d = pair_distance(body.shape, g * body.in_tcp, shape, pin.SE3.Identity()).distance
        assert d == pytest.approx(TOP_CLEARANCE, abs=1e-6)


def test_the_swept_wrist_contains_the_wrist_in_every_turn_of_wrist_3(robot, hand):
    """The real wrist_2 shape, at random arm configurations, is inside the hand model's swept
    cylinder placed at the TCP: a probe the swept shape clears is cleared by the wrist too."""
    import coal

    swept = next(s for s in hand.shapes if s.link == SWEPT_LINK)
    g = next(
        i
        for i, o in enumerate(robot.geom.geometryObjects)
        if robot.model.frames[o.parentFrame].name == SWEPT_LINK
    )
    wrist = robot.geom.geometryObjects[g].geometry
    probe = coal.Sphere(0.01)
    rng = np.random.default_rng(4)
    checked = touched = 0
    for _ in range(30):
        q = np.zeros(robot.nq)
        q[BASE_DOF:ROBOT_DOF] = rng.uniform(-np.pi, np.pi, ROBOT_DOF - BASE_DOF)
        gd = robot.update_geometry(q)
        tcp = robot.tcp_pose(q)
        for _ in range(20):
            at = pin.SE3(np.eye(3), (tcp * swept.in_tcp).act(rng.uniform(-0.12, 0.12, 3)))
            real = pair_distance(wrist, gd.oMg[g], probe, at).distance
            bound = pair_distance(swept.shape, tcp * swept.in_tcp, probe, at).distance
            if bound > 0:  # clear of the swept shape: clear of the wrist, at least as far
                checked += 1
                assert real >= bound - 1e-9
            else:
                touched += real <= 0
    assert checked > 100 and touched > 10  # probes on both sides of the bound


def test_a_low_side_grasp_over_a_tables_centre_has_no_room_and_one_at_its_edge_has():
    robot, scene = load_robot(), load_scene("household")
    hand = HandModel(robot)
    table = scene.object("tea_table")
    shapes = table.shapes(table.pose, {})
    z = table.support.height + scene.object("tea_can").movable.half_height
    grasp = side_grasps()[0]  # horizontal, approaching along the table's +x
    centre = pin.SE3(np.eye(3), table.pose.act(np.array([0.0, 0.0, z]))) * grasp
    edge = pin.SE3(np.eye(3), table.pose.act(np.array([table.support.min[0] + 0.06, 0, z])))
    edge = edge * grasp
    assert hand.clearance(centre, shapes)[0] < 0  # the wrist is in the table top
    assert "wrist_2_link" in hand.clearance(centre, shapes)[1]
    assert hand.clearance(edge, shapes)[0] > 0.01  # it hangs past the edge
    tilted = pin.SE3(np.eye(3), centre.translation) * side_grasps(pitches=(0.45,))[0]
    assert hand.clearance(tilted, shapes)[0] > 0.01  # tilted down, the wrist rises over it


def test_the_hands_clearance_is_the_nearest_of_coals_answers_for_every_pair(hand):
    """``HandClearance`` (every pair in one pinocchio call) against coal asked pair by pair:
    at random TCP poses around the tea table, the nearest distance and its pair, and
    ``beyond`` where nothing is nearer."""
    scene = load_scene("household")
    table = scene.object("tea_table")
    shapes = table.shapes(table.pose, {}) + scene.object("tea_can").shapes(
        scene.object("tea_can").pose, {}
    )
    clearance = hand.against(shapes)
    rng = np.random.default_rng(2)
    centre = table.pose.translation + np.array([0.0, 0.0, table.support.height])
    near = 0
    for _ in range(60):
        tcp = pin.SE3(
            pin.exp3(rng.normal(size=3)), centre + rng.uniform([-0.6, -0.6, -0.2], [0.6, 0.6, 0.4])
        )
        expected = min(
            (
                pair_distance(h.shape, tcp * h.in_tcp, s.shape, s.placement).distance,
                f"{h.link}|{s.owner}/{s.link}",
            )
            for h in hand.shapes
            for s in shapes
        )
        value, label = clearance.clearance(tcp)
        assert value == pytest.approx(expected[0], abs=1e-6) and label == expected[1]
        assert clearance.clearance(tcp, beyond=expected[0] - 1e-3) == (expected[0] - 1e-3, "")
        near += expected[0] < 0.05
    assert near > 5  # poses in and near contact, not only far ones


def test_the_reachability_map_agrees_with_ik_and_is_shorter_from_above_a_desk(robot):
    reach = ReachabilityMap(robot)
    side = reach.reachable(0.0, 0.8)
    above = reach.reachable(np.pi / 2, 0.8)
    assert side.size and above.size and above.max() < side.max()
    # its farthest distance from above is reached by IK; a step farther is not
    z = np.array([0.0, 0.0, -1.0])
    y = np.array([0.0, -1.0, 0.0])
    rotation = np.column_stack([np.cross(y, z), y, z])
    active = np.zeros(robot.nq, bool)
    active[BASE_DOF:ROBOT_DOF] = True

    def reached(r: float) -> bool:
        target = pin.SE3(rotation, np.array([ARM_MOUNT_X + r, 0.0, 0.8]))
        q0 = robot.q_of([0, 0, 0], [0.0, -1.6, 2.0, -2.0, -1.57, 0.0])
        return solve_ik(robot.model, robot.data, robot.tcp_frame, target, q0, _IK, active).success

    assert reached(float(above.max()))
    assert not reached(float(above.max()) + 0.1)
    lo, hi = reach.annulus(np.pi / 2, 0.8)
    assert hi <= above.max() - 0.05 + 1e-9 and lo < hi
