"""A test controller (tests only): answers each control tick with a command computed from the
ground truth of that tick, so the closed loop is deterministic if and only if the sim is.
``--after N``: a slow controller, which answers a tick only once the world has stepped N
steps past it (pipelined lockstep lets it; otherwise every tick times out)."""

from __future__ import annotations

import argparse
import math
import sys

from schemas import ClockTick, GroundTruth, VelocityCommand
from services import topics
from services.node import Node, run_node


class TickerNode(Node):
    name = "mpc"  # the sim waits for the controller's liveliness token under this name

    @classmethod
    def add_arguments(cls, parser: argparse.ArgumentParser) -> None:
        parser.add_argument("--after", type=int, default=0, help="steps past a tick to answer")

    def setup(self) -> None:
        self.after = getattr(self.options, "after", 0)
        self.truth: dict[int, GroundTruth] = {}
        self.pending: set[int] = set()  # ticks whose truth has not arrived (pipelined: two)
        self.pub = self.publisher(topics.MPC_COMMAND)
        self.subscribe(topics.GROUND_TRUTH, self.on_truth)
        self.subscribe(topics.CLOCK, self.on_tick)

    def on_truth(self, truth: GroundTruth) -> None:
        self.truth[truth.step] = truth
        due = truth.step - self.after
        if due in self.pending and due in self.truth:
            self.answer(due)

    def on_tick(self, tick: ClockTick) -> None:
        if not tick.control:
            return
        if tick.step + self.after in self.truth and tick.step in self.truth:
            self.answer(tick.step)
        else:
            self.pending.add(tick.step)

    def answer(self, step: int) -> None:
        self.pending.discard(step)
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
