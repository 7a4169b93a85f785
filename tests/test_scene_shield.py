"""Every link kept off the walls and the furniture: the scene shield's dampers on the command
(``services/mpc/scene_shield.py``) and the OCP's penetration terms behind them."""

from __future__ import annotations

import casadi as ca
import coal
import numpy as np
import pinocchio as pin
import pytest

from benchmarks.encounters import run_encounter
from services.core.collision import pair_distance
from services.core.robot_model import load_robot
from services.core.scene import CollisionShape, load_scene
from services.mpc.options import MpcOptions
from services.mpc.scene_shield import SceneShield, ShieldSettings, room_shapes
from services.mpc.terms.rectangles import rectangle_distance

DT = 0.05
ARM = np.array([0.0, -1.2, 1.6, -0.4, 1.57, 0.0])
GUARDED = MpcOptions(scene_shield=ShieldSettings(), q_penetration=1e4)
LIMITS = np.array([0.5, 0.5, 0.5] + [0.5] * 6)


def _wall_ahead(robot, z: np.ndarray, gap: float) -> CollisionShape:
    """A wall across the base's +x, ``gap`` (m) from the nearest link."""
    wall = coal.Box(0.1, 6.0, 2.5)
    heading = z[2]
    ahead = np.array([np.cos(heading), np.sin(heading), 0.0])
    placement = pin.SE3(pin.rpy.rpyToMatrix(0, 0, heading), np.array([*z[:2], 1.25]) + 3 * ahead)
    shape = CollisionShape("walls", "wall_test", "wall_test", wall, placement)
    placement.translation -= (_nearest(robot, z, shape) - gap) * ahead
    return shape


def _nearest(robot, z: np.ndarray, shape: CollisionShape) -> float:
    data = robot.update_geometry(z)
    return min(
        pair_distance(g.geometry, data.oMg[i], shape.shape, shape.placement).distance
        for i, g in enumerate(robot.geom.geometryObjects)
    )


@pytest.fixture(scope="module")
def robot():
    return load_robot()


def _step(z: np.ndarray, u: np.ndarray) -> np.ndarray:
    """The configuration a period of command ``u`` (base frame) later."""
    c, s = np.cos(z[2]), np.sin(z[2])
    out = z.copy()
    out[:2] += DT * np.array([[c, -s], [s, c]]) @ u[:2]
    out[2:] += DT * u[2:]
    return out


def test_a_base_driving_at_a_wall_closes_at_most_xi_of_the_gap_per_period(robot):
    z = np.concatenate([[1.0, 2.0, 0.4], ARM])
    wall = _wall_ahead(robot, z, 0.05)
    shield, s = SceneShield(robot), ShieldSettings()
    u = np.array([0.5, 0.0, 0.0, *np.zeros(6)])  # 2.5 cm a period, straight at it
    bound = 0.05 - s.xi * (0.05 - s.safety)
    assert _nearest(robot, _step(z, u), wall) < bound - 5e-3  # what the command alone does
    held = shield.apply(u, z, z, [wall], LIMITS, DT)
    assert shield.last_rows and 0.0 < held[0] < 0.5
    assert _nearest(robot, _step(z, held), wall) >= bound - 2e-3


def test_a_command_away_from_the_wall_is_left_as_it_is(robot):
    z = np.concatenate([[1.0, 2.0, 0.4], ARM])
    wall = _wall_ahead(robot, z, 0.03)
    u = np.array([-0.3, 0.1, 0.2, 0.1, 0.0, -0.1, 0.0, 0.0, 0.0])
    assert np.array_equal(SceneShield(robot).apply(u, z, z, [wall], LIMITS, DT), u)


def test_a_base_inside_a_wall_is_pushed_out(robot):
    z = np.concatenate([[1.0, 2.0, 0.4], ARM])
    wall = _wall_ahead(robot, z, -0.04)
    reference = z.copy()
    reference[:2] -= 0.3 * np.array([np.cos(z[2]), np.sin(z[2])])  # the plan stays clear
    out = SceneShield(robot).apply(np.zeros(9), z, reference, [wall], LIMITS, DT)
    assert out[0] < -0.1  # backing out, base frame x


def test_where_the_plan_runs_inside_the_safety_gap_the_robot_may_follow_it(robot):
    """The fingers over the support they lift from: the reference 5 mm off a shape is no
    damper's fault; nearer than the reference less the tolerance is."""
    z = np.concatenate([[1.0, 2.0, 0.4], ARM])
    wall = _wall_ahead(robot, z, 0.006)
    shield = SceneShield(robot)
    assert np.array_equal(shield.apply(np.zeros(9), z, z, [wall], LIMITS, DT), np.zeros(9))
    clear = z.copy()
    clear[:2] -= 0.3 * np.array([np.cos(z[2]), np.sin(z[2])])
    pushed = shield.apply(np.zeros(9), z, clear, [wall], LIMITS, DT)
    assert pushed[0] < 0  # the plan keeps 2 cm there: the robot is sent back to it


def test_room_shapes_are_the_walls_and_the_furniture_not_the_movables_nor_what_is_held():
    scene = load_scene("household")
    poses = {name: pin.SE3.Identity() for name in scene.objects}
    shapes = room_shapes(scene, poses, {}, {"cabinet"})
    owners = {s.owner for s in shapes}
    assert "walls" in owners and "desk" in owners
    assert "cabinet" not in owners
    assert not owners & set(scene.movables)


def test_the_ocp_rectangle_distance_is_signed_with_a_gradient_inside():
    px, py = ca.SX.sym("px"), ca.SX.sym("py")
    d = rectangle_distance(0.0, 0.0, 0.3, 1.0, 0.1, px, py)
    f = ca.Function("d", [px, py], [d, ca.gradient(d, ca.vertcat(px, py))])
    inside, grad = f(0.0, 0.02)
    assert float(inside) == pytest.approx(-0.08, abs=2e-3)
    normal = np.array([-np.sin(0.3), np.cos(0.3)])
    assert np.array(grad).ravel() == pytest.approx(normal, abs=1e-6)
    outside, _ = f(*(0.3 * normal))
    assert float(outside) == pytest.approx(0.2, abs=2e-3)


@pytest.mark.slow
def test_a_dodge_does_not_drive_the_base_into_the_cabinet_door():
    """Encounter 9 of the household (the bench's): the base, dodging a person, went 0.27 m
    into the cabinet's door; the penetration terms and the shield (off by default:
    ``MpcOptions.scene_shield``) keep it off, and off the person too."""
    encounter = run_encounter("household", 9, GUARDED)
    assert encounter.outcome == "run"
    assert not encounter.scene_contact
    assert not encounter.collided
