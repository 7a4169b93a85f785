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
damper asks). What the action picks or holds is left out (a pick grasps it), and so is the
object Alg. 1 leads (its own dampers and barrier hold the robot off it).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import coal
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

    influence: float = 0.30
    safety: float = 0.02
    xi: float = 0.5
    plan_tolerance: float = 0.005
    # m/s^2: the deceleration along a damper's normal that the gap it leaves may take to
    # brake in: half the base's bound, for the turn and the tick's delay. The drives ramp
    # at their bounds, so a damper that let the gap close at xi of it per period met the
    # wall at 0.5 m/s with 5 cm left (household encounter 8)
    braking: float = 1.25
    # the pedestrians' dampers: a sphere within this of a person's cylinder (m, wider than
    # the walls': people move), kept ``pedestrian_safety`` (m) off it
    pedestrian_influence: float = 0.30
    pedestrian_safety: float = 0.02
    # m: the shield acts only while a tracked person is this near the base's centre (None:
    # always). It guards the dodge, where the OCP's soft barriers trade a wall against a
    # person; without people the OCP tracks a collision-free plan, and a shield that bent the
    # arm's command near a shelf pushed the hand into the cans on it (the generated
    # households of the bench: 0 contact steps without it, 71-213 with it in one)
    active_within: float | None = 2.5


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


def _corners(box: coal.Box, placement: pin.SE3) -> np.ndarray:
    """The eight corners (8, 3) of ``box`` placed at ``placement`` (world, m)."""
    signs = np.array([[a, b, c] for a in (-1, 1) for b in (-1, 1) for c in (-1, 1)], float)
    return (signs * np.asarray(box.halfSide)) @ placement.rotation.T + placement.translation


def room_shapes(
    scene: Scene,
    poses: dict[str, pin.SE3],
    joints: dict[str, dict[str, float]],
    skip: set[str],
) -> list[CollisionShape]:
    """The walls and every object but ``skip`` (what the action picks, holds or leads),
    where the tracked poses put them: the movables too, since a shield that left them out
    moved the hand off a shelf's side into the can beside the one it picked (a generated
    household of the bench: 213 contact steps)."""
    shapes = list(scene.static_shapes())
    for name, obj in scene.objects.items():
        if name in skip or name not in poses:
            continue
        shapes.extend(obj.shapes(poses[name], joints.get(name, {})))
    return shapes


class SceneShield:
    """Each tick's command made to keep every link off the room, and every sphere off the
    people (see the module), while a person is near (:meth:`active`)."""

    def __init__(self, robot: RobotModel, settings: ShieldSettings | None = None) -> None:
        self.robot = robot
        self.settings = settings or ShieldSettings()
        geometry = robot.geom.geometryObjects
        self._links = [robot.model.frames[g.parentFrame].name for g in geometry]
        self._radii = np.array([bounding_radius(g.geometry) for g in geometry])
        frames = [robot.model.frames[sphere.frame_id] for sphere in robot.spheres]
        self._sphere_joints = [f.parentJoint for f in frames]
        # each sphere's centre in its joint's frame
        self._sphere_offsets = np.array(
            [
                f.placement.act(np.asarray(sp.center))
                for f, sp in zip(frames, robot.spheres, strict=True)
            ]
        )
        self.last_rows: list[ShieldRow] = []

    def active(self, base: np.ndarray, people: np.ndarray) -> bool:
        """Whether the shield acts for a base at ``base`` (x, y, m) among ``people`` (n, 5:
        x, y, vx, vy, radius)."""
        within = self.settings.active_within
        if within is None:
            return True
        if not len(people):
            return False
        return bool(np.min(np.hypot(*(people[:, :2] - base[:2]).T)) <= within)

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

    def _closing(self, above: float, dt: float) -> float:
        """The rate (m/s) at which a gap ``above`` (m) its safety may close: xi of it per
        period, and no faster than the drives can brake in it (a negative ``above``, a gap
        inside its safety, opens at xi of the overlap per period)."""
        o = self.settings
        if above <= 0.0:
            return o.xi * above / dt
        return min(o.xi * above / dt, float(np.sqrt(2.0 * o.braking * above)))

    def _people_rows(self, people: np.ndarray, to_world: np.ndarray, dt: float) -> list[ShieldRow]:
        """The dampers of the robot's spheres near ``people`` (n, 5: x, y, vx, vy, radius in
        m and m/s), at the configuration whose joint Jacobians the robot's data holds: with
        d a sphere's distance to a person's cylinder and n the unit normal from the person
        to the sphere in the plane, n' (J_c T u - v_p) dt >= -xi (d - d_s)."""
        o, model, data = self.settings, self.robot.model, self.robot.data
        rows = []
        centres = np.array(
            [
                data.oMi[j].act(c)
                for j, c in zip(self._sphere_joints, self._sphere_offsets, strict=True)
            ]
        )
        radii = self.robot.sphere_radii
        for x, y, vx, vy, radius in people:
            gap = centres[:, :2] - [x, y]
            reach = np.hypot(gap[:, 0], gap[:, 1])
            d = reach - radii - radius
            for k in np.flatnonzero(d < o.pedestrian_influence):
                normal = np.array([*(gap[k] / max(reach[k], 1e-9)), 0.0])
                jac = witness_jacobian(model, data, self._sphere_joints[k], centres[k])
                rows.append(
                    ShieldRow(
                        c=(normal @ jac)[:ROBOT_DOF] @ to_world,
                        lower=-self._closing(d[k] - o.pedestrian_safety, dt)
                        + normal[:2] @ [vx, vy],
                        distance=float(d[k]),
                        link=self.robot.spheres[k].link,
                        shape="pedestrian",
                    )
                )
        return rows

    def rows(
        self,
        z: np.ndarray,
        z_ref: np.ndarray,
        shapes: list[CollisionShape],
        dt: float,
        people: np.ndarray | None = None,
    ) -> list[ShieldRow]:
        """The dampers at the robot's configuration ``z`` (9), the reference's ``z_ref`` (9)
        against ``shapes`` and ``people`` (n, 5: x, y, vx, vy, radius), for the period ``dt``
        (s)."""
        o, robot = self.settings, self.robot
        if not shapes and (people is None or not len(people)):
            return []
        model, data = robot.model, robot.data
        q = np.asarray(z, float)
        pin.computeJointJacobians(model, data, q)  # the placements with the Jacobians
        c, s = np.cos(q[2]), np.sin(q[2])
        to_world = np.eye(ROBOT_DOF)
        to_world[:2, :2] = [[c, -s], [s, c]]
        # a wall damper must not push the robot into a person (household encounter 8: held
        # off the south wall, the base was pushed 0.12 m into a person standing by it)
        crowd = self._people_rows(people, to_world, dt) if people is not None else []
        if not shapes:
            return crowd
        pin.updateGeometryPlacements(model, data, robot.geom, robot.geom_data)
        pairs = self._near_pairs(shapes)
        found = self._distances(pairs, shapes)
        active = [(p, r) for p, r in zip(pairs, found, strict=True) if r.distance < o.influence]
        if not active:
            return crowd
        geometry = robot.geom.geometryObjects
        # (pair, distance, point): coal's witness point, and a box's corners near the shape
        # along the same normal. A box turning by a wall changes the corner nearest it, and
        # a damper on the last nearest corner let the other one into the wall (household
        # encounter 8: the base turning through the heading square to the south wall)
        points = []
        for (i, k), res in active:
            points.append(((i, k), res, res.distance, res.point_a))
            if isinstance(geometry[i].geometry, coal.Box):
                for corner in _corners(geometry[i].geometry, robot.geom_data.oMg[i]):
                    d_corner = res.distance + float(res.normal @ (corner - res.point_a))
                    if d_corner < o.influence and d_corner > res.distance + 1e-6:
                        points.append(((i, k), res, d_corner, corner))
        normals = [
            res.normal @ witness_jacobian(model, data, geometry[i].parentJoint, point)
            for (i, _), res, _, point in points
        ]
        # the same pairs at the reference now: where the plan itself runs nearer than safety
        robot.update_geometry(np.asarray(z_ref[:ROBOT_DOF], float))
        planned = dict(
            zip(
                [p for p, _ in active],
                [r.distance for r in self._distances([p for p, _ in active], shapes)],
                strict=True,
            )
        )
        return crowd + [
            ShieldRow(
                c=normal[:ROBOT_DOF] @ to_world,
                lower=-self._closing(d - min(o.safety, planned[i, k] - o.plan_tolerance), dt),
                distance=d,
                link=self._links[i],
                shape=f"{shapes[k].owner}/{shapes[k].link}",
            )
            for ((i, k), _, d, _), normal in zip(points, normals, strict=True)
        ]

    def apply(
        self,
        u: np.ndarray,
        z: np.ndarray,
        z_ref: np.ndarray,
        shapes: list[CollisionShape],
        limits: np.ndarray,
        dt: float,
        people: np.ndarray | None = None,
        current: np.ndarray | None = None,
        ramp: np.ndarray | None = None,
    ) -> np.ndarray:
        """The command nearest ``u`` (9: base [vx, vy, wz] in the base frame, the arm's rates)
        that every damper allows, within ``limits``; ``u`` itself where it breaks none.
        ``people``: (n, 5) x, y, vx, vy, radius (m, m/s) of the pedestrians.

        ``current`` (9): the velocity the drives run at now, and ``ramp`` (9) how far they
        can change it in a period. The drives ramp from one to the other, so a damper then
        holds the period's mean, (current + u) / 2, and u is kept within the ramp (a damper
        on u alone let the robot run on into the wall while its drives braked)."""
        rows = self.rows(z, z_ref, shapes, dt, people)
        self.last_rows = rows
        u = np.asarray(u, float)
        lo, hi = -limits, limits
        if current is not None:
            # c' (current + u) / 2 >= lower, as c' u >= 2 lower - c' current
            rows = [replace(r, lower=2.0 * r.lower - float(r.c @ current)) for r in rows]
            if ramp is not None:
                lo = np.maximum(lo, np.minimum(current - ramp, limits))
                hi = np.minimum(hi, np.maximum(current + ramp, -limits))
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
        box_lo = np.concatenate([lo, np.zeros(m)])
        box_hi = np.concatenate([hi, np.full(m, 1e20)])
        qp.init(H, g, None, None, C, lower, np.full(m, 1e20), box_lo, box_hi)
        qp.solve()
        return np.clip(np.array(qp.results.x)[:n], lo, hi)
