"""The robot and scene models: URDFs load, UR5e kinematics match DH, spheres cover links."""

from __future__ import annotations

import coal
import numpy as np
import pinocchio as pin
import pytest

from services.core.robot_model import ARM_JOINTS, ROBOTS_DIR, load_robot
from services.core.scene import load_scene

# Universal Robots' published DH parameters of the UR5e.
UR5E_D = [0.1625, 0.0, 0.0, 0.1333, 0.0997, 0.0996]
UR5E_A = [0.0, -0.425, -0.3922, 0.0, 0.0, 0.0]
UR5E_ALPHA = [np.pi / 2, 0.0, 0.0, np.pi / 2, -np.pi / 2, 0.0]


def dh_forward(q: np.ndarray) -> np.ndarray:
    T = np.eye(4)
    for theta, d, a, alpha in zip(q, UR5E_D, UR5E_A, UR5E_ALPHA, strict=True):
        ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
        T = T @ np.array(
            [
                [ct, -st * ca, st * sa, a * ct],
                [st, ct * ca, -ct * sa, a * st],
                [0, sa, ca, d],
                [0, 0, 0, 1],
            ]
        )
    return T


@pytest.mark.parametrize("urdf", sorted(ROBOTS_DIR.glob("**/*.urdf")), ids=lambda p: p.name)
def test_every_urdf_loads_in_pinocchio(urdf):
    model = pin.buildModelFromUrdf(str(urdf))
    geom = pin.buildGeomFromUrdf(model, str(urdf), pin.GeometryType.COLLISION)
    assert model.nframes > 1
    assert len(geom.geometryObjects) > 0


def test_ur5e_forward_kinematics_matches_published_dh():
    robot = load_robot()
    rng = np.random.default_rng(7)
    for _ in range(25):
        arm = rng.uniform(-np.pi, np.pi, 6)
        base = rng.uniform([-2, -2, -np.pi], [2, 2, np.pi])
        q = robot.q_of(base, arm)
        ur_base = robot.frame_pose(q, "ur_base_link")
        tool0 = robot.frame_pose(q, "tool0")
        relative = (ur_base.inverse() * tool0).homogeneous
        np.testing.assert_allclose(relative, dh_forward(arm), atol=1e-9)


def test_virtual_base_moves_the_robot_in_the_plane():
    robot = load_robot()
    arm = np.zeros(6)
    p0 = robot.tcp_pose(robot.q_of([0, 0, 0], arm)).translation
    p1 = robot.tcp_pose(robot.q_of([1.0, 2.0, np.pi / 2], arm)).translation
    expected = np.array([1.0 - p0[1], 2.0 + p0[0], p0[2]])
    np.testing.assert_allclose(p1, expected, atol=1e-12)


def test_joint_limits_are_the_ur5e_ones():
    robot = load_robot()
    arm_upper = robot.upper[3:]
    np.testing.assert_allclose(
        arm_upper, [2 * np.pi, 2 * np.pi, np.pi, 2 * np.pi, 2 * np.pi, 2 * np.pi]
    )
    assert list(robot.model.names)[4:] == list(ARM_JOINTS)


def _surface_points(shape: coal.CollisionGeometry, n: int, rng) -> np.ndarray:
    if isinstance(shape, coal.Box):
        h = shape.halfSide
        pts = rng.uniform(-h, h, (n, 3))
        axis = rng.integers(0, 3, n)
        pts[np.arange(n), axis] = np.sign(rng.uniform(-1, 1, n)) * h[axis]
        return pts
    if isinstance(shape, coal.Cylinder):
        ang = rng.uniform(0, 2 * np.pi, n)
        z = rng.uniform(-shape.halfLength, shape.halfLength, n)
        return np.stack([shape.radius * np.cos(ang), shape.radius * np.sin(ang), z], axis=1)
    raise AssertionError(f"unexpected shape {type(shape)}")


def test_collision_spheres_cover_every_link():
    robot = load_robot()
    rng = np.random.default_rng(3)
    for _ in range(10):
        q = robot.q_of(rng.uniform(-1, 1, 3), rng.uniform(-np.pi, np.pi, 6))
        centers = robot.sphere_centers(q)
        radii = robot.sphere_radii
        gdata = robot.update_geometry(q)
        for i, obj in enumerate(robot.geom.geometryObjects):
            pts = _surface_points(obj.geometry, 400, rng)
            world = (gdata.oMg[i].rotation @ pts.T).T + gdata.oMg[i].translation
            dist = np.linalg.norm(world[:, None, :] - centers[None], axis=2) - radii[None]
            worst = dist.min(axis=1).max()
            assert worst <= 1e-9, f"{obj.name}: a surface point is {worst:.3f} m outside"


def test_sphere_radii_are_the_papers():
    robot = load_robot()
    base = [s.radius for s in robot.spheres if s.link == "base_link"]
    arm = [s.radius for s in robot.spheres if s.link != "base_link"]
    assert base and set(base) == {0.4}
    assert arm and set(arm) == {0.15}


@pytest.mark.parametrize("name", ["household", "closet"])
def test_scenes_load_with_their_affordances(name):
    scene = load_scene(name)
    assert scene.walls
    for obj in scene.objects.values():
        shapes = obj.shapes(obj.pose, obj.joints)
        assert shapes, obj.name
        if obj.articulated:
            lo, hi = obj.joint_limits(obj.articulated.joint)
            assert lo <= obj.articulated.closed < obj.articulated.open <= hi


def test_household_is_figure_6():
    scene = load_scene("household")
    assert {"cabinet", "tea_table", "desk", "tea_can"} <= set(scene.objects)
    cabinet, can = scene.object("cabinet"), scene.object("tea_can")
    local = cabinet.pose.actInv(can.pose.translation)
    assert np.all(local >= cabinet.container.min) and np.all(local <= cabinet.container.max)
    assert cabinet.joints["door_joint"] == cabinet.articulated.closed


def test_door_opens_outward():
    scene = load_scene("household")
    cabinet = scene.object("cabinet")
    closed = cabinet.link_pose("handle", cabinet.pose, {"door_joint": 0.0}).translation
    opened = cabinet.link_pose("handle", cabinet.pose, {"door_joint": np.pi / 2}).translation
    front = cabinet.pose.rotation[:, 0]
    assert (opened - cabinet.pose.translation) @ front > (closed - cabinet.pose.translation) @ front
