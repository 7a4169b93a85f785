"""The MPC node: velocity commands at 20 Hz, with predictions, progress, results and solve
statistics.

Lockstep: each control tick of the sim is answered once the tracked state of that tick has
arrived (the solve may take what it takes: simulated time waits). Pipelined (the tick's
``command_delay`` 1) the answer drives the period after the next, and the world steps the
next one meanwhile: the tick is solved from the state predicted at its end
(:mod:`services.mpc.delay`), and from the tracked state of the tick's own step, not the newest,
as the world has moved on by the time a slow solve starts. Realtime: a 20 Hz timer
that takes the newest tracked state (``Bus.latest``: samples it had no time for are skipped,
never worked through in order); the solve runs on a worker and the tick waits at most
``deadline`` for it; a late solve gets the previous plan's next input (or braking) and is
dropped.

Concurrency: in realtime every call into the controller (a tick, starting or cancelling an
action, the command actually sent) runs on its one worker thread, in order, so none runs
while a solve is under way; what a late tick sends comes from a :class:`PlanReplay`, a copy
taken when the last solve ended, which the loop thread owns alone. In lockstep the loop is
the controller's only caller.
"""

from __future__ import annotations

import argparse
import threading
import time
from collections import deque
from collections.abc import Callable
from concurrent.futures import Future, ThreadPoolExecutor
from concurrent.futures import TimeoutError as FutureTimeout
from typing import Any

import numpy as np

from schemas import (
    ActionProgress,
    ActionResult,
    ClockTick,
    ExecuteAction,
    MpcPrediction,
    SolveStats,
    TrackedState,
    VelocityCommand,
)
from services import topics
from services.core.robot_model import ROBOT_DOF, load_robot
from services.core.scene import load_scene
from services.mpc.controller import Controller, PlanReplay, TickOutput
from services.node import Node, on_bus_thread

__all__ = ["MpcNode"]

STARTED_IDS_KEPT = 256  # action ids remembered to refuse a replayed ExecuteAction
# lockstep: tracked states kept for the ticks pending (perception publishes the control ticks'
# there, and pipelined the world runs at most a period past the tick being answered)
TRACKED_KEPT = 8


def _answers(state: TrackedState, tick: ClockTick) -> bool:
    """Whether ``state`` may answer ``tick``: measured at or after it, in the same epoch (after
    a resumed restart the steps start again from the checkpoint's, and a state from before it
    would look as if from the future). The first such state in order is the one."""
    return state.epoch == tick.epoch and state.step >= tick.step


def _answering(states: deque[TrackedState], tick: ClockTick) -> TrackedState | None:
    """The first of ``states`` (oldest first) that answers ``tick``."""
    return next((s for s in states if _answers(s, tick)), None)


class MpcNode(Node):
    """The MPC's node: ticks on the sim's clock (lockstep) or a 20 Hz timer (realtime)."""

    name = "mpc"
    description = "Reactive NMPC (Sec. III): tracking, pedestrian and wall barriers, 20 Hz."

    @classmethod
    def add_arguments(cls, parser: argparse.ArgumentParser) -> None:
        """``--method`` (rti or ipopt); ``--deadline``, s a realtime tick waits for its solve."""
        parser.add_argument(
            "--method",
            choices=["rti", "ipopt"],
            default="rti",
            help="real-time iteration with HPIPM, or Ipopt (the reference)",
        )
        parser.add_argument(
            "--deadline",
            type=float,
            default=0.045,
            help="realtime: wall s a tick waits for its solve",
        )

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.started_ids: deque[str] = deque(maxlen=STARTED_IDS_KEPT)
        self.lock = threading.Lock()
        self.tracked: TrackedState | None = None
        self.recent: deque[TrackedState] = deque(maxlen=TRACKED_KEPT)  # lockstep, oldest first
        # lockstep ticks waiting for their tracked state, oldest first (pipelined, the world
        # may publish the next tick before this one's state has come through perception)
        self.pending_ticks: deque[ClockTick] = deque()
        self.last_tick: tuple[int, int] | None = None  # (epoch, step) of the last tick taken

    def setup(self) -> None:
        """The controller for the scene, the publishers, and the subscriptions of the clock mode."""
        scene = load_scene(self.settings.scene)
        self.controller = Controller(
            load_robot(scene.robot.urdf, scene.robot.spheres),
            scene,
            method=getattr(self.options, "method", "rti"),
        )
        self.deadline = getattr(self.options, "deadline", 0.045)
        self.action_id: str | None = None
        # realtime: the controller's one thread (see the module's concurrency rule)
        self.pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="controller")
        self.running: Future[tuple[TickOutput, PlanReplay]] | None = None
        self.replay: PlanReplay = self.controller.replay()
        self.last_sent = np.zeros(ROBOT_DOF)
        self.cmd_pub = self.publisher(topics.MPC_COMMAND)
        self.pred_pub = self.publisher(topics.MPC_PREDICTION)
        self.stats_pub = self.publisher(topics.MPC_STATS)
        self.progress_pub = self.publisher(topics.MPC_PROGRESS)
        self.result_pub = self.publisher(topics.MPC_RESULT)
        self.subscribe(topics.EXECUTE, self.on_execute)
        self.detail.update(ticks=0, missed_deadlines=0, fallbacks=0, safe_stops=0)
        self.ticks = 0
        if self.settings.clock == "lockstep":
            self.subscribe(topics.TRACKED, self.on_tracked)
            self.subscribe(topics.CLOCK, self.on_clock)
        else:
            # each tick takes the newest state: a tick behind the 200 Hz stream skips samples
            # instead of working through them in order (Bus.latest)
            assert self.bus is not None
            self.newest_tracked = self.bus.latest(topics.TRACKED)
            self.every(self.controller.opts.dt, self.on_timer)

    # --- inputs --------------------------------------------------------------------------
    def on_execute(self, msg: ExecuteAction) -> None:
        """Start (or cancel) the action; a repeated action id is ignored."""
        if msg.cancel:
            if self.action_id == msg.action_id:
                self._control(self.controller.cancel)
                self.action_id = None
            return
        # action ids are unique: one seen before is a replay, which must not restart from t = 0
        if msg.action_id in self.started_ids:
            self.log.warning("ignored a repeated ExecuteAction %s", msg.action_id)
            return
        self.started_ids.append(msg.action_id)
        self._control(self.controller.start, msg.action_id, msg.trajectory)
        self.action_id = msg.action_id
        self.log.info(
            "tracking %s (%s %s, %.1f s)",
            msg.action_id,
            msg.trajectory.action,
            msg.trajectory.object,
            msg.trajectory.times[-1],
        )

    @on_bus_thread  # a latch; it wakes a pending lockstep tick through the loop
    def _control(self, call: Callable[..., object], *args: object) -> None:
        """A call into the controller: in realtime queued on its worker, after any solve under
        way; in lockstep at once (the loop is the controller's only caller)."""
        if self.lockstep:
            call(*args)
        else:
            self.pool.submit(call, *args)

    def on_tracked(self, state: TrackedState) -> None:
        """Keep the recent tracked states; answer a tick that waited for this one."""
        with self.lock:
            self.recent.append(state)
            self._forget_ticks_before(state.epoch)
            ready = []
            while self.pending_ticks and _answers(state, self.pending_ticks[0]):
                ready.append(self.pending_ticks.popleft())
        for tick in ready:
            self.call_soon(self._answer, tick, state)

    def on_clock(self, tick: ClockTick) -> None:
        """Lockstep: answer a control tick now if its tracked state is here, else on its arrival."""
        if not tick.control or (tick.epoch, tick.step) == self.last_tick:
            return  # shown again (the sim saw this controller come up while it waited)
        self.last_tick = (tick.epoch, tick.step)
        with self.lock:
            self._forget_ticks_before(tick.epoch)
            state = None if self.pending_ticks else _answering(self.recent, tick)
            if state is None:
                self.pending_ticks.append(tick)
        if state is not None:
            self._answer(tick, state)

    def _forget_ticks_before(self, epoch: int) -> None:
        """Drop the pending ticks of a simulator's run before ``epoch`` (it restarted): no
        state of theirs is coming. Under ``self.lock``."""
        while self.pending_ticks and self.pending_ticks[0].epoch < epoch:
            self.pending_ticks.popleft()

    # --- ticks ---------------------------------------------------------------------------
    def _answer(self, tick: ClockTick, state: TrackedState) -> None:
        """Lockstep: solve synchronously (simulated time waits) and answer the tick; pipelined,
        from the state at the end of the period the last answer drives."""
        self.sim_time = tick.stamp
        start = time.perf_counter()
        self.tracked = state
        if tick.command_delay:
            out = self.controller.tick_ahead(state, tick.stamp)
        else:
            out = self.controller.tick(state, tick.stamp)
        elapsed = time.perf_counter() - start
        if elapsed > self.controller.opts.dt:
            self.detail["missed_deadlines"] += 1
        self._publish(tick.step, tick.epoch, tick.stamp, out, elapsed)

    def on_timer(self) -> None:
        """Realtime: never wait for a slow solve."""
        newest = self.newest_tracked.take()
        if newest is not None:
            self.tracked = newest
        state = self.tracked
        now = state.stamp + 0.0 if state is not None else 0.0
        epoch = state.epoch if state is not None else 0
        if (
            state is not None
            and time.monotonic() - self._wall_of(state) > self.controller.opts.stale_after
        ):
            now = float("inf")  # no fresh tracked state: the controller stops safely
        if self.running is not None and not self.running.done():
            self.detail["missed_deadlines"] += 1
            self._send(epoch, now, self.replay.next(), None)
            return
        start = time.perf_counter()
        carried, self.replay.carried = self.replay.carried, 0  # this solve's to count
        self.running = self.pool.submit(self._solve, state, now, self.last_sent, carried)
        try:
            out, self.replay = self.running.result(timeout=self.deadline)
        except FutureTimeout:
            self.detail["missed_deadlines"] += 1
            out = self.replay.next()
            self.replay.carried = 0  # the late solve advances the reference through this tick
        self._send(epoch, now, out, time.perf_counter() - start)

    def _solve(
        self, state: TrackedState | None, now: float, sent: np.ndarray, carried: int
    ) -> tuple[TickOutput, PlanReplay]:
        """Realtime, on the controller's worker: a tick from the command actually sent (and
        the late ticks whose replay carried the robot along the plan since the last solve), and
        the replay for the ticks until the next solve ends."""
        self.controller.commanded(sent, carried)
        out = self.controller.tick(state, now)
        return out, self.controller.replay()

    def _send(self, epoch: int, now: float, out: TickOutput, elapsed: float | None) -> None:
        self.last_sent = np.concatenate([out.base, out.arm])
        self._publish(self.ticks, epoch, now, out, elapsed)

    def _wall_of(self, state: TrackedState) -> float:
        # the wall time a tracked state arrived; tracked at 200 Hz, so "now" is close enough
        if getattr(self, "_last_stamp", None) != state.stamp:
            self._last_stamp, self._last_wall = state.stamp, time.monotonic()
        return self._last_wall

    def _publish(
        self, step: int, epoch: int, stamp: float, out: TickOutput, elapsed: float | None
    ) -> None:
        self.ticks += 1
        self.detail["ticks"] = self.ticks
        if out.fallback:
            self.detail["fallbacks"] += 1
        if out.mode == "safe_stop":
            self.detail["safe_stops"] += 1
        stamp = stamp if np.isfinite(stamp) else (self.tracked.stamp if self.tracked else 0.0)
        action_id = self.action_id
        self.cmd_pub.put(
            VelocityCommand(
                tick=step,
                epoch=epoch,
                stamp=stamp,
                base=out.base.tolist(),
                arm=out.arm.tolist(),
                mode=out.mode,
                action_id=action_id,
            )
        )
        if out.solve is not None:
            self.stats_pub.put(
                SolveStats(
                    stamp=stamp,
                    action_id=action_id,
                    solve_time_ms=(elapsed or out.solve.solve_time) * 1e3,
                    iterations=out.solve.iterations,
                    status=out.solve.status,
                    cost=out.solve.cost if np.isfinite(out.solve.cost) else None,
                    min_distance=out.min_distance,
                    fallback=out.fallback,
                )
            )
        if action_id is None:
            return
        if out.prediction is not None and self.ticks % 4 == 0:
            self.pred_pub.put(
                MpcPrediction(
                    stamp=stamp,
                    action_id=action_id,
                    dt=self.controller.opts.dt,
                    states=out.prediction[:, :ROBOT_DOF].tolist(),
                )
            )
        if out.progress is not None and self.ticks % 4 == 0:
            self.progress_pub.put(
                ActionProgress(
                    action_id=action_id,
                    stamp=stamp,
                    progress=out.progress,
                    tracking_error=out.tracking_error,
                )
            )
        if out.done:
            self.result_pub.put(
                ActionResult(
                    action_id=action_id,
                    stamp=stamp,
                    success=out.success,
                    reason=out.reason,
                    position_error=out.position_error,
                    orientation_error=out.orientation_error,
                )
            )
            self.log.info("%s: %s", action_id, out.reason)
            self.action_id = None

    def teardown(self) -> None:
        """Stop the controller's worker."""
        self.pool.shutdown(wait=False, cancel_futures=True)
