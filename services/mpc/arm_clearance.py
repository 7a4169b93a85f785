"""Alg. 1's follower kept off what it leads: velocity dampers on the arm's links
(``MpcOptions.arm_dampers``; on by default, see there).

While the base OCP leads an articulated object, the arm follows the planned handle by
resolved-rate control (``follower.py``). When the base leaves its plan (to dodge a
pedestrian, say), the arm's least-squares rates reach the same handle from elsewhere, and
nothing in them knows the door is there: in Fig. 5b the forearm went 11 cm into the door it
opened. Each link of the arm near an obstacle (within ``influence``) is held off it by a
velocity damper (Faverjon and Tournassoud; Kanoun et al.): with d the link's distance to the
shape (coal, the links' own collision geometry), n the unit normal from the shape towards the
link and J_p the Jacobian of the link's witness point,

    n' (J_p,arm qdot + J_p,base base_rate - v_o) dt >= -xi (d - d_s),

v_o the obstacle's own velocity at its witness point (the door swings with the handle the
hand drags: taken from the door's planned motion over the period), so that the gap closes by
at most ``xi`` of what is left above ``d_s`` per period and never below it (a link already
closer is pushed back at that rate). The rates solve

    min |J_M qdot - V'|^2 + lambda^2 |qdot|^2 + mu |qdot - qdot_b|^2
    subject to the dampers and |qdot| <= limits

with proxsuite's dense QP; without an active damper it is the follower's closed form. (The
follower scales its rates as a whole past the limits, to keep the TCP's direction; a
damper's rates scaled so did not hold the link off: the QP bounds them joint by joint.)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin
import proxsuite

from services.core.collision import bounding_radius, coal_distance, to_coal
from services.core.robot_model import BASE_DOF, ROBOT_DOF, RobotModel
from services.core.scene import CollisionShape

__all__ = [
    "GUARDED_LINKS",
    "ArmDampers",
    "DamperRow",
    "MovingShape",
    "arm_dampers",
    "solve_with_dampers",
    "witness_jacobian",
]

# the links held off: the gripper and the wrist hold the handle, which is on the door
GUARDED_LINKS = frozenset({"shoulder_link", "upper_arm_link", "forearm_link"})


@dataclass(frozen=True)
class ArmDampers:
    """The dampers' settings: ``influence`` (m), the distance within which a link's damper
    acts; ``safety`` d_s (m), the gap it keeps; ``xi`` the fraction of the gap above d_s a
    period may close."""

    influence: float = 0.08
    safety: float = 0.01
    xi: float = 0.5


@dataclass(frozen=True)
class DamperRow:
    """One damper: c' qdot >= lower (m/s, c on the arm's six joints), ``sweep`` the part of
    ``lower`` that is the obstacle's own motion at the reference's full pace, and the distance
    (m) and link it came from."""

    c: np.ndarray
    lower: float
    sweep: float
    distance: float
    link: str


@dataclass(frozen=True)
class MovingShape:
    """An obstacle now (``shape``) and its placement one period later (``placement_next``)."""

    shape: CollisionShape
    placement_next: pin.SE3


def witness_jacobian(model: pin.Model, data: pin.Data, joint: int, point: np.ndarray) -> np.ndarray:
    """(3, nv): the world velocity of ``point`` (world, m), carried by ``joint``, per unit of
    each velocity, from the joint Jacobians ``data`` holds (``pin.computeJointJacobians``)."""
    J = pin.getJointJacobian(model, data, joint, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
    return J[:3] - pin.skew(point - data.oMi[joint].translation) @ J[3:]


def arm_dampers(
    robot: RobotModel,
    obstacles: list[MovingShape],
    base_rate: np.ndarray,
    dt: float,
    settings: ArmDampers,
) -> list[DamperRow]:
    """The dampers of the guarded links near ``obstacles``, at the configuration the robot's
    data holds (``pin.computeJointJacobians`` already called on it); ``base_rate`` (x, y,
    theta per s, world) is the base's predicted motion over the period ``dt`` (s)."""
    model, data = robot.model, robot.data
    pin.updateGeometryPlacements(model, data, robot.geom, robot.geom_data)
    rows = []
    for i, geometry in enumerate(robot.geom.geometryObjects):
        link = model.frames[geometry.parentFrame].name
        if link not in GUARDED_LINKS:
            continue
        placement = robot.geom_data.oMg[i]
        reach = bounding_radius(geometry.geometry) + settings.influence
        for moving in obstacles:
            obstacle = moving.shape
            gap = np.linalg.norm(obstacle.placement.translation - placement.translation)
            if gap - bounding_radius(obstacle.shape) > reach:
                continue
            res = coal_distance(
                geometry.geometry, to_coal(placement), obstacle.shape, to_coal(obstacle.placement)
            )
            if res.distance > settings.influence:
                continue
            J_point = witness_jacobian(model, data, geometry.parentJoint, res.point_a)
            n = res.normal
            lower = -settings.xi * (res.distance - settings.safety) / dt
            lower -= float(n @ J_point[:, :BASE_DOF] @ base_rate)
            swept = moving.placement_next * obstacle.placement.inverse()
            sweep = float(n @ (swept.act(res.point_b) - res.point_b)) / dt
            c = n @ J_point[:, BASE_DOF:ROBOT_DOF]
            rows.append(DamperRow(c, lower + sweep, sweep, res.distance, link))
    return rows


SLACK_WEIGHT = 1e4  # of a damper's violation squared ((m/s)^-2), against the TCP's error
PACE_WEIGHT = 10.0  # of (1 - pace)^2, in the TCP error's (m/s)^2: the full pace if it can be


def solve_with_dampers(
    normal: np.ndarray,
    linear: np.ndarray,
    J_arm: np.ndarray,
    feed_forward: np.ndarray,
    rows: list[DamperRow],
    limits: np.ndarray,
) -> tuple[np.ndarray, float, float]:
    """The arm's rates and the reference's pace h in [0, 1] together:

        min 1/2 qdot' N qdot - b' qdot - h qdot' J' f + 1/2 h^2 |f|^2 + w_h/2 (1 - h)^2
            + w_s/2 |s|^2
        s.t. c' qdot - h sweep + s >= lower - sweep, s >= 0, |qdot| <= limits, 0 <= h <= 1

    with N = ``normal`` and b = ``linear`` the follower's least-squares normal equations at
    pace 0 and f the TCP's feed-forward twist (its planned motion per s): the TCP tracks the
    reference at pace h, and the door it drags sweeps at h of its planned rate. Returns the
    rates (rad/s), the pace, and the largest slack (m/s of c' qdot), positive where even a
    standing reference leaves a damper unmet. (A pace tried from a list, 1, 0.5, ..., jumped
    the feed-forward between ticks.)"""
    n, m = normal.shape[0], len(rows)
    Jf = J_arm.T @ feed_forward
    H = np.zeros((n + 1 + m, n + 1 + m))
    H[:n, :n] = normal
    H[:n, n] = H[n, :n] = -Jf
    H[n, n] = feed_forward @ feed_forward + PACE_WEIGHT
    H[n + 1 :, n + 1 :] = SLACK_WEIGHT * np.eye(m)
    g = np.concatenate([-linear, [-PACE_WEIGHT], np.zeros(m)])
    C = np.hstack(
        [
            np.array([row.c for row in rows]),
            -np.array([[row.sweep] for row in rows]),
            np.eye(m),
        ]
    )
    lower = np.array([row.lower - row.sweep for row in rows])
    qp = proxsuite.proxqp.dense.QP(n + 1 + m, 0, m, True)  # with box constraints
    qp.settings.eps_abs = 1e-9
    qp.settings.max_iter = 200
    qp.settings.verbose = False
    lo = np.concatenate([-limits, [0.0], np.zeros(m)])
    hi = np.concatenate([limits, [1.0], np.full(m, 1e20)])
    qp.init(H, g, None, None, C, lower, np.full(m, 1e20), lo, hi)
    qp.solve()
    x = np.array(qp.results.x)
    rates = np.clip(x[:n], -limits, limits)
    return rates, float(np.clip(x[n], 0.0, 1.0)), float(max(0.0, x[n + 1 :].max()))
