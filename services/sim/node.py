"""The sim node: steps the world on the wall clock (realtime) or in lockstep with the MPC.

Lockstep: every ``control_every``-th step is a control tick; the sim publishes it and waits
until the controller answers with a command for that tick (or ``lockstep_timeout`` passes, in
which case it applies zero velocity). While no controller is alive the world stands still, so
the same commands always give the same world, step for step.

Pipelined lockstep (``command_delay`` 1, the default): the answer to the control tick at t_k
drives the period [t_k+1, t_k+2], not [t_k, t_k+1], as a real robot's command takes effect a
control period after the state it was computed from. The world then steps [t_k, t_k+1] with
the answer to the tick before while the controller solves t_k's, on another core; the controller
predicts its state across the period it cannot change (:mod:`services.mpc.delay`). The first
period after a controller appears is stepped at rest. The order of everything stays fixed, so
a run is as deterministic as without the pipeline; on 2 cores the Fig. 6 story ran 1.26-1.34x
faster (``python -m benchmarks story``, alternated with the code before).

While a clock hold is up (:func:`services.topics.clock_hold`: a motion planner planning) the
world stands still at the control tick it reached.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from schemas import (
    AttachReply,
    AttachRequest,
    ClockTick,
    Contact,
    ContactReport,
    InterventionCommand,
    InterventionReply,
    VelocityCommand,
)
from schemas.limits import MAX_CONTACTS
from services import topics
from services.bus import Responder
from services.core.scene import load_scene
from services.node import Node
from services.sim.checkpoint import load_checkpoint, restore, save_checkpoint, snapshot
from services.sim.interventions import apply_intervention
from services.sim.world import Refused, StepReport, World

__all__ = ["SimNode"]

CHECKPOINT_PERIOD = 0.5  # simulated s between checkpoints (and one after each change a person
# makes): in lockstep a wall second can be five simulated ones


class SimNode(Node):
    name = "sim"
    description = "Kinematic simulator of the robot, the objects and the pedestrians."

    @classmethod
    def add_arguments(cls, parser: argparse.ArgumentParser) -> None:
        parser.add_argument("--dt", type=float, default=0.005, help="step (s); 200 Hz default")
        parser.add_argument(
            "--control-every",
            type=int,
            default=10,
            help="steps per control tick (10 x 5 ms = 20 Hz)",
        )
        parser.add_argument(
            "--lockstep-timeout",
            type=float,
            default=1.0,
            help="wall s to wait for the controller's answer to a tick",
        )
        parser.add_argument(
            "--command-delay",
            type=int,
            choices=[0, 1],
            default=1,
            help="lockstep: control periods between a tick's state and the period its answer "
            "drives (1: pipelined, the world steps while the controller solves)",
        )
        parser.add_argument(
            "--command-timeout",
            type=float,
            default=0.25,
            help="realtime: wall s after which a stale command becomes zero",
        )
        parser.add_argument(
            "--command-max-age",
            type=float,
            default=0.3,
            help="realtime: simulated s past the state a command answers after which it is "
            "dropped (a controller acting on the past)",
        )
        parser.add_argument("--base", type=float, nargs=3, metavar=("X", "Y", "THETA"))
        parser.add_argument("--arm", type=float, nargs=6)
        parser.add_argument("--no-contacts", action="store_true")

    def setup(self) -> None:
        opts = self.options
        self.dt = getattr(opts, "dt", 0.005)
        self.control_every = getattr(opts, "control_every", 10)
        self.lockstep_timeout = getattr(opts, "lockstep_timeout", 1.0)
        self.command_timeout = getattr(opts, "command_timeout", 0.25)
        self.command_delay = getattr(opts, "command_delay", 1) if self.lockstep else 0
        self.command_max_age = getattr(opts, "command_max_age", 0.3)
        self.world = World(
            load_scene(self.settings.scene), check_contacts=not getattr(opts, "no_contacts", False)
        )
        if getattr(opts, "base", None):
            self.world.base = np.array(opts.base, float)
        if getattr(opts, "arm", None):
            self.world.arm = np.array(opts.arm, float)
        self.truth_pub = self.publisher(topics.GROUND_TRUTH)
        self.clock_pub = self.publisher(topics.CLOCK)
        self.contact_pub = self.publisher(topics.CONTACTS)
        self.subscribe(topics.MPC_COMMAND, self.on_command)
        self.queryable(topics.ATTACH, self.on_attach)
        self.queryable(topics.INTERVENE, self.on_intervention)
        self.controller_alive = False
        self.bus.watch_liveliness("mpc", lambda _name, up: self.call_soon(self._controller, up))
        self.holds: set[str] = set()
        self.held_since: float | None = None  # wall time the world stopped for a hold
        if self.lockstep:
            self.bus.watch_liveliness(
                "*", lambda name, up: self.call_soon(self._hold, name, up), topics.clock_hold
            )
        self.awaiting: int | None = 0 if self.lockstep else None
        # lockstep: the answers received to ticks whose period has not begun, and the first
        # tick of the pipeline (nothing before it was answered by the controller now alive)
        self.answers: dict[int, VelocityCommand] = {}
        self.pipeline_from = self.world.step_index
        self.deadline = float("inf")
        self.last_command_wall = 0.0
        self.in_contact: set[tuple[str, str]] = set()
        self.detail.update(
            steps=0,
            tick_timeouts=0,
            clamped_commands=0,
            contacts=0,
            foreign_commands=0,
            old_commands=0,
            holds=0,
            held_s=0.0,
        )
        self._resume(scene_name=self.world.scene.name)
        self.wall_start = time.monotonic()
        self.step_at_start = self.world.step_index
        self.every(0.01, self._pace)
        self._publish(StepReport())

    # --- surviving a restart -------------------------------------------------------------
    def _resume(self, scene_name: str) -> None:
        """Within a launcher's run, pick the world up where the last simulator left it."""
        self.checkpoint_path = self.settings.data_dir / "sim" / f"{scene_name}.json"
        self.run_id = self.settings.run_id
        self.last_checkpoint = self.world.time
        if self.run_id is None:
            return  # started by hand or by a test: the scene file is the world
        checkpoint = load_checkpoint(self.checkpoint_path, scene_name, self.run_id)
        if checkpoint is not None:
            restore(self.world, checkpoint)
            self.world.epoch = checkpoint.epoch + 1
            if self.lockstep:
                # checkpoints are taken at control ticks; the answer the last simulator was
                # given for the next period died with it
                self.awaiting = self.pipeline_from = self.world.step_index
            msg = (
                f"resumed the world at t = {self.world.time:.2f} s (step {self.world.step_index}, "
                f"epoch {self.world.epoch})"
            )
            self.log.warning(msg)
            self.emit(
                "service",
                msg,
                epoch=self.world.epoch,
                stamp=self.world.time,
                base=self.world.base.tolist(),
                joints=self.world.joints,
                holding=self.world.attachment.label if self.world.attachment else None,
            )
        self.detail.update(epoch=self.world.epoch, checkpoints=0)
        self.last_checkpoint = self.world.time  # the resumed clock

    def _checkpoint(self) -> None:
        if self.run_id is None:
            return
        if self.lockstep and not self._control(self.world.step_index):
            return  # between control ticks: the next period catches a tick
        self.last_checkpoint = self.world.time
        try:
            save_checkpoint(
                snapshot(self.world, self.world.scene.name, self.run_id, self.world.epoch),
                self.checkpoint_path,
            )
            self.detail["checkpoints"] += 1
        except OSError as err:
            self.log.warning("cannot write the checkpoint %s: %s", self.checkpoint_path, err)

    # --- stepping ------------------------------------------------------------------------
    def _controller(self, up: bool) -> None:
        if up == self.controller_alive:
            return
        self.controller_alive = up
        self.log.info("controller %s", "up" if up else "down")
        self.wall_start, self.step_at_start = time.monotonic(), self.world.step_index
        if not self.lockstep:
            return
        if up:
            # the new controller missed the pending tick: show it again and wait for its answer
            # (pipelined: the period from it at rest, as the new controller starts from rest)
            step = self.world.step_index
            self.pipeline_from = -(-step // self.control_every) * self.control_every
            self.answers.clear()
            self.deadline = time.monotonic() + self.lockstep_timeout
            self._publish(StepReport())
            if self.awaiting is not None:  # standing at a control tick
                self.awaiting = step
                if self._drivable(step):
                    self._drive(step)
                    self.call_soon(self._advance_lockstep)
        else:
            self.world.set_command(np.zeros(3), np.zeros(6))
            self.deadline = float("inf")

    def _control(self, step: int) -> bool:
        """Whether step ``step`` is a control tick (every ``control_every``-th)."""
        return step % self.control_every == 0

    def _step(self) -> None:
        # the nearest distance is published at control ticks (with any contact, which carries
        # it): only the steps that end on one compute it
        report = self.world.step(self.dt, nearest=self._control(self.world.step_index + 1))
        if self.run_id is not None and self.world.time - self.last_checkpoint >= CHECKPOINT_PERIOD:
            self._checkpoint()
        self.sim_time = self.world.time
        self.detail["steps"] = self.world.step_index
        if report.clamped:
            self.detail["clamped_commands"] += 1
        for event in report.events:
            self.log.warning(event)
            self.emit("warning", event)
        self._publish(report)

    def _publish(self, report: StepReport, tick: bool = True) -> None:
        w = self.world
        control = self._control(w.step_index)
        self.truth_pub.put(w.ground_truth(report.clamped, control=control and self.lockstep))
        if tick:
            self.clock_pub.put(
                ClockTick(
                    step=w.step_index,
                    epoch=w.epoch,
                    stamp=w.time,
                    dt=self.dt,
                    lockstep=self.lockstep,
                    control=control,
                    command_delay=self.command_delay,
                )
            )
        pairs = {(c.a, c.b) for c in report.contacts}
        for c in report.contacts:
            if (c.a, c.b) not in self.in_contact:
                self.detail["contacts"] += 1
                self.log.info("contact %s - %s: %.3f m deep", c.a, c.b, -c.distance)
                self.emit(
                    "collision",
                    f"contact {c.a} - {c.b}: {-c.distance:.3f} m deep",
                    pair=[c.a, c.b],
                    penetration=-c.distance,
                )
        self.in_contact = pairs
        if report.contacts or control:
            self.contact_pub.put(
                ContactReport(
                    step=w.step_index,
                    stamp=w.time,
                    contacts=[  # the deepest, if ever more than a report may carry
                        Contact(a=c.a, b=c.b, distance=c.distance)
                        for c in sorted(report.contacts, key=lambda c: c.distance)[:MAX_CONTACTS]
                    ],
                    min_distance=min(report.min_distance, 1e3),
                )
            )

    def _hold(self, name: str, up: bool) -> None:
        """A clock hold appeared or vanished; the last one gone, the world goes on."""
        if up and name not in self.holds:
            self.holds.add(name)
            self.detail["holds"] += 1
        elif not up:
            self.holds.discard(name)
        if not self.holds and self.held_since is not None:
            self.detail["held_s"] = round(
                self.detail["held_s"] + time.monotonic() - self.held_since, 3
            )
            self.held_since = None
            self.call_soon(self._advance_lockstep)

    def _advance_lockstep(self) -> None:
        if self.awaiting is not None or self.held_since is not None:
            return
        if self.holds and self._control(self.world.step_index):
            self.held_since = time.monotonic()  # the tick is answered; _hold resumes
            return
        self._step()
        step = self.world.step_index
        if not self._control(step):
            self.call_soon(self._advance_lockstep)
            return
        self.awaiting = self._driving(step)
        if self._drivable(self.awaiting):
            self._drive(self.awaiting)
            self.call_soon(self._advance_lockstep)
            return
        self.deadline = (
            time.monotonic() + self.lockstep_timeout if self.controller_alive else float("inf")
        )

    def _driving(self, step: int) -> int:
        """The tick whose answer drives the period from control tick ``step``: ``step`` itself,
        or pipelined the tick before it (``step`` again in the pipeline's first period, which
        is stepped at rest)."""
        before = step - self.command_delay * self.control_every
        return before if before >= self.pipeline_from else step

    def _first_period(self, tick: int) -> bool:
        return self.command_delay > 0 and tick == self.world.step_index

    def _drivable(self, tick: int) -> bool:
        """Whether the period from here can be stepped: its answer is here, or pipelined it is
        the first period and a controller is alive (its answer drives the period after)."""
        return tick in self.answers or (self._first_period(tick) and self.controller_alive)

    def _drive(self, tick: int) -> None:
        """Step the coming period with the answer to ``tick`` (at rest in the pipeline's first
        period); forget the answers to ticks before it."""
        self.awaiting = None
        if self._first_period(tick):
            self.world.set_command(np.zeros(3), np.zeros(6))
        else:
            cmd = self.answers.pop(tick)
            self.world.set_command(cmd.base, cmd.arm)
        step = self.world.step_index
        self.answers = {t: c for t, c in self.answers.items() if t >= step}

    def _pace(self) -> None:
        """Wall-clock stepping in realtime; the answer timeout in lockstep."""
        now = time.monotonic()
        if self.lockstep:
            if self.awaiting is not None and now > self.deadline:
                self.detail["tick_timeouts"] += 1
                self.log.warning(
                    "no answer to tick %d within %.2f s: zero command",
                    self.awaiting,
                    self.lockstep_timeout,
                )
                self.world.set_command(np.zeros(3), np.zeros(6))
                self.awaiting = None
                self.call_soon(self._advance_lockstep)
            return
        if now - self.last_command_wall > self.command_timeout:
            self.world.set_command(np.zeros(3), np.zeros(6))
        due = int((now - self.wall_start) / self.dt) + self.step_at_start
        for _ in range(min(due - self.world.step_index, 20)):
            self._step()

    # --- inputs --------------------------------------------------------------------------
    def on_command(self, cmd: VelocityCommand) -> None:
        if cmd.epoch != self.world.epoch:
            # a controller still answering the world before this simulator's restart
            self.detail["foreign_commands"] += 1
            return
        if self.lockstep:
            step = self.world.step_index
            if cmd.tick < self._driving(step - step % self.control_every) or cmd.tick > step:
                return  # a late answer to a tick that timed out: the world has moved on
            # the first answer stands: a controller shown a tick again (it came up while the
            # tick waited) may answer twice, the second time from its first answer on
            self.answers.setdefault(cmd.tick, cmd)
            if self.awaiting is not None and self._drivable(self.awaiting):
                self._drive(self.awaiting)
                self.call_soon(self._advance_lockstep)
            return
        elif cmd.mode == "track" and self.world.time - cmd.stamp > self.command_max_age:
            # computed from a state this old: the controller is acting on the past (traced
            # across hosts on a loaded machine: seconds behind, it drove the arm into the
            # cabinet it reached for). Dropped, the command timeout brakes the robot; a
            # controller's own braking (brake, safe_stop, hold) is applied however old
            self.detail["old_commands"] += 1
            if self.detail["old_commands"] % 50 == 1:
                self.log.warning(
                    "dropped a command answering t = %.2f s at t = %.2f s (%d so far)",
                    cmd.stamp,
                    self.world.time,
                    self.detail["old_commands"],
                )
            return
        self.world.set_command(cmd.base, cmd.arm)
        self.last_command_wall = time.monotonic()

    def on_attach(self, req: AttachRequest, responder: Responder) -> None:
        try:
            if req.op == "attach":
                distance = self.world.attach(req.object, req.link, req.tolerance)
                msg = f"grasped {self.world.attachment.label} ({distance:.3f} m)"
                responder.reply(
                    AttachReply(ok=True, reason=msg, distance=distance, stamp=self.world.time)
                )
            else:
                msg = self.world.detach(req.object)
                responder.reply(AttachReply(ok=True, reason=msg, stamp=self.world.time))
            self._checkpoint()
            self.emit("service", msg)
        except Refused as err:
            responder.reply(AttachReply(ok=False, reason=err.reason, distance=err.distance))

    def on_intervention(self, cmd: InterventionCommand, responder: Responder) -> None:
        try:
            msg = apply_intervention(self.world, cmd.intervention)
        except Refused as err:
            responder.reply(
                InterventionReply(accepted=False, reason=err.reason, stamp=self.world.time)
            )
            self.emit("intervention", f"refused: {err.reason}", accepted=False)
            return
        self._checkpoint()
        responder.reply(InterventionReply(accepted=True, reason=msg, stamp=self.world.time))
        self.emit(
            "intervention",
            msg,
            accepted=True,
            source=cmd.source,
            intervention=cmd.intervention.model_dump(),
        )
        self._publish(StepReport(), tick=False)
