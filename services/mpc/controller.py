"""The MPC's tick: track the reference at 20 Hz, avoid pedestrians and walls, stay safe.

- ``pick`` and the place of a rigid object: the whole-body OCP (base and arm jointly);
- the place of an articulated object (Alg. 1): the base OCP leads (with the attachment term
  of Eq. 9), and the arm follows by IK of the planned TCP along the object's trajectory at
  the predicted base pose, warm-started from the current arm, differenced into velocities.

A failed solve falls back to the shifted previous plan while that plan stays clear of the
pedestrians; otherwise, and whenever the tracked state is older than ``stale_after``, the
robot brakes to zero within its acceleration limits. Every command is clipped to the
velocity limits and to one tick's acceleration from the last.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin

from schemas import TrackedState, Trajectory
from services.core.ik import IkOptions, solve_ik
from services.core.robot_model import BASE_DOF, ROBOT_DOF, RobotModel
from services.core.scene import Scene
from services.core.se3 import pose_to_se3
from services.mpc.kinematics import sphere_function
from services.mpc.ocp import Ocp
from services.mpc.options import MpcOptions
from services.mpc.references import (
    Reference,
    furniture_boxes,
    furniture_weights,
    pedestrian_params,
    wall_planes,
)
from services.mpc.solver import HorizonSolver, SolveResult

__all__ = ["Controller", "PlanReplay", "TickOutput"]

SETTLE_TIME = 15.0  # s after the reference ends to reach the goal before giving up
GOAL_POSITION = 0.008  # m of TCP error at which an action is done
GOAL_ANGLE = np.radians(1.5)
LAG_DISTANCE = 0.25  # m: a robot this far behind its reference slows the reference down
ATTACH_BAND = 0.05  # m: Eq. 9 keeps the base within this of its planned distance to the handle


@dataclass
class TickOutput:
    """One tick's answer: the base command [vx, vy, wz] (m/s, rad/s, base frame) and the arm's joint
    velocities (rad/s), the mode, and what the node publishes about it (the solve, the nearest
    pedestrian distance (m), progress in [0, 1], the tracking error, whether the action ended and
    how, and the predicted states)."""

    base: np.ndarray
    arm: np.ndarray
    mode: str  # track, hold, brake, safe_stop
    solve: SolveResult | None = None
    fallback: bool = False
    min_distance: float | None = None
    progress: float | None = None
    tracking_error: float = 0.0
    done: bool = False
    success: bool = False
    reason: str | None = None
    position_error: float | None = None
    orientation_error: float | None = None
    prediction: np.ndarray | None = None


@dataclass
class PlanReplay:
    """The commands for ticks whose solve is late: the last plan's next inputs, one per tick,
    within the velocity limits and one tick's acceleration of the last command; braking once
    the plan runs out, or at once without one."""

    inputs: np.ndarray | None  # (n, 9) the plan's inputs from the tick it was solved for
    last: np.ndarray  # the last command sent (9)
    limits: np.ndarray  # velocity limits (9)
    step: np.ndarray  # the largest change per tick (9): acceleration x dt

    def next(self) -> TickOutput:
        """The next late tick's command."""
        if self.inputs is not None and len(self.inputs) > 1:
            self.inputs = self.inputs[1:]
            u, mode = np.clip(self.inputs[0], -self.limits, self.limits), "track"
        else:
            self.inputs = None
            u, mode = np.zeros(ROBOT_DOF), "brake"
        u = np.clip(u, self.last - self.step, self.last + self.step)
        self.last = u
        return TickOutput(u[:3].copy(), u[3:].copy(), mode, fallback=mode == "track")


@dataclass
class _Action:
    action_id: str
    reference: Reference
    articulated: bool
    linear: float
    t_ref: float = 0.0
    final_tcp: pin.SE3 | None = None
    ended: float | None = None
    extra: dict = field(default_factory=dict)


class Controller:
    """The MPC of Sec. III: tracks a motion planner's trajectory at 20 Hz, whole-body for a pick or
    a rigid place, the base leading and the arm following by IK for an articulated place (Alg.
    1)."""

    def __init__(
        self,
        robot: RobotModel,
        scene: Scene,
        options: MpcOptions | None = None,
        method: str = "rti",
    ) -> None:
        self.robot, self.scene = robot, scene
        self.opts = options or MpcOptions()
        self.whole = HorizonSolver(Ocp(robot, self.opts), method)
        self.base = HorizonSolver(Ocp(robot, self.opts, base_only=True), method)
        self.action: _Action | None = None
        self.last_command = np.zeros(ROBOT_DOF)
        self.last_plan: SolveResult | None = None
        self.last_plan_solver: HorizonSolver | None = None
        self._spheres = sphere_function(robot).map(self.opts.steps + 1)

    # --- actions -------------------------------------------------------------------------
    def start(self, action_id: str, trajectory: Trajectory) -> None:
        """Track ``trajectory`` as action ``action_id``, at Table I's base speed for its action (or
        the trajectory's own, if lower)."""
        ref = Reference(trajectory)
        linear = min(
            trajectory.base_speed_limit,
            self.opts.linear_pick if trajectory.action == "pick" else self.opts.linear_place,
        )
        act = _Action(action_id, ref, trajectory.articulated, linear)
        act.final_tcp = self.robot.tcp_pose(ref.positions[-1, :9])
        self.action = act
        solver = self.base if act.articulated else self.whole
        solver.reset()  # a new reference: the first solve iterates to convergence
        if act.articulated:
            solver.set_limits(
                self.opts.limits(linear)[:3], self.robot.lower[:3], self.robot.upper[:3]
            )
        else:
            solver.set_limits(self.opts.limits(linear), self.robot.lower, self.robot.upper)

    def cancel(self) -> None:
        """Stop tracking; the robot brakes on the next ticks."""
        self.action = None

    def commanded(self, u: np.ndarray) -> None:
        """The command the robot was last given, when it was not this controller's own answer
        (a late tick's replay): the next solve's smoothness and acceleration count from it."""
        self.last_command = np.asarray(u, dtype=float).copy()

    # --- the tick ------------------------------------------------------------------------
    def _brake(self, mode: str) -> TickOutput:
        """Towards zero at the acceleration limits (a stop within one tick would be a jolt)."""
        v = self._within_acceleration(np.zeros(ROBOT_DOF))
        self.last_command = v
        return TickOutput(v[:3].copy(), v[3:].copy(), mode)

    def _within_acceleration(self, u: np.ndarray) -> np.ndarray:
        """``u`` moved at most one tick's acceleration away from the last command.

        The OCP's smoothness cost (Q_du of Eq. 4) keeps its plans within these bounds; what
        the clip catches is the rest: a cold start, a fallback, braking, and Alg. 1's arm,
        whose IK near a stretched elbow can ask for a reversal at full speed in one tick."""
        step = self.opts.acceleration_limits() * self.opts.dt
        return np.clip(u, self.last_command - step, self.last_command + step)

    def tick(self, state: TrackedState | None, now: float) -> TickOutput:
        """The command for the tick at simulation time ``now`` (s) from the tracked ``state``.

        A missing, stale (older than ``stale_after``) or future state brakes to a safe stop; no
        action holds (or brakes to a stand). Otherwise one solve of the horizon: the whole-body
        OCP, or Alg. 1 for an articulated place; the reference advances by one period (more
        slowly while the robot lags it or the arm cannot keep up). The command is clipped to the
        velocity limits and to one tick's acceleration of the last; the output says when the
        action ended, and whether at its goal (8 mm, 1.5 deg)."""
        o = self.opts
        # a state from the future (beyond a tick's slack) is from another clock: stale too
        if state is None or not -o.dt <= now - state.stamp <= o.stale_after or state.robot_stale:
            return self._brake("safe_stop")
        if self.action is None:
            if np.any(self.last_command):  # an action ended or was cancelled while moving
                return self._brake("brake")
            return TickOutput(np.zeros(3), np.zeros(6), "hold")
        act = self.action
        z = np.concatenate([state.robot.base, state.robot.arm])
        times = act.t_ref + o.dt * np.arange(o.steps + 1)
        z_ref = act.reference.at(times)
        lag = float(np.linalg.norm(z[:2] - z_ref[0, :2]))
        out = (
            self._solve_articulated(state, z, z_ref, times)
            if act.articulated
            else self._solve_whole(state, z, z_ref, times)
        )
        # the reference advances with time: more slowly while the robot is far behind it,
        # or while the arm cannot keep up with it (a lagging grip would slip off a handle)
        rate = 0.3 if lag > LAG_DISTANCE else 1.0
        act.t_ref += o.dt * min(rate, act.extra.pop("arm_headroom", 1.0))
        out.tracking_error = float(np.linalg.norm(z - z_ref[0, :ROBOT_DOF]))
        out.progress = min(1.0, act.t_ref / max(act.reference.duration, 1e-9))
        self._check_end(out, z, now)
        u = self._within_acceleration(np.concatenate([out.base, out.arm]))
        out.base, out.arm = u[:3], u[3:]
        self.last_command = u
        return out

    def _parameters(
        self,
        state: TrackedState,
        z: np.ndarray,
        z_ref: np.ndarray,
        times: np.ndarray,
        nz: int,
        attachment: np.ndarray | None,
        moving_box: np.ndarray | None = None,
    ) -> np.ndarray:
        o = self.opts
        peds = pedestrian_params(state.pedestrians, z, times - times[0], o.max_pedestrians)
        walls = wall_planes(self.scene, z, o.max_walls)
        poses = {t.name: pose_to_se3(t.pose.position, t.pose.orientation) for t in state.objects}
        joints = {t.name: t.joints for t in state.objects}
        held = state.robot.holding.split("/", 1)[0] if state.robot.holding else None
        furniture = furniture_boxes(
            self.scene, z, poses, joints, {held} if held else set(), o.max_furniture
        )
        base_spheres = [sp for sp in self.robot.spheres if sp.link == "base_link"]
        weights = furniture_weights(furniture, z_ref[:, :3], base_spheres)
        if moving_box is not None:  # the last slot follows the held door, stage by stage
            door_w = np.array(
                [
                    furniture_weights(moving_box[k : k + 1], z_ref[k : k + 1, :3], base_spheres)[
                        0, 0
                    ]
                    for k in range(len(times))
                ]
            )
        rows = []
        for k in range(len(times)):
            ref = z_ref[k, :nz].copy()
            boxes = np.column_stack([furniture, np.sqrt(weights[k])])
            if moving_box is not None:
                boxes[-1] = [*moving_box[k], np.sqrt(door_w[k])]
            row = [ref, peds[k].ravel(), walls.ravel(), boxes.ravel()]
            if attachment is not None:
                row.append(attachment[k])
            rows.append(np.concatenate(row))
        return np.concatenate(rows)

    def _min_distance(
        self, states: np.ndarray, state: TrackedState, times: np.ndarray, base_only: bool
    ) -> float | None:
        if not state.pedestrians:
            return None
        peds = pedestrian_params(
            state.pedestrians, states[0], times - times[0], self.opts.max_pedestrians
        )
        if base_only:
            centres = []
            for s in self.robot.spheres:
                if s.link != "base_link":
                    continue
                c, sn = np.cos(states[:, 2]), np.sin(states[:, 2])
                centres.append(
                    np.stack(
                        [
                            states[:, 0] + c * s.center[0] - sn * s.center[1],
                            states[:, 1] + sn * s.center[0] + c * s.center[1],
                        ],
                        axis=1,
                    )
                )
            xy = np.stack(centres, axis=2)  # (T, 2, n)
            radii = np.array([s.radius for s in self.robot.spheres if s.link == "base_link"])
        else:
            pts = np.array(self._spheres(states[:, :ROBOT_DOF].T))  # (3, T*n)
            n = len(self.robot.spheres)
            xy = pts[:2].reshape(2, len(times), n).transpose(1, 0, 2)
            radii = self.robot.sphere_radii
        best = np.inf
        for j in range(peds.shape[1]):
            if peds[0, j, 0] >= 1e2:
                continue
            d = np.linalg.norm(xy - peds[:, j, :2, None], axis=1) - radii - peds[:, j, 2:3]
            best = min(best, float(d.min()))
        return None if not np.isfinite(best) else best

    def replay(self) -> PlanReplay:
        """What to command while a solve is late, as a copy: replaying it never touches this
        controller, so it may run while a tick is being solved on another thread."""
        prev, act = self.last_plan, self.action
        inputs = None
        if act is not None and prev is not None and prev.ok and len(prev.inputs) > 1:
            inputs = np.zeros((len(prev.inputs), ROBOT_DOF))  # lead-follower: the arm holds still
            inputs[:, : prev.inputs.shape[1]] = prev.inputs
        linear = act.linear if act is not None else self.opts.linear_place
        return PlanReplay(
            inputs,
            self.last_command.copy(),
            self.opts.limits(linear),
            self.opts.acceleration_limits() * self.opts.dt,
        )

    def _fallback(self, solver: HorizonSolver, out: TickOutput) -> np.ndarray | None:
        """The next input of the previous plan, shifted, while that plan is clear."""
        prev = self.last_plan if self.last_plan_solver is solver else None
        if (
            prev is not None
            and prev.ok
            and len(prev.inputs) > 1
            and (out.min_distance is None or out.min_distance > 0.0)
        ):
            u = prev.inputs[1]
            prev.inputs = prev.inputs[1:]
            out.fallback = True
            return u
        return None

    def _input_now(
        self, solver: HorizonSolver, res: SolveResult, out: TickOutput
    ) -> np.ndarray | None:
        """The solve's first input; after a failed (or non-finite) solve the previous plan's
        next one (None: brake)."""
        if res.ok and np.all(np.isfinite(res.u0)):
            self.last_plan, self.last_plan_solver = res, solver
            return res.u0
        return self._fallback(solver, out)

    def _solve_whole(self, state, z, z_ref, times) -> TickOutput:
        xi0 = np.concatenate([z, self.last_command])
        P = self._parameters(state, z, z_ref, times, ROBOT_DOF, None)
        res = self.whole.solve(xi0, P)
        out = TickOutput(np.zeros(3), np.zeros(6), "track", solve=res)
        out.min_distance = self._min_distance(res.states, state, times, base_only=False)
        u = self._input_now(self.whole, res, out)
        if u is None:
            return self._brake("brake")
        u = np.clip(u, -self.opts.limits(self.action.linear), self.opts.limits(self.action.linear))
        out.base, out.arm = u[:3], u[3:]
        out.prediction = res.states
        return out

    @functools.cache  # noqa: B019 - one controller per process, a handful of doors
    def _door_box(self, name: str) -> tuple[str, pin.SE3, np.ndarray]:
        """The door link of articulated ``name``, its box in that link, the box's half sizes."""
        obj = self.scene.objects[name]
        assert obj.articulated is not None
        hinge = obj.model.getJointId(obj.articulated.joint)
        door = next(
            f.name
            for f in obj.model.frames
            if f.parentJoint == hinge and f.type == pin.FrameType.BODY
        )
        shape = next(
            g for g in obj.geom.geometryObjects if obj.model.frames[g.parentFrame].name == door
        )
        in_link = obj.model.frames[shape.parentFrame].placement.inverse() * shape.placement
        return door, in_link, np.array(shape.geometry.halfSide)

    def _door_boxes(self, state: TrackedState, z_ref: np.ndarray) -> np.ndarray | None:
        """Per stage, the held door's footprint at its planned angle: it sweeps towards the
        robot, and a base that leaves its plan must not walk into it."""
        act = self.action
        assert act is not None
        name = act.reference.trajectory.object
        obj = self.scene.objects.get(name)
        track = next((t for t in state.objects if t.name == name), None)
        if obj is None or obj.articulated is None or track is None:
            return None
        pose = pose_to_se3(track.pose.position, track.pose.orientation)
        door, in_link, half = self._door_box(name)
        rows = []
        for q in z_ref[:, ROBOT_DOF]:
            box = obj.link_pose(door, pose, {obj.articulated.joint: float(q)}) * in_link
            yaw = np.arctan2(box.rotation[1, 0], box.rotation[0, 0])
            rows.append([box.translation[0], box.translation[1], yaw, half[0], half[1]])
        return np.array(rows)

    def _solve_articulated(self, state, z, z_ref, times) -> TickOutput:
        o = self.opts
        tcp_xy = np.array([self.robot.tcp_pose(x).translation[:2] for x in z_ref[:, :ROBOT_DOF]])
        d_ref = np.linalg.norm(z_ref[:, :2] - tcp_xy, axis=1)
        attachment = np.column_stack([tcp_xy, d_ref - ATTACH_BAND, d_ref + ATTACH_BAND])
        xi0 = np.concatenate([z[:3], self.last_command[:3]])
        P = self._parameters(
            state, z, z_ref, times, 3, attachment, moving_box=self._door_boxes(state, z_ref)
        )
        res = self.base.solve(xi0, P)
        out = TickOutput(np.zeros(3), np.zeros(6), "track", solve=res)
        out.min_distance = self._min_distance(res.states, state, times, base_only=True)
        u = self._input_now(self.base, res, out)
        if u is None:
            return self._brake("brake")
        lim = o.limits(self.action.linear)
        u_base = np.clip(u[:3], -lim[:3], lim[:3])
        # Alg. 1: the arm follows by IK at the predicted base pose, along the planned TCP
        base_next = res.states[1, :3] if res.ok else z[:3]
        target = self.robot.tcp_pose(z_ref[1, :ROBOT_DOF])
        # seeded at the planned arm posture the IK stays on the plan's branch, however the
        # base moved (a warm start from the current arm can drift across branches)
        q0 = np.concatenate([base_next, z_ref[1, BASE_DOF:ROBOT_DOF]])
        active = np.array([0, 0, 0, 1, 1, 1, 1, 1, 1], bool)
        ik = solve_ik(
            self.robot.model,
            self.robot.data,
            self.robot.tcp_frame,
            target,
            q0,
            IkOptions(max_iterations=30, damping=1e-4),
            active,
        )
        arm_rate = (ik.q[3:] - np.asarray(state.robot.arm)) / o.dt
        excess = float(np.max(np.abs(arm_rate) / lim[3:]))
        self.action.extra["arm_headroom"] = 1.0 if excess <= 1.0 else 1.0 / excess
        out.base, out.arm = u_base, np.clip(arm_rate, -lim[3:], lim[3:])
        pred = np.tile(np.concatenate([z[:3], state.robot.arm]), (len(res.states), 1))
        pred[:, :3] = res.states
        out.prediction = pred
        return out

    def _check_end(self, out: TickOutput, z: np.ndarray, now: float) -> None:
        act = self.action
        assert act is not None and act.final_tcp is not None
        if act.t_ref < act.reference.duration:
            return
        act.ended = act.ended if act.ended is not None else now
        tcp = self.robot.tcp_pose(z)
        err = float(np.linalg.norm(tcp.translation - act.final_tcp.translation))
        ang = float(np.linalg.norm(pin.log3(act.final_tcp.rotation.T @ tcp.rotation)))
        out.position_error, out.orientation_error = err, ang
        if err < GOAL_POSITION and ang < GOAL_ANGLE:
            out.done, out.success = True, True
            out.reason = f"reached the goal: {err * 1000:.1f} mm, {np.degrees(ang):.2f} deg"
            self.action = None
        elif now - act.ended > SETTLE_TIME:
            out.done, out.success = True, False
            out.reason = (
                f"did not reach the goal within {SETTLE_TIME:.0f} s of the reference's "
                f"end: {err * 1000:.1f} mm, {np.degrees(ang):.2f} deg"
            )
            self.action = None
