"""VKC construction: the inverted articulated chain and the rigid attachment."""

from __future__ import annotations

import numpy as np
import pytest

from services.core.robot_model import load_robot
from services.core.scene import load_scene
from services.motion_planner.grasps import handle_grasps, side_grasps
from services.motion_planner.vkc import VkcKind, build_vkc


@pytest.fixture(scope="module")
def models():
    return load_robot(), load_scene("household")


@pytest.mark.parametrize("scene_name,obj_name", [("household", "cabinet"), ("closet", "closet")])
def test_inverted_chain_gives_the_original_models_poses(scene_name, obj_name):
    robot, scene = load_robot(), load_scene(scene_name)
    obj = scene.object(obj_name)
    grasp = handle_grasps()[0].inverse()  # the handle in the TCP frame
    vkc = build_vkc(robot, obj, grasp, obj.pose)
    assert vkc.kind is VkcKind.articulated and vkc.nq == 10
    rng = np.random.default_rng(11)
    lo, hi = obj.joint_limits(obj.articulated.joint)
    for _ in range(50):
        x = np.concatenate(
            [rng.uniform(-3, 3, 2), rng.uniform(-np.pi, np.pi, 7), rng.uniform(lo, hi, 1)]
        )
        root = vkc.frame_pose(x, vkc.object_frame)
        handle = vkc.frame_pose(x, vkc.handle_frame)
        # the original model, placed where the chain puts its root, at the same q_O
        original = obj.link_pose(obj.articulated.handle, root, {obj.articulated.joint: x[9]})
        np.testing.assert_allclose(original.homogeneous, handle.homogeneous, atol=1e-12)
        # and the handle is where the virtual attachment says: at the grasp from the TCP
        tcp = vkc.frame_pose(x, vkc.tcp_frame)
        np.testing.assert_allclose((tcp * grasp).homogeneous, handle.homogeneous, atol=1e-12)


def test_closed_chain_puts_the_cabinet_at_its_world_pose(models):
    """Where the closure holds, the inverted chain's root is the cabinet's world pose."""
    robot, scene = models
    cabinet = scene.object("cabinet")
    grasp = handle_grasps()[0].inverse()
    vkc = build_vkc(robot, cabinet, grasp, cabinet.pose)
    from services.core.ik import IkOptions, solve_ik

    rng = np.random.default_rng(5)
    for q_door in rng.uniform(0.0, 1.5, 5):
        x0 = np.concatenate([[3.2, 0.3, 0.0], [0.0, -1.26, 2.34, -1.09, 1.17, -1.57], [q_door]])
        active = np.ones(10, bool)
        active[9] = False
        res = solve_ik(
            vkc.model,
            vkc.ik_data,
            vkc.object_frame,
            cabinet.pose,
            x0,
            IkOptions(max_iterations=300),
            active,
        )
        assert res.success
        handle = vkc.frame_pose(res.q, vkc.handle_frame)
        truth = cabinet.link_pose("handle", cabinet.pose, {"door_joint": q_door})
        np.testing.assert_allclose(handle.homogeneous, truth.homogeneous, atol=1e-3)


def test_rigid_vkc_carries_the_object_on_the_attachment(models):
    robot, scene = models
    can = scene.object("tea_can")
    grasp = side_grasps()[3].inverse()
    vkc = build_vkc(robot, can, grasp)
    assert vkc.kind is VkcKind.rigid and vkc.nq == 9
    assert vkc.object_geoms, "the carried object's geometry rides on the chain"
    x = robot.q_of([1.0, 0.5, 0.3], [0.1, -1.2, 1.8, -1.0, 1.2, 0.3])
    np.testing.assert_allclose(
        vkc.frame_pose(x, vkc.object_frame).homogeneous,
        (vkc.frame_pose(x, vkc.tcp_frame) * grasp).homogeneous,
        atol=1e-12,
    )


def test_grasp_frames_are_rotations():
    for g in handle_grasps() + side_grasps():
        assert np.allclose(g.rotation.T @ g.rotation, np.eye(3))
        assert np.isclose(np.linalg.det(g.rotation), 1.0)
        assert abs(g.rotation[2, 2]) < 1e-12, "approaches are horizontal"


def test_kinematics_are_a_value_that_refuses_to_be_read_once_stale(models):
    from services.core.ik import IkOptions, solve_ik
    from services.motion_planner import StaleKinematics
    from services.motion_planner.goals import FrameGoal, residual_and_jacobian

    robot, _ = models
    vkc = build_vkc(robot)
    x_a = np.array([0.5, 0.2, 0.3, 0.1, -1.2, 2.0, -1.0, 1.2, -1.5])
    x_b = x_a + 0.2
    a = vkc.kinematics(x_a, jacobians=True)
    tcp_a = a.frame_pose(vkc.tcp_frame)
    term = FrameGoal(vkc.tcp_frame, tcp_a)
    r, J = residual_and_jacobian(term, a)
    assert np.abs(r).max() < 1e-12 and J.shape == (6, 9)
    # IK works on its own data: the chain's kinematics stay current through it
    solve_ik(vkc.model, vkc.ik_data, vkc.tcp_frame, tcp_a, x_b, IkOptions(max_iterations=5))
    np.testing.assert_array_equal(a.frame_pose(vkc.tcp_frame).homogeneous, tcp_a.homogeneous)
    b = vkc.kinematics(x_b)
    # pinocchio's data now holds x_b: a reader of a would get b's numbers, so it raises
    with pytest.raises(StaleKinematics):
        a.frame_pose(vkc.tcp_frame)
    with pytest.raises(StaleKinematics):
        residual_and_jacobian(term, a)
    with pytest.raises(ValueError, match="without Jacobians"):
        b.frame_jacobian(vkc.tcp_frame)
    assert not np.allclose(b.frame_pose(vkc.tcp_frame).translation, tcp_a.translation)


def test_ik_gives_up_on_a_target_out_of_reach_once_its_error_stalls(models):
    """With ``stall_iterations`` the IK stops when its best error has not fallen by 1 % for
    that many iterations: a target 3 m above the arm ends long before ``max_iterations``
    (the goal search tried many such placements at 150 iterations each); a reachable target
    converges as without it."""
    from services.core.ik import IkOptions, solve_ik

    robot = load_robot()
    vkc = build_vkc(robot)
    x = np.array([0.0, 0.0, 0.0, 0.2, -1.3, 1.9, -0.6, 1.5, 0.1])
    reachable = vkc.frame_pose(x, vkc.tcp_frame)
    far = vkc.frame_pose(x, vkc.tcp_frame)
    far.translation[2] += 3.0
    x0 = x.copy()
    x0[3:] += 0.3
    active = np.ones(vkc.nq, bool)
    active[:3] = False
    options = IkOptions(max_iterations=150, damping=1e-4, stall_iterations=20)
    patient = IkOptions(max_iterations=150, damping=1e-4)
    gave_up = solve_ik(vkc.model, vkc.ik_data, vkc.tcp_frame, far, x0, options, active)
    assert not gave_up.success and gave_up.iterations < 60
    assert not solve_ik(vkc.model, vkc.ik_data, vkc.tcp_frame, far, x0, patient, active).success
    reached = solve_ik(vkc.model, vkc.ik_data, vkc.tcp_frame, reachable, x0, options, active)
    assert reached.success
    same = solve_ik(vkc.model, vkc.ik_data, vkc.tcp_frame, reachable, x0, patient, active)
    np.testing.assert_array_equal(reached.q, same.q)
