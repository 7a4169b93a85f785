"""The command kept off the room: velocity dampers on every link against the walls and the
furniture, applied to each tick's command after the OCP.

The OCP's wall and furniture terms are Eq. 5's relaxed barriers: about 1/alpha_1 inside the
margin and flat beyond it, so a robot that a pedestrian has pushed a few centimetres into a
wall meets no gradient that pushes it back, and the pedestrian's barrier, the stronger, drives
it on. In the encounters bench the base went 0.33 m into the household's south wall (the arm
with it) and 0.27 m into the cabinet's door while it dodged. The shield is the hard part of
that guard: with d a link's distance to a shape (coal, the link's own collision geometry, as
the simulator checks it), n the unit normal from the shape towards the link and J_p the
Jacobian of the link's witness point (over the base's world rates and the arm's), each pair
within ``influence`` gets

    n' J_p T(theta) u dt >= -xi (d - d_s)

(Faverjon and Tournassoud's damper, as ``arm_clearance.py`` holds the arm off a door it
leads), T(theta) taking the base-frame command u to world rates. So the gap closes by at most
``xi`` of what is left above d_s per period, and a link already inside is pushed out at that
rate. The plan may run nearer than ``safety`` (the fingers over the support they lift from):
there d_s = min(safety, d_ref - ``plan_tolerance``), d_ref the same pair's distance at the
reference's configuration now, so the robot may come as near as its plan and no nearer. The
command is changed only where it breaks a damper: then

    min |W (u - u_mpc)|^2 + w_s |s|^2  s.t.  C u + s >= lower, s >= 0, |u| <= limits

(proxsuite's dense QP; the slack s keeps it feasible where the limits cannot give what a
damper asks). Movable objects are left out (a pick grasps them) and so is the object Alg. 1
leads (its own dampers and barrier hold the robot off it).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin
import proxsuite

from services.core.collision import bounding_radius, distance_lower_bounds, pair_distance
from services.core.robot_model import ROBOT_DOF, RobotModel
from services.core.scene import CollisionShape, Scene
from services.mpc.arm_clearance import witness_jacobian

__all__ = ["SceneShield", "ShieldRow", "ShieldSettings", "room_shapes"]


@dataclass(frozen=True)
class ShieldSettings:
    """``influence`` (m): the distance within which a pair's damper acts; ``safety`` d_s (m),
    the gap kept where the plan keeps it too; ``xi``, the fraction of the gap above d_s that a
    period may close; ``plan_tolerance`` (m), how much nearer than its reference a link may
    come where the reference runs inside ``safety``."""

    influence: float = 0.10
    safety: float = 0.02
    xi: float = 0.5
    plan_tolerance: float = 0.005


@dataclass(frozen=True)
class ShieldRow:
    """One damper: c' u >= lower (u the 9-vector command, base frame), from ``link`` at
    ``distance`` (m) of ``shape`` (owner/link)."""

    c: np.ndarray
    lower: float
    distance: float
    link: str
    shape: str


SLACK_WEIGHT = 1e4  # of a damper's violation squared ((m/s)^-2)
# |W (u - u_mpc)|^2: m/s for the base's translation; rad/s weighed as the motion they give
# about half a metre out
COMMAND_WEIGHTS = np.array([1.0, 1.0, 0.5, 0.5, 0.5, 0.5, 0.3, 0.3, 0.3])


def room_shapes(
    scene: Scene,
    poses: dict[str, pin.SE3],
    joints: dict[str, dict[str, float]],
    skip: set[str],
) -> list[CollisionShape]:
    """The walls and every piece of furniture but ``skip``, where the tracked poses put them
    (movable objects are not furniture: a pick grasps them)."""
    shapes = list(scene.static_shapes())
    for name, obj in scene.objects.items():
        if obj.movable is not None or name in skip or name not in poses:
            continue
        shapes.extend(obj.shapes(poses[name], joints.get(name, {})))
    return shapes


class SceneShield:
    """Each tick's command made to keep every link off the room (see the module)."""

    def __init__(self, robot: RobotModel, settings: ShieldSettings | None = None) -> None:
        self.robot = robot
        self.settings = settings or ShieldSettings()
        geometry = robot.geom.geometryObjects
        self._links = [robot.model.frames[g.parentFrame].name for g in geometry]
        self._radii = np.array([bounding_radius(g.geometry) for g in geometry])
        self.last_rows: list[ShieldRow] = []

    def _near_pairs(self, shapes: list[CollisionShape]) -> list[tuple[int, int]]:
        """(geometry, shape) pairs that may come within the influence: the link's bounding
        sphere against the shape's box or cylinder (exact) or bounding sphere."""
        data = self.robot.geom_data
        centres = np.array([data.oMg[i].translation for i in range(len(self._links))])
        bounds = distance_lower_bounds(centres, shapes).T - self._radii[:, None]
        near = np.nonzero(bounds < self.settings.influence)
        return [(int(i), int(s)) for i, s in zip(*near, strict=True)]

    def _distances(self, pairs: list[tuple[int, int]], shapes: list[CollisionShape]) -> list:
        geometry, data = self.robot.geom.geometryObjects, self.robot.geom_data
        return [
            pair_distance(geometry[i].geometry, data.oMg[i], shapes[s].shape, shapes[s].placement)
            for i, s in pairs
        ]

    def rows(
        self, z: np.ndarray, z_ref: np.ndarray, shapes: list[CollisionShape], dt: float
    ) -> list[ShieldRow]:
        """The dampers at the robot's configuration ``z`` (9), the reference's ``z_ref`` (9)
        against ``shapes``, for the period ``dt`` (s)."""
        o, robot = self.settings, self.robot
        if not shapes:
            return []
        model, data = robot.model, robot.data
        q = np.asarray(z, float)
        pin.computeJointJacobians(model, data, q)  # the placements with the Jacobians
        pin.updateGeometryPlacements(model, data, robot.geom, robot.geom_data)
        pairs = self._near_pairs(shapes)
        found = self._distances(pairs, shapes)
        active = [(p, r) for p, r in zip(pairs, found, strict=True) if r.distance < o.influence]
        if not active:
            return []
        c, s = np.cos(q[2]), np.sin(q[2])
        to_world = np.eye(ROBOT_DOF)
        to_world[:2, :2] = [[c, -s], [s, c]]
        geometry = robot.geom.geometryObjects
        normals = [
            res.normal @ witness_jacobian(model, data, geometry[i].parentJoint, res.point_a)
            for (i, _), res in active
        ]
        # the same pairs at the reference now: where the plan itself runs nearer than safety
        robot.update_geometry(np.asarray(z_ref[:ROBOT_DOF], float))
        planned = [r.distance for r in self._distances([p for p, _ in active], shapes)]
        return [
            ShieldRow(
                c=normal[:ROBOT_DOF] @ to_world,
                lower=-o.xi * (res.distance - min(o.safety, d_ref - o.plan_tolerance)) / dt,
                distance=res.distance,
                link=self._links[i],
                shape=f"{shapes[k].owner}/{shapes[k].link}",
            )
            for ((i, k), res), normal, d_ref in zip(active, normals, planned, strict=True)
        ]

    def apply(
        self,
        u: np.ndarray,
        z: np.ndarray,
        z_ref: np.ndarray,
        shapes: list[CollisionShape],
        limits: np.ndarray,
        dt: float,
    ) -> np.ndarray:
        """The command nearest ``u`` (9: base [vx, vy, wz] in the base frame, the arm's rates)
        that every damper allows, within ``limits``; ``u`` itself where it breaks none."""
        rows = self.rows(z, z_ref, shapes, dt)
        self.last_rows = rows
        u = np.asarray(u, float)
        if not rows or all(row.c @ u >= row.lower - 1e-9 for row in rows):
            return u
        n, m = ROBOT_DOF, len(rows)
        W = COMMAND_WEIGHTS**2
        H = np.zeros((n + m, n + m))
        H[:n, :n] = np.diag(W)
        H[n:, n:] = SLACK_WEIGHT * np.eye(m)
        g = np.concatenate([-W * u, np.zeros(m)])
        C = np.hstack([np.array([row.c for row in rows]), np.eye(m)])
        lower = np.array([row.lower for row in rows])
        qp = proxsuite.proxqp.dense.QP(n + m, 0, m, True)
        qp.settings.eps_abs = 1e-9
        qp.settings.max_iter = 200
        qp.settings.verbose = False
        lo = np.concatenate([-limits, np.zeros(m)])
        hi = np.concatenate([limits, np.full(m, 1e20)])
        qp.init(H, g, None, None, C, lower, np.full(m, 1e20), lo, hi)
        qp.solve()
        return np.clip(np.array(qp.results.x)[:n], -limits, limits)
