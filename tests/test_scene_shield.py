"""Every link kept off the walls and the furniture, and every sphere off the people: the
scene shield's dampers on the command (``services/mpc/scene_shield.py``) and the OCP's
penetration terms behind them."""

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
UNGUARDED = MpcOptions(scene_shield=None, q_penetration=0.0)
RAMP = MpcOptions().acceleration_limits() * DT  # how far the drives change a command a period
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


def _wall_beside(robot, z: np.ndarray, gap: float) -> CollisionShape:
    """A wall along world x on the base's +y side (heading 0), ``gap`` (m) from the nearest
    link."""
    placement = pin.SE3(np.eye(3), np.array([z[0], z[1] + 3.0, 1.25]))
    shape = CollisionShape("walls", "wall_test", "wall_test", coal.Box(6.0, 0.1, 2.5), placement)
    placement.translation[1] -= _nearest(robot, z, shape) - gap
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


def test_the_shield_acts_only_while_a_person_is_near(robot):
    """Without people the OCP tracks a collision-free plan and the shield stays out of the
    way (bending the arm's command by a shelf, it pushed the hand into the cans on it); a
    person within ``active_within`` of the base turns it on."""
    shield, s = SceneShield(robot), ShieldSettings()
    base = np.array([1.0, 2.0])
    assert not shield.active(base, np.empty((0, 5)))
    far = np.array([[base[0] + s.active_within + 0.5, base[1], 0.0, 0.0, 0.25]])
    near = np.array([[base[0] + s.active_within - 0.5, base[1], -0.5, 0.0, 0.25]])
    assert not shield.active(base, far)
    assert shield.active(base, np.vstack([far, near]))
    assert SceneShield(robot, ShieldSettings(active_within=None)).active(base, np.empty((0, 5)))


def test_room_shapes_are_the_walls_and_every_object_but_what_the_action_handles():
    scene = load_scene("household")
    poses = {name: pin.SE3.Identity() for name in scene.objects}
    shapes = room_shapes(scene, poses, {}, {"cabinet"})
    owners = {s.owner for s in shapes}
    assert "walls" in owners and "desk" in owners
    assert "cabinet" not in owners
    assert set(scene.movables) <= owners  # the cans beside the one picked
    assert "tea_can" not in {s.owner for s in room_shapes(scene, poses, {}, {"tea_can"})}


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


def _backed_off(z: np.ndarray, by: float = 0.3) -> np.ndarray:
    """``z`` moved ``by`` (m) back along the base's heading: a plan clear of a wall ahead."""
    out = z.copy()
    out[:2] -= by * np.array([np.cos(z[2]), np.sin(z[2])])
    return out


def _drive(z: np.ndarray, v: np.ndarray, target: np.ndarray, substeps: int = 10):
    """A period of the drives ramping from ``v`` towards ``target`` at their bounds, as the
    simulator steps them: the configuration and velocity after it, and the configurations
    passed through."""
    path = []
    for _ in range(substeps):
        v = v + np.clip(target - v, -RAMP / substeps, RAMP / substeps)
        c, s = np.cos(z[2]), np.sin(z[2])
        z = z.copy()
        z[:2] += DT / substeps * np.array([[c, -s], [s, c]]) @ v[:2]
        z[2:] += DT / substeps * v[2:]
        path.append(z)
    return z, v, path


def test_the_shield_brakes_in_time_for_drives_that_ramp(robot):
    """The OCP keeps asking the pick's 0.8 m/s straight at a wall 0.4 m ahead; the drives
    ramp at their bounds. Told the drives' velocity and ramp, the shield holds the period's
    mean and brakes on the curve the drives can follow: no link comes within 1 cm of the
    wall (the safety gap is 2 cm)."""
    z = np.concatenate([[1.0, 2.0, 0.4], ARM])
    wall = _wall_ahead(robot, z, 0.4)
    plan = _backed_off(z)  # the plan keeps clear of the wall
    shield, v = SceneShield(robot), np.zeros(9)
    asked = np.array([0.8, 0.0, 0.0, *np.zeros(6)])
    limits = np.array([0.8, 0.8, 0.5] + [0.5] * 6)
    nearest = np.inf
    for _tick in range(50):
        u = shield.apply(asked, z, plan, [wall], limits, DT, current=v, ramp=RAMP)
        z, v, path = _drive(z, v, u)
        nearest = min(nearest, *(_nearest(robot, q, wall) for q in path[4::5]))
    assert nearest > 0.01, nearest


@pytest.mark.parametrize("corners", [True, False])
def test_a_base_turning_square_to_a_wall_keeps_both_corners_off_it(robot, corners, monkeypatch):
    """The base 3 cm from a wall along its side, turned 0.15 rad off square and turning
    through square at 0.5 rad/s while the OCP asks to close in at 0.3 m/s: the corner
    nearest the wall changes as it turns, and each corner has its damper. With coal's
    witness point alone (one corner), the other corner went 3 cm into the wall (household
    encounter 8, the base turning in the room's corner)."""
    import services.mpc.scene_shield as module

    if not corners:
        monkeypatch.setattr(module, "_corners", lambda box, placement: np.empty((0, 3)))
    z = np.concatenate([[1.0, 2.0, 0.15], ARM])
    wall = _wall_beside(robot, z, 0.03)
    plan = z.copy()
    plan[1] -= 0.3  # the plan keeps clear of the wall
    shield, v = SceneShield(robot), np.zeros(9)
    nearest = np.inf
    for _tick in range(40):
        asked = np.array([0.0, 0.0, -0.5, *np.zeros(6)])
        asked[:2] = 0.3 * np.array([np.sin(z[2]), np.cos(z[2])])  # towards the wall (+y)
        u = shield.apply(asked, z, plan, [wall], LIMITS, DT, current=v, ramp=RAMP)
        z, v, path = _drive(z, v, u)
        nearest = min(nearest, *(_nearest(robot, q, wall) for q in path[4::5]))
    if corners:
        assert nearest > 0.01, nearest
    else:
        assert nearest < -0.01, nearest


def test_a_wall_damper_does_not_push_the_robot_into_a_person(robot):
    """The base 4 cm into a wall ahead, a person standing just behind it: backing out of the
    wall as fast as the wall's damper asks would put a sphere into the person. The
    pedestrians' dampers hold the backing to what the person's gap allows (household
    encounter 8: pushed off the south wall, the base went 0.12 m into a person)."""
    z = np.concatenate([[1.0, 2.0, 0.4], ARM])
    wall = _wall_ahead(robot, z, -0.04)
    back = -np.array([np.cos(z[2]), np.sin(z[2])])
    centres, radii = robot.sphere_centers(z)[:, :2], robot.sphere_radii
    reach = max(float(back @ (c - z[:2]) + r) for c, r in zip(centres, radii, strict=True))
    person = np.array([*(z[:2] + back * (reach + 0.25 + 0.03)), 0.0, 0.0, 0.25])
    shield, s = SceneShield(robot), ShieldSettings()
    plan = _backed_off(z)  # the plan stays clear of the wall
    alone = shield.apply(np.zeros(9), z, plan, [wall], LIMITS, DT)
    assert alone[0] < -0.1  # the wall alone: backing out fast
    held = shield.apply(np.zeros(9), z, plan, [wall], LIMITS, DT, person[None])
    after = _step(z, held)
    gaps = np.linalg.norm(robot.sphere_centers(after)[:, :2] - person[:2], axis=1) - radii - 0.25
    gap_now = np.linalg.norm(centres - person[:2], axis=1) - radii - 0.25
    assert gaps.min() >= gap_now.min() - s.xi * (gap_now.min() - s.pedestrian_safety) - 2e-3
    assert held[0] > alone[0]


def test_a_person_walking_at_the_robot_is_backed_away_from(robot):
    """A person 5 cm off a sphere, walking at the robot at 0.7 m/s, the OCP asking for
    nothing: the shield's command moves the robot away, so that over the period the gap
    closes by no more than the damper lets it (which standing still would not keep)."""
    z = np.concatenate([[1.0, 2.0, 0.4], ARM])
    ahead = np.array([np.cos(z[2]), np.sin(z[2])])
    centres, radii = robot.sphere_centers(z)[:, :2], robot.sphere_radii
    reach = max(float(ahead @ (c - z[:2]) + r) for c, r in zip(centres, radii, strict=True))
    position = z[:2] + ahead * (reach + 0.25 + 0.05)
    person = np.array([*position, *(-0.7 * ahead), 0.25])
    out = SceneShield(robot).apply(np.zeros(9), z, z, [], LIMITS, DT, person[None])
    moved = person[:2] + person[2:4] * DT

    def gap(q: np.ndarray, at: np.ndarray) -> float:
        d = np.linalg.norm(robot.sphere_centers(q)[:, :2] - at, axis=1) - radii - 0.25
        return float(d.min())

    now, s = gap(z, person[:2]), ShieldSettings()
    allowed = now - min(
        s.xi * (now - s.pedestrian_safety),
        np.sqrt(2 * s.braking * (now - s.pedestrian_safety)) * DT,
    )
    assert gap(z, moved) < allowed - 5e-3  # standing still breaks the damper
    assert gap(_step(z, out), moved) >= allowed - 3e-3


@pytest.mark.slow
@pytest.mark.parametrize("seed", [8, 9])
def test_a_dodge_drives_into_neither_the_room_nor_the_people(seed):
    """Household encounters 8 and 9 (the bench's), with the default options: the base,
    dodging, went 0.33 m into the south wall (8) and 0.27 m into the cabinet's door (9)
    without the shield; with the walls' dampers alone, seed 8's people walked 0.19 m into the
    base, held against the wall. With the people's dampers, the predicted people stopping at
    the walls and the detour's finer stamps, it touches nothing."""
    encounter = run_encounter("household", seed)
    assert encounter.outcome == "run"
    assert not encounter.scene_contact
    assert not encounter.collided


@pytest.mark.slow
@pytest.mark.full
def test_without_the_guards_a_dodge_drives_into_the_wall():
    """The same encounter 8 with neither the shield nor the penetration terms: the base
    still goes into the south wall (the defect the guards are there for)."""
    encounter = run_encounter("household", 8, UNGUARDED)
    assert encounter.outcome == "run"
    assert encounter.scene_contact
