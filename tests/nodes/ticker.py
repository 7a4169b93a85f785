"""A test controller (tests only): answers each control tick with a command computed from the
ground truth of that tick, so the closed loop is deterministic if and only if the sim is."""

from __future__ import annotations

import math
import sys

from schemas import ClockTick, GroundTruth, VelocityCommand
from services import topics
from services.node import Node, run_node


class TickerNode(Node):
    name = "mpc"  # the sim waits for the controller's liveliness token under this name

    def setup(self) -> None:
        self.truth: dict[int, GroundTruth] = {}
        self.pending: int | None = None
        self.pub = self.publisher(topics.MPC_COMMAND)
        self.subscribe(topics.GROUND_TRUTH, self.on_truth)
        self.subscribe(topics.CLOCK, self.on_tick)

    def on_truth(self, truth: GroundTruth) -> None:
        self.truth[truth.step] = truth
        if self.pending == truth.step:
            self.answer(truth.step)

    def on_tick(self, tick: ClockTick) -> None:
        if not tick.control:
            return
        if tick.step in self.truth:
            self.answer(tick.step)
        else:
            self.pending = tick.step

    def answer(self, step: int) -> None:
        self.pending = None
        t = self.truth.pop(step)
        for old in [k for k in self.truth if k < step]:
            del self.truth[old]
        x, y, th = t.robot.base
        ped = t.pedestrians[0].position if t.pedestrians else [0.0, 0.0]
        # feedback on the state: any difference in the world would grow, not fade
        vx = 0.4 * math.cos(3.0 * th + x) + 0.1 * math.sin(ped[0])
        vy = 0.3 * math.sin(2.0 * x - y)
        wz = 0.4 * math.sin(t.stamp + y)
        arm = [0.3 * math.sin(q + t.stamp) for q in t.robot.arm]
        self.pub.put(
            VelocityCommand(tick=step, epoch=t.epoch, stamp=t.stamp, base=[vx, vy, wz], arm=arm)
        )


if __name__ == "__main__":
    sys.exit(run_node(TickerNode))
