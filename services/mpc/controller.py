"""The MPC's tick: track the reference at 20 Hz, avoid pedestrians and walls, stay safe.

- ``pick`` and the place of a rigid object: the whole-body OCP (base and arm jointly);
- the place of an articulated object (Alg. 1): the base OCP leads (with the attachment term
  of Eq. 9), and the arm follows by IK of the planned TCP at the predicted base pose
  (``follower.py``), differenced into velocities.

The OCP's terms, one per equation, are in ``terms/``; this module turns a tracked state into
their stage parameters, runs the solve, and keeps the command safe.

A failed solve falls back to the shifted previous plan while that plan stays clear of the
pedestrians; otherwise, and whenever the tracked state is older than ``stale_after``, the
robot brakes to zero within its acceleration limits. Every command is clipped to the
velocity limits and to one tick's acceleration from the last, and, with
``MpcOptions.scene_shield``, kept off the walls and the furniture by the shield's dampers
(``scene_shield.py``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from schemas import TrackedState, Trajectory
from services.core.base_motion import integrate_base
from services.core.clearance_grid import ClearanceGrid
from services.core.robot_model import ROBOT_DOF, RobotModel
from services.core.scene import Scene
from services.core.se3 import pose_to_se3
from services.mpc.arm_clearance import MovingShape
from services.mpc.box_clearance import base_box
from services.mpc.delay import predict_tracked
from services.mpc.detour import base_body
from services.mpc.detouring import Detouring
from services.mpc.follower import follow_arm
from services.mpc.kinematics import sphere_function
from services.mpc.ocp import Ocp
from services.mpc.options import MpcOptions
from services.mpc.references import Reference
from services.mpc.scene_shield import SceneShield, room_shapes
from services.mpc.solver import BaseGuide, HorizonSolver, SolveResult
from services.mpc.terms import StageWorld, door_footprints
from services.mpc.tick_output import PlanReplay, TickOutput

__all__ = ["Controller", "PlanReplay", "TickOutput"]

SETTLE_TIME = 15.0  # s after the reference ends to reach the goal before giving up
GOAL_POSITION = 0.008  # m of TCP error at which an action is done
GOAL_ANGLE = np.radians(1.5)
LAG_DISTANCE = 0.25  # m: a robot this far behind its reference slows the reference down
# late ticks in a row that hold a led door's last command before braking: held, the hand moves
# along the arc's tangent (0.6 mm off a 0.45 m arc after 0.15 s at 0.3 m/s)
LED_HOLD_TICKS = 3
WALLS_CELL = 0.05  # m, the walls' clearance grid's


@dataclass
class _Action:
    action_id: str
    reference: Reference
    articulated: bool
    linear: float
    t_ref: float = 0.0
    pace: float = 1.0  # of real time, the reference's at the last solve
    final_tcp: pin.SE3 | None = None
    ended: float | None = None
    detouring: Detouring | None = None  # None: no detours (MpcOptions.detour)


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
        self.base = HorizonSolver(
            Ocp(robot, self.opts, base_only=True),
            method,
            step_fraction=self.opts.base_step_fraction,
        )
        self.action: _Action | None = None
        self.last_command = np.zeros(ROBOT_DOF)
        self._measured_before: TrackedState | None = None  # tick_ahead's last state
        # the last good plan's inputs from this tick on (n, 9): what a failed or late solve
        # replays (while a door is led, its last command, held for LED_HOLD_TICKS)
        self.plan_inputs: np.ndarray | None = None
        self._spheres = sphere_function(robot).map(self.opts.steps + 1)
        self._base_body = base_body(robot)
        self._base_box = base_box(robot)
        # the walls' clearance, where predicted people stop (the walls do not move)
        self._walls = ClearanceGrid.of_scene(scene, {}, {}, WALLS_CELL, roles=("wall",))
        shield = self.opts.scene_shield
        self.shield = SceneShield(robot, shield) if shield is not None else None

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
        if self.opts.detour is not None and not act.articulated:
            o = self.opts
            act.detouring = Detouring(
                self._base_body, self._base_box, o.detour, o.max_pedestrians, o.dt
            )
        act.final_tcp = self.robot.tcp_pose(ref.positions[-1, :ROBOT_DOF])
        self.action = act
        self.plan_inputs = None  # the last action's plan is not this one's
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

    def commanded(self, u: np.ndarray, carried: int = 0) -> None:
        """The command the robot was last given, when it was not this controller's own answer
        (a late tick's replay): the next solve's smoothness and acceleration count from it.
        ``carried``: the late ticks since the last solve whose replay followed its plan
        (``PlanReplay.carried``); the robot moved along the reference through them, so the
        reference advances as through solved ticks (else the next solve pulls it back)."""
        self.last_command = np.asarray(u, dtype=float).copy()
        if self.action is not None and carried > 0:
            self.action.t_ref += self.opts.dt * carried * self.action.pace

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
        world = self._world(state, z, z_ref, times)
        if act.articulated:
            out, arm_headroom = self._solve_articulated(world)
        else:
            out, arm_headroom = self._solve_whole(world), 1.0
        # the reference advances with time: more slowly while the robot is far behind it,
        # or while the arm cannot keep up with it (a lagging grip would slip off a handle)
        rate = 0.3 if lag > LAG_DISTANCE else 1.0
        act.pace = min(rate, arm_headroom)
        act.t_ref += o.dt * act.pace
        out.tracking_error = float(np.linalg.norm(z - z_ref[0, :ROBOT_DOF]))
        out.progress = min(1.0, act.t_ref / max(act.reference.duration, 1e-9))
        self._check_end(out, z, now, world)
        u = self._within_acceleration(np.concatenate([out.base, out.arm]))
        if self.shield is not None:
            u = self._shielded(act, u, z, z_ref[0, :ROBOT_DOF], state, world)
        out.base, out.arm = u[:3], u[3:]
        self.last_command = u
        if act.articulated and out.mode == "track" and not out.fallback:
            # the base's later planned inputs with the arm's rate computed for its first took
            # the hand off the handle's arc: in the stack across hosts, 5 late ticks in a row
            # dropped the door 2 s into its opening (test_mpc). This command moves the hand
            # where the follower meant it to; held, then braked uniformly, it stays on the arc
            # (a fallback does not renew it: failed solves in a row run it out, then brake).
            # Past the reference's end the command is the follower's correction alone, and
            # held it overshoots: there a late tick brakes at once
            held = LED_HOLD_TICKS if act.t_ref < act.reference.duration else 0
            self.plan_inputs = np.tile(u, (held + 1, 1))
        return out

    def tick_ahead(self, state: TrackedState | None, now: float) -> TickOutput:
        """The command for the period after the next, from ``state`` measured at ``now`` (s),
        while the last command drives the next (pipelined lockstep): :meth:`tick` from the
        state that command leaves the robot in (:func:`services.mpc.delay.predict_tracked`)."""
        dt = self.opts.dt
        measured, before = state, self._measured_before
        self._measured_before = measured
        if state is not None:
            lower, upper = self.robot.lower[3:], self.robot.upper[3:]
            state = predict_tracked(state, self.last_command, dt, lower, upper, before)
        return self.tick(state, now + dt)

    def _shielded(
        self,
        act: _Action,
        u: np.ndarray,
        z: np.ndarray,
        z_ref: np.ndarray,
        state: TrackedState,
        world: StageWorld,
    ) -> np.ndarray:
        """``u`` through the scene shield, while a person is near (after the acceleration
        bound: keeping off a wall or a person outranks a smooth stop)."""
        o, shield = self.opts, self.shield
        assert shield is not None
        people = np.array(
            [[*p.position[:2], *p.velocity[:2], p.radius] for p in state.pedestrians if not p.stale]
        ).reshape(-1, 5)
        if not shield.active(z[:2], people):
            return u
        # what is held, the movable the action picks or places, and the object Alg. 1 leads
        # (the arm's dampers hold it off that; the shield's held the arm back from the door
        # it moved, and the hand slipped)
        skip = set(world.held)
        target = self.scene.objects.get(act.reference.trajectory.object)
        if act.articulated or (target is not None and target.movable is not None):
            skip.add(act.reference.trajectory.object)
        shapes = room_shapes(self.scene, world.poses, world.joints, skip)
        return shield.apply(
            u,
            z,
            z_ref,
            shapes,
            o.limits(act.linear),
            o.dt,
            people,
            current=self.last_command,
            ramp=o.acceleration_limits() * o.dt,
        )

    def _world(
        self, state: TrackedState, z: np.ndarray, z_ref: np.ndarray, times: np.ndarray
    ) -> StageWorld:
        """What this solve's stage parameters are computed from."""
        poses = {t.name: pose_to_se3(t.pose.position, t.pose.orientation) for t in state.objects}
        joints = {t.name: t.joints for t in state.objects}
        held = {state.robot.holding.split("/", 1)[0]} if state.robot.holding else set()
        return StageWorld(
            state,
            z,
            z_ref,
            times,
            self.scene,
            self.robot,
            poses,
            joints,
            held,
            pedestrian_slots=self.opts.max_pedestrians,
            walls=self._walls,
        )

    @staticmethod
    def _stage_parameters(solver: HorizonSolver, world: StageWorld) -> np.ndarray:
        """Every term's parameters, stage after stage, as the OCP's layout orders them."""
        rows = np.concatenate([term.values(world) for term in solver.ocp.terms], axis=1)
        return rows.ravel()

    def _min_distance(self, states: np.ndarray, world: StageWorld, base_only: bool) -> float | None:
        if not world.state.pedestrians:
            return None
        people = world.people[:, world.people[0, :, 0] < 1e2]  # the slots in use
        if people.shape[1] == 0:
            return None
        if base_only:
            return float(self._base_body.gaps(states[:, :2], states[:, 2], people).min())
        pts = np.array(self._spheres(states[:, :ROBOT_DOF].T))  # (3, T*n)
        n = len(self.robot.spheres)
        xy = pts[:2].reshape(2, len(world.times), n).transpose(1, 0, 2)  # (T, 2, n)
        d = np.hypot(
            xy[:, 0, :, None] - people[:, None, :, 0], xy[:, 1, :, None] - people[:, None, :, 1]
        )  # (T, spheres, people)
        return float((d - self.robot.sphere_radii[:, None] - people[:, None, :, 2]).min())

    def replay(self) -> PlanReplay:
        """What to command while a solve is late, as a copy: replaying it never touches this
        controller, so it may run while a tick is being solved on another thread."""
        act, plan = self.action, self.plan_inputs
        inputs = plan.copy() if act is not None and plan is not None else None
        linear = act.linear if act is not None else self.opts.linear_place
        return PlanReplay(
            inputs,
            self.last_command.copy(),
            self.opts.limits(linear),
            self.opts.acceleration_limits() * self.opts.dt,
            uniform_brake=act is not None and act.articulated,
        )

    def _input_now(self, res: SolveResult, out: TickOutput) -> np.ndarray | None:
        """The solve's first input; after a failed (or non-finite) solve, the replay of the
        last good plan's next input while that plan is clear of the pedestrians (the one
        fallback path, the same a late tick takes); None: brake."""
        if res.ok and np.all(np.isfinite(res.u0)):
            self.plan_inputs = np.zeros((len(res.inputs), ROBOT_DOF))
            self.plan_inputs[:, : res.inputs.shape[1]] = res.inputs
            return res.u0
        clear = out.min_distance is None or out.min_distance > 0.0
        if not clear or self.plan_inputs is None or len(self.plan_inputs) < 2:
            return None
        replay = self.replay()
        step = replay.next()
        self.plan_inputs = replay.inputs
        out.fallback = True
        return np.concatenate([step.base, step.arm])[: res.inputs.shape[1]]

    def _solve_whole(self, world: StageWorld) -> TickOutput:
        """The whole-body OCP: base and arm jointly (a pick, a rigid object's place), its base
        on a detour where the reference walks into people."""
        act = self.action
        assert act is not None
        path = act.detouring.apply(world, act.linear) if act.detouring is not None else None
        xi0 = np.concatenate([world.z, self.last_command])
        guide, warm = None, self.whole.warm_start()
        # the detour's side, where the last solution's walks into a person
        if (
            path is not None
            and warm is not None
            and self.opts.detour is not None
            and act.detouring.walks_into(warm[:, :3])
        ):
            guide = BaseGuide(path, self.opts.detour.guide_tolerance)
        res = self.whole.solve(xi0, self._stage_parameters(self.whole, world), guide)
        out = TickOutput(np.zeros(3), np.zeros(6), "track", solve=res, detour=path)
        out.min_distance = self._min_distance(res.states, world, False)
        u = self._input_now(res, out)
        if u is None:
            return self._brake("brake")
        u = np.clip(u, -self.opts.limits(self.action.linear), self.opts.limits(self.action.linear))
        out.base, out.arm = u[:3], u[3:]
        out.prediction = res.states
        return out

    def _solve_articulated(self, world: StageWorld) -> tuple[TickOutput, float]:
        """Alg. 1: the base-only OCP leads (Eq. 9 keeps the handle in reach, the held door's
        footprint moves with its planned angle), the arm follows by IK (``follower``).
        Returns the output and the arm's headroom for the reference's pace."""
        act = self.action
        assert act is not None
        world.moving_box = door_footprints(world, act.reference.trajectory.object)
        xi0 = np.concatenate([world.z[:3], self.last_command[:3]])
        res = self.base.solve(xi0, self._stage_parameters(self.base, world))
        out = TickOutput(np.zeros(3), np.zeros(6), "track", solve=res)
        out.min_distance = self._min_distance(res.states, world, True)
        u = self._input_now(res, out)
        if u is None:
            return self._brake("brake"), 1.0
        lim = self.opts.limits(act.linear)
        # a fallback replays a held command: the arm follows the base as that command moves it
        base_next = (
            res.states[1, :3]
            if not out.fallback
            else integrate_base(world.z[:3], u[:3], self.opts.dt)
        )
        arm = follow_arm(
            self.robot,
            world.z[:3],
            base_next,
            world.z_ref[0],
            world.z_ref[1],
            world.state.robot.arm,
            lim[3:],
            self.opts.dt,
            obstacles=(
                self._led_shapes(world, act.reference.trajectory.object)
                if self.opts.arm_dampers
                else None
            ),
            arm_rate_before=self.last_command[3:],
        )
        out.base, out.arm = np.clip(u[:3], -lim[:3], lim[:3]), arm.rate
        pred = np.tile(np.concatenate([world.z[:3], world.state.robot.arm]), (len(res.states), 1))
        pred[:, :3] = res.states
        out.prediction = pred
        return out, arm.headroom

    def _led_shapes(self, world: StageWorld, name: str) -> list[MovingShape]:
        """The collision shapes of the articulated object being led, where it is tracked, each
        with where its planned joint motion puts it a period later."""
        obj = self.scene.objects.get(name)
        if obj is None or obj.articulated is None or name not in world.poses:
            return []
        joints = dict(world.joints.get(name, {}))
        now = obj.shapes(world.poses[name], joints)
        if world.z_ref.shape[1] > ROBOT_DOF:
            joint = obj.articulated.joint
            joints[joint] = joints.get(joint, 0.0) + world.z_ref[1, 9] - world.z_ref[0, 9]
        later = obj.shapes(world.poses[name], joints)
        return [MovingShape(a, b.placement) for a, b in zip(now, later, strict=True)]

    def _check_end(self, out: TickOutput, z: np.ndarray, now: float, world: StageWorld) -> None:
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
                f"end: {err * 1000:.1f} mm, {np.degrees(ang):.2f} deg; {self._held_by(world)}"
            )
            self.action = None

    def _held_by(self, world: StageWorld) -> str:
        """What holds the robot off its goal, in words: each term's cost at the robot's state
        and last command (the barriers beside the tracking), and how fast it was commanded."""
        act = self.action
        assert act is not None
        solver = self.base if act.articulated else self.whole
        nz = solver.ocp.layout.nz
        u = self.last_command[:nz]
        params = self._stage_parameters(solver, world)[: solver.ocp.layout.np]
        costs = solver.ocp.term_costs(np.concatenate([world.z[:nz], u]), u, params)
        terms = ", ".join(f"{name} {cost:.3g}" for name, cost in costs.items())
        speed = float(np.abs(self.last_command).max())
        return f"costs at the end: {terms}; commanded at most {speed:.3f} m/s or rad/s"
