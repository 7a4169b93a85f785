"""The perception node: ground truth in, tracked state out at 200 Hz (sim time).

In realtime mode each period (1 / rate, wall clock) takes the newest ground truth
(``Bus.latest``), so that a process starved of CPU skips frames instead of working through a
200 Hz stream in order and publishing states that fall ever further behind the world (the
tracker's filters take the time between the frames it saw); a wall-clock watchdog republishes
the last tracked state with every track marked stale when the ground truth stops, so that a
controller sees the blackout. In lockstep every frame is taken, in order, and tracked; the
tracked state is published for the control ticks' frames (``GroundTruth.control``), the only
ones the MPC answers: published for every frame, the 200 Hz stream cost its five subscribers
(the MPC, the validator, the task planner, the recorder, the gateway) a callback each per
frame, on the two cores the simulator and the MPC share.
"""

from __future__ import annotations

import argparse
import time

from schemas import GroundTruth, TrackedState
from services import topics
from services.node import Node
from services.perception.tracker import Tracker, TrackerOptions

__all__ = ["PerceptionNode"]


class PerceptionNode(Node):
    name = "perception"
    description = "Motion-capture-like tracking of the robot base, objects and pedestrians."

    @classmethod
    def add_arguments(cls, parser: argparse.ArgumentParser) -> None:
        d = TrackerOptions()
        parser.add_argument("--position-noise", type=float, default=d.position_noise, help="m")
        parser.add_argument("--yaw-noise", type=float, default=d.yaw_noise, help="rad")
        parser.add_argument("--dropout", type=float, default=d.dropout, help="probability")
        parser.add_argument("--stale-after", type=float, default=d.stale_after, help="s")
        parser.add_argument("--rate", type=float, default=d.rate, help="Hz")
        parser.add_argument("--seed", type=int, default=d.seed)

    def setup(self) -> None:
        o, d = self.options, TrackerOptions()
        self.tracker = Tracker(
            TrackerOptions(
                position_noise=getattr(o, "position_noise", d.position_noise),
                yaw_noise=getattr(o, "yaw_noise", d.yaw_noise),
                dropout=getattr(o, "dropout", d.dropout),
                stale_after=getattr(o, "stale_after", d.stale_after),
                rate=getattr(o, "rate", d.rate),
                seed=getattr(o, "seed", d.seed),
            )
        )
        self.pub = self.publisher(topics.TRACKED)
        self.last_truth_wall = time.monotonic()
        self.last_state: TrackedState | None = None
        self.detail.update(published=0)
        if self.settings.clock == "realtime":
            assert self.bus is not None
            self.newest_truth = self.bus.latest(topics.GROUND_TRUTH)
            self.every(1.0 / self.tracker.options.rate, self.take_newest)
            self.every(0.05, self.watchdog)
        else:
            self.subscribe(topics.GROUND_TRUTH, self.on_truth)

    def take_newest(self) -> None:
        """Realtime: the newest ground truth since the last period, if any."""
        truth = self.newest_truth.take()
        if truth is not None:
            self.on_truth(truth)

    def on_truth(self, truth: GroundTruth) -> None:
        self.last_truth_wall = time.monotonic()
        self.sim_time = truth.stamp
        state = self.tracker.update(truth, truth.control if self.lockstep else None)
        if state is not None:
            self.pub.put(state)
            self.last_state = state
            self.detail["published"] += 1

    def watchdog(self) -> None:
        silent = time.monotonic() - self.last_truth_wall
        if self.last_state is None or silent < self.tracker.options.stale_after:
            return
        stale = self.last_state.model_copy(deep=True)
        stale.robot_stale = True
        for track in (*stale.objects, *stale.pedestrians):
            track.stale = True
        self.pub.put(stale)
