"""Simulator step rate: the pure core, and the node in lockstep with a controller process."""

from __future__ import annotations

import os
import subprocess
import sys
import time

import numpy as np

from benchmarks import REPO_ROOT
from benchmarks.common import Result
from schemas import AddPedestrian, InterventionCommand
from services import topics
from services.bus import Bus, Router
from services.core.scene import load_scene
from services.launcher import free_endpoint
from services.settings import BusSettings
from services.sim.interventions import apply_intervention
from services.sim.world import World


def _core_rate(steps: int = 4000) -> float:
    world = World(load_scene("household"))
    apply_intervention(
        world,
        AddPedestrian(kind="add_pedestrian", id="p", position=[3.0, 1.5], velocity=[-0.2, 0.0]),
    )
    world.set_command([0.2, 0.0, 0.1], [0.1] * 6)
    start = time.perf_counter()
    for _ in range(steps):
        world.step(0.005)
        world.ground_truth().model_dump_json()
    return steps / (time.perf_counter() - start)


def _node_rate(seconds: float = 8.0) -> float:
    endpoint = free_endpoint()
    router = Router([endpoint])
    env = {**os.environ, "SMMP_ZENOH_MODE": "client"}
    procs = []
    bus = Bus(BusSettings(connect=[endpoint]), "bench")
    try:
        ticks: list[tuple[float, int]] = []
        bus.subscribe(topics.CLOCK, lambda t: ticks.append((time.monotonic(), t.step)))
        for module in ("services.sim", "tests.nodes.ticker"):
            procs.append(
                subprocess.Popen(
                    [sys.executable, "-m", module, "--connect", endpoint, "--clock", "lockstep"],
                    cwd=REPO_ROOT,
                    env=env,
                    stdout=subprocess.DEVNULL,
                    stderr=subprocess.DEVNULL,
                )
            )
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and not bus.alive("sim"):
            time.sleep(0.1)
        bus.query(
            topics.INTERVENE,
            InterventionCommand(
                intervention=AddPedestrian(
                    kind="add_pedestrian", id="p", position=[3.0, 1.5], velocity=[-0.2, 0.0]
                )
            ),
        )
        while time.monotonic() < deadline and (not ticks or ticks[-1][1] < 200):
            time.sleep(0.05)
        t0, s0 = ticks[-1]
        time.sleep(seconds)
        t1, s1 = ticks[-1]
        return (s1 - s0) / (t1 - t0)
    finally:
        for p in procs:
            p.terminate()
        for p in procs:
            p.wait(10)
        bus.close()
        router.close()


def run() -> list[Result]:
    core = [_core_rate() for _ in range(3)]
    node = _node_rate()
    return [
        Result("sim.core.household", "steps_per_s_median", float(np.median(core)), "steps/s"),
        Result("sim.node.lockstep.household", "steps_per_s", node, "steps/s"),
        Result("sim.node.lockstep.household", "realtime_factor", node * 0.005, "x"),
    ]
