"""The motion planner: an action on the world -> a collision-free, time-parameterized VKC
trajectory, or a typed failure.

For each goal candidate (grasp or placement, best first): IK of the goal from several seeds,
a seed trajectory through the grid base path, sequential convex optimization on the VKC,
time parameterization, and a dense coal check of the timed path. The first candidate that
passes every step is the plan.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Iterator
from dataclasses import dataclass, field, replace

import numpy as np
import pinocchio as pin

from schemas import GroundTruth, Trajectory
from schemas.motion import PlanFailureKind
from services.core.ik import IkOptions, solve_ik
from services.core.robot_model import ARM_JOINTS, BASE_JOINTS, ROBOT_DOF, RobotModel, load_robot
from services.core.scene import CollisionShape, Scene
from services.core.se3 import pose_to_se3
from services.core.table1 import TABLE_I
from services.motion_planner.collisions import CollisionModel, CollisionOptions
from services.motion_planner.dense_check import first_contact
from services.motion_planner.goals import FrameGoal, GoalSet, JointGoal
from services.motion_planner.grasps import APPROACH_DISTANCE, handle_grasps, side_grasps
from services.motion_planner.initial_path import SeedOptions, initial_trajectory
from services.motion_planner.placements import placement_candidates
from services.motion_planner.sco import ScoOptions, ScoResult, ScoStatus, optimize
from services.motion_planner.seed import ARM_MOUNT_X
from services.motion_planner.timing import TimedPath, TimingLimits, time_parameterize
from services.motion_planner.vkc import Vkc, build_vkc

__all__ = ["MotionPlanner", "PlanFailure", "PlanOutcome", "PlannerOptions"]

log = logging.getLogger("smmp.motion_planner")

DOOR_TARGETS = {"open": "open", "open_pose": "open", "closed": "closed", "closed_pose": "closed"}


class PlanFailure(Exception):
    """No plan: ``kind`` (the bus's :data:`schemas.PlanFailureKind`) says which failure, and
    ``reason`` says why in words."""

    def __init__(self, kind: PlanFailureKind, reason: str) -> None:
        super().__init__(f"{kind}: {reason}")
        self.kind, self.reason = kind, reason


@dataclass(frozen=True)
class PlannerOptions:
    """The motion planner's settings: the SCO's and the collision model's, Table I's base speeds
    (m/s), candidates per plan, the seed path's sampling, the door's step (rad per waypoint), the
    retreat before transit (m), the dense check's step (m or rad) and the trajectory's sample
    period (s)."""

    sco: ScoOptions = field(default_factory=ScoOptions)
    collision: CollisionOptions = field(default_factory=CollisionOptions)
    pick_speed: float = TABLE_I.linear_pick  # m/s
    place_speed: float = TABLE_I.linear_place  # m/s
    max_candidates: int = 5
    initial_path: SeedOptions = field(default_factory=SeedOptions)
    door_step: float = 0.06  # rad of door per waypoint
    retreat: float = 0.08  # m the gripper backs off before transit
    # m, summed over the seed's waypoints: seeds deeper in collision than this are tried
    # last (measured over 200 plans: every seed past 3.9 m failed, costing 2-5 s each)
    defer_violation: float = 3.5
    dense_step: float = 0.015  # m or rad between densely checked configurations
    dt: float = 0.05  # s between trajectory samples (the MPC's period)


@dataclass(frozen=True)
class _Job:
    """What one plan is for, as the trajectory will say it."""

    action: str
    name: str
    link: str
    target: str | None
    speed: float  # m/s, the base's limit for the action (Table I)
    deadline: float | None  # time.monotonic() by which to give up


@dataclass
class PlanOutcome:
    """A plan and what made it: the timed trajectory (message and arrays), the SCO's waypoints and
    result, the chain and collision model it was planned on, the candidates tried and the wall
    time (s)."""

    trajectory: Trajectory
    timed: TimedPath
    waypoints: np.ndarray
    vkc: Vkc
    collisions: CollisionModel
    sco: ScoResult
    attempts: int
    planning_time: float


@dataclass
class _Snapshot:
    x0: np.ndarray
    poses: dict[str, pin.SE3]
    joints: dict[str, dict[str, float]]
    holding: str | None


def _snapshot(world: GroundTruth) -> _Snapshot:
    poses = {o.name: pose_to_se3(o.pose.position, o.pose.orientation) for o in world.objects}
    joints = {o.name: dict(o.joints) for o in world.objects}
    x0 = np.concatenate([world.robot.base, world.robot.arm])
    return _Snapshot(x0, poses, joints, world.robot.holding)


class MotionPlanner:
    """Whole-body plans on the VKC for ``pick`` and ``place`` (Sec. II-B): candidates of goal
    configurations, SCO from an initial path, time parameterization, dense collision check."""

    def __init__(
        self, scene: Scene, robot: RobotModel | None = None, options: PlannerOptions | None = None
    ) -> None:
        self.scene = scene
        self.robot = robot or load_robot(scene.robot.urdf, scene.robot.spheres)
        self.options = options or PlannerOptions()

    # --- the world as obstacles ----------------------------------------------------------
    def _shapes(self, snap: _Snapshot, skip: dict[str, set[str] | None]) -> list[CollisionShape]:
        """Scene shapes; ``skip`` maps an object to the links to leave out (None: all)."""
        out = self.scene.static_shapes()
        for name, obj in self.scene.objects.items():
            if name not in snap.poses:
                raise PlanFailure("invalid_request", f"the world snapshot lacks {name!r}")
            links = skip.get(name, set())
            if links is None:
                continue
            out += [
                s for s in obj.shapes(snap.poses[name], snap.joints[name]) if s.link not in links
            ]
        return out

    # --- entry point ---------------------------------------------------------------------
    def plan(
        self,
        action: str,
        name: str,
        target: str | None,
        world: GroundTruth,
        deadline: float | None = None,
        rng_seed: int = 0,
    ) -> PlanOutcome:
        """Plan ``action`` (``pick`` or ``place``) of object ``name`` (to ``target`` for a place: a
        support, a container, or ``open``/``closed`` for an articulated object) from the tracked
        ``world``.

        ``deadline`` is a ``time.monotonic()`` by which to give up; ``rng_seed`` fixes the random
        candidate order. Returns the :class:`PlanOutcome` of the first candidate whose trajectory
        passes the dense check; raises :class:`PlanFailure` with its kind (unknown object,
        invalid request, infeasible, timed out) otherwise."""
        start = time.monotonic()
        if name not in self.scene.objects:
            raise PlanFailure(
                "unknown_object",
                f"unknown object {name!r}; the scene has {sorted(self.scene.objects)}",
            )
        snap = _snapshot(world)
        obj = self.scene.objects[name]
        rng = np.random.default_rng(rng_seed)
        if action == "pick":
            outcome = self._pick(name, snap, deadline, rng)
        elif action == "place" and obj.articulated is not None:
            outcome = self._place_door(name, target, snap, deadline)
        elif action == "place":
            outcome = self._place_rigid(name, target, snap, deadline, rng)
        else:
            raise PlanFailure("invalid_request", f"unknown action {action!r}")
        outcome.planning_time = time.monotonic() - start
        return outcome

    # --- pick ----------------------------------------------------------------------------
    def _pick(
        self, name: str, snap: _Snapshot, deadline: float | None, rng: np.random.Generator
    ) -> PlanOutcome:
        if snap.holding is not None:
            raise PlanFailure("invalid_request", f"the gripper already holds {snap.holding}")
        obj = self.scene.objects[name]
        if obj.articulated is not None:
            link = obj.articulated.handle
            link_pose = obj.link_pose(link, snap.poses[name], snap.joints[name])
            grasps = handle_grasps()
        elif obj.movable is not None:
            link, link_pose, grasps = name, snap.poses[name], side_grasps()
        else:
            raise PlanFailure("invalid_request", f"{name} is furniture; it cannot be picked")
        vkc = build_vkc(self.robot)
        shapes = self._shapes(snap, {})
        # the gripper keeps its margin from the link it picks too: the grasps leave 2 cm
        # between the fingers and a can, 5 cm around a handle
        collisions = CollisionModel(vkc, shapes, self.options.collision)
        arm_base = self._arm_base(snap.x0)
        toward = link_pose.translation[:2] - arm_base[:2]
        toward /= max(np.linalg.norm(toward), 1e-9)
        into = self._container_inward(name, link_pose.translation, snap)

        def score(g: pin.SE3) -> float:
            approach = (link_pose * g).rotation[:2, 2]
            if into is not None:  # in a cabinet, come in through its opening
                return -float(approach @ into) * 10 - float(approach @ toward)
            return -float(approach @ toward)

        goals = []
        for grasp in sorted(grasps, key=score)[: self.options.max_candidates]:
            tcp_goal = link_pose * grasp
            pre = tcp_goal * pin.SE3(np.eye(3), np.array([0, 0, -APPROACH_DISTANCE]))
            goals.append(
                GoalSet(
                    [FrameGoal(vkc.tcp_frame, tcp_goal)],
                    [FrameGoal(vkc.tcp_frame, pre)],
                    pre_index=4,
                )
            )
        job = _Job("pick", name, link, None, self.options.pick_speed, deadline)
        return self._solve(job, vkc, collisions, goals, snap, rng, retreat=True)

    def _container_inward(self, name: str, point: np.ndarray, snap: _Snapshot) -> np.ndarray | None:
        """The horizontal direction into the container ``point`` is in (its -x), if any."""
        for other, obj in self.scene.objects.items():
            if other == name or obj.container is None:
                continue
            local = snap.poses[other].actInv(point)
            if np.all(local >= obj.container.min) and np.all(local <= obj.container.max):
                inward = -snap.poses[other].rotation[:2, 0]
                return inward / np.linalg.norm(inward)
        return None

    # --- place of a rigid object ---------------------------------------------------------
    def _place_rigid(
        self,
        name: str,
        target: str | None,
        snap: _Snapshot,
        deadline: float | None,
        rng: np.random.Generator,
    ) -> PlanOutcome:
        obj = self.scene.objects[name]
        if snap.holding != f"{name}/{name}":
            raise PlanFailure(
                "invalid_request", f"the gripper holds {snap.holding or 'nothing'}, not {name}"
            )
        if target is None or target not in self.scene.objects:
            raise PlanFailure("unknown_object", f"unknown place target {target!r}")
        dest = self.scene.objects[target]
        if dest.support is None and dest.container is None:
            raise PlanFailure("invalid_request", f"{target} is neither a support nor a container")
        tcp0 = self.robot.tcp_pose(snap.x0)
        grasp = tcp0.actInv(snap.poses[name])
        vkc = build_vkc(self.robot, obj, grasp)
        shapes = self._shapes(snap, {name: None})
        collisions = CollisionModel(vkc, shapes, self.options.collision)
        arm_base = self._arm_base(snap.x0)
        occupied = [snap.poses[o].translation for o in self.scene.movables if o != name]
        assert obj.movable is not None
        spots = placement_candidates(
            dest,
            snap.poses[target],
            obj.movable.half_height,
            obj.movable.radius,
            arm_base,
            occupied,
        )
        if not spots:
            raise PlanFailure("infeasible", f"no free placement on {target}")
        goals = []
        for spot in spots[: self.options.max_candidates]:
            above = pin.SE3(spot.rotation, spot.translation + np.array([0, 0, 0.06]))
            goals.append(
                GoalSet(
                    [FrameGoal(vkc.object_frame, spot, "upright")],
                    [FrameGoal(vkc.object_frame, above, "upright")],
                    pre_index=4,
                )
            )
        job = _Job("place", name, name, target, self.options.place_speed, deadline)
        return self._solve(job, vkc, collisions, goals, snap, rng, retreat=True, lift=0.04)

    # --- place of an articulated object (open / close) -----------------------------------
    def _place_door(
        self, name: str, target: str | None, snap: _Snapshot, deadline: float | None
    ) -> PlanOutcome:
        obj = self.scene.objects[name]
        spec = obj.articulated
        assert spec is not None
        if snap.holding != f"{name}/{spec.handle}":
            raise PlanFailure(
                "invalid_request",
                f"the gripper holds {snap.holding or 'nothing'}, not {name}'s handle",
            )
        if target not in DOOR_TARGETS:
            raise PlanFailure(
                "invalid_request", f"place {name} needs 'open' or 'closed', not {target!r}"
            )
        value = spec.open if DOOR_TARGETS[target] == "open" else spec.closed
        handle = obj.link_pose(spec.handle, snap.poses[name], snap.joints[name])
        grasp = self.robot.tcp_pose(snap.x0).actInv(handle)
        vkc = build_vkc(self.robot, obj, grasp, snap.poses[name])
        door_links = {f.name for f in obj.model.frames if f.parentJoint != 0}
        shapes = self._shapes(snap, {name: door_links})
        collisions = CollisionModel(vkc, shapes, self.options.collision)
        q0 = snap.joints[name][spec.joint]
        x0 = np.append(snap.x0, q0)
        closure = FrameGoal(vkc.object_frame, vkc.closure_target)
        goal = GoalSet([JointGoal(vkc.nq - 1, value)], [], closure=closure)
        n = int(np.clip(np.ceil(abs(value - q0) / self.options.door_step), 8, 40))
        active = np.ones(vkc.nq, bool)
        active[-1] = False
        rows, x = [x0], x0.copy()
        ik = IkOptions(
            max_iterations=100,
            damping=1e-4,
            position_tolerance=1e-4,
            rotation_tolerance=1e-3,
            posture_weight=0.0,
        )
        for q in np.linspace(q0, value, n + 1)[1:]:
            guess = x.copy()
            guess[-1] = q
            res = solve_ik(
                vkc.model, vkc.data, vkc.object_frame, vkc.closure_target, guess, ik, active
            )
            if not res.success:
                raise PlanFailure(
                    "infeasible", f"the arm cannot follow {name}'s handle to {q:.2f} rad"
                )
            x = res.q
            rows.append(x)
        seed = np.array(rows)
        job = _Job(
            "place", name, spec.handle, DOOR_TARGETS[target], self.options.place_speed, deadline
        )
        return self._optimize_and_time(job, vkc, collisions, goal, seed, attempt=1)

    # --- shared --------------------------------------------------------------------------
    def _arm_base(self, x: np.ndarray) -> np.ndarray:
        c, s = np.cos(x[2]), np.sin(x[2])
        return np.array([x[0] + ARM_MOUNT_X * c, x[1] + ARM_MOUNT_X * s, 0.0])

    def _retreat_key(self, vkc: Vkc, x0: np.ndarray, lift: float) -> np.ndarray | None:
        tcp = vkc.frame_pose(x0, vkc.tcp_frame)
        back = tcp * pin.SE3(np.eye(3), np.array([0, 0, -self.options.retreat]))
        back.translation[2] += lift
        active = np.ones(vkc.nq, bool)
        active[:3] = False
        res = solve_ik(
            vkc.model,
            vkc.data,
            vkc.tcp_frame,
            back,
            x0,
            IkOptions(max_iterations=80, damping=1e-4),
            active,
        )
        return res.q if res.success else None

    def _solve(
        self,
        job: _Job,
        vkc: Vkc,
        collisions: CollisionModel,
        goals: list[GoalSet],
        snap: _Snapshot,
        rng: np.random.Generator,
        retreat: bool,
        lift: float = 0.0,
    ) -> PlanOutcome:
        x0 = snap.x0
        keys0 = [x0]
        counts0: list[int] = []
        if retreat:
            back = self._retreat_key(vkc, x0, lift)
            if back is not None and collisions.clearance(back)[0] > -0.005:
                keys0.append(back)
                counts0.append(3)
        failures: list[str] = []

        def candidates() -> Iterator[tuple[int, GoalSet, np.ndarray]]:
            """Goal candidates with their seeds, best first; seeds deep in collision last,
            shallowest first."""
            deferred = []
            bounds = (self.scene.bounds_min, self.scene.bounds_max)
            for attempt, goal in enumerate(goals, start=1):
                final = goal.final[0]
                assert isinstance(final, FrameGoal)
                approach = (
                    final.target.rotation[:, 2]
                    if job.action == "pick"
                    else (final.target.translation - self._arm_base(keys0[-1]))
                )
                seeded = initial_trajectory(
                    vkc,
                    collisions,
                    goal,
                    keys0,
                    counts0,
                    approach,
                    bounds,
                    self.options.initial_path,
                    rng,
                )
                if seeded is None:
                    failures.append(f"candidate {attempt}: no collision-free IK of the goal")
                elif seeded.violation > self.options.defer_violation:
                    deferred.append((seeded.violation, attempt, goal, seeded.waypoints))
                else:
                    yield attempt, goal, seeded.waypoints
            for _violation, attempt, goal, seed in sorted(deferred, key=lambda d: d[0]):
                yield attempt, goal, seed

        for attempt, goal, seed in candidates():
            if job.deadline is not None and time.monotonic() > job.deadline:
                raise PlanFailure("timed_out", "the planning budget ran out")
            try:
                return self._optimize_and_time(job, vkc, collisions, goal, seed, attempt)
            except PlanFailure as failure:
                if failure.kind == "timed_out":
                    raise
                failures.append(f"candidate {attempt}: {failure.reason}")
        raise PlanFailure("infeasible", "; ".join(failures) or "no goal candidate")

    def _optimize_and_time(
        self,
        job: _Job,
        vkc: Vkc,
        collisions: CollisionModel,
        goal: GoalSet,
        seed: np.ndarray,
        attempt: int,
    ) -> PlanOutcome:
        X = seed
        sco = self.options.sco
        for _refine in range(3):
            result = optimize(vkc, collisions, goal, X, sco, job.deadline)
            if result.status is ScoStatus.timed_out:
                raise PlanFailure("timed_out", "the planning budget ran out while optimizing")
            if not result.success:
                raise PlanFailure("infeasible", f"trajectory optimization: {result.describe()}")
            # the spline through the waypoints, and PCHIP: the faster of those that pass the
            # dense check (toppra can crawl along a spline that bends sharply)
            limits = TimingLimits(base_speed=job.speed)
            steps = np.abs(np.diff(result.X, axis=0)).sum(axis=0)
            bound = float(np.max(steps / limits.velocity(result.X.shape[1])))
            bad, timed = "not checked", None
            for tight in (False, True):
                candidate = time_parameterize(
                    result.X,
                    limits,
                    self.options.dt,
                    bounds=(vkc.lower, vkc.upper),
                    shape_preserving=tight,
                )
                problem = first_contact(collisions, candidate.positions, self.options.dense_step)
                if problem is not None:
                    bad = problem
                    continue
                if timed is None or candidate.duration < timed.duration:
                    timed = candidate
                if timed.duration < 3.0 * bound + 3.0:
                    break
            if timed is not None:
                bad = None
            if bad is None:
                traj = self._trajectory(job, vkc, timed)
                return PlanOutcome(traj, timed, result.X, vkc, collisions, result, attempt, 0.0)
            log.info("dense check: %s; re-optimizing with denser continuous checks", bad)
            # the continuous path grazes something between the optimizer's samples: sample
            # segments twice as densely and go on from this solution
            X = result.X
            sco = replace(sco, sweep_step=sco.sweep_step / 2, max_interior=2 * sco.max_interior)
        raise PlanFailure("infeasible", f"the timed path stays in collision: {bad}")

    def _trajectory(self, job: _Job, vkc: Vkc, timed: TimedPath) -> Trajectory:
        names = list(BASE_JOINTS + ARM_JOINTS)
        if vkc.nq > ROBOT_DOF:
            names.append(f"{job.name}/{vkc.object_joint}")
        return Trajectory(
            joint_names=names,
            times=timed.times.tolist(),
            positions=timed.positions.tolist(),
            velocities=timed.velocities.tolist(),
            accelerations=timed.accelerations.tolist(),
            action=job.action,
            object=job.name,
            link=job.link,
            target=job.target,
            articulated=vkc.nq > ROBOT_DOF,
            base_speed_limit=job.speed,
        )
