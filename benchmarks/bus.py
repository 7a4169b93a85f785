"""The bus: round trip of a typed query between two service processes over a loopback router.

This process queries; a second process (the echo node of the test suite, a real ``Node``)
answers. Both are Zenoh clients of a router in this process, as the services are in
``python -m services up``; the figure is the request's validation, two hops each way and the
reply's validation.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time

from benchmarks import REPO_ROOT
from benchmarks.common import Result, percentiles
from schemas import Pose
from services.bus import Bus, BusError, Router
from services.launcher import free_endpoint
from services.settings import BusSettings
from tests.nodes.echo import echo_service

SAMPLES = int(os.environ.get("SMMP_BENCH_BUS_SAMPLES", "2000"))
ECHO = echo_service("answerer")


def _wait_answering(bus: Bus, timeout: float = 60.0) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        try:
            bus.query(ECHO, Pose(position=[0.0, 0.0, 0.0]), timeout=0.5)
            return
        except BusError:
            time.sleep(0.1)
    raise RuntimeError("the echo process did not answer")


def run() -> list[Result]:
    router = Router([free_endpoint()])
    env = {**os.environ, "SMMP_ZENOH_MODE": "client"}
    command = [sys.executable, "-m", "tests.nodes.echo", "--name", "answerer", "--peer", "none"]
    answerer = subprocess.Popen(
        [*command, "--connect", router.listen[0]],
        cwd=REPO_ROOT,
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    bus = Bus(BusSettings(mode="client", connect=router.listen), "bench-bus")
    try:
        _wait_answering(bus)
        for i in range(100):  # warm the route
            bus.query(ECHO, Pose(position=[float(i), 0.0, 0.0]))
        times = []
        for i in range(SAMPLES):
            start = time.perf_counter()
            reply = bus.query(ECHO, Pose(position=[float(i), 1.0, 0.0]))
            times.append(time.perf_counter() - start)
            if reply.position != [2.0 * i, 2.0, 0.0]:
                raise RuntimeError(f"wrong echo {reply.position} for {i}")
    finally:
        bus.close()
        answerer.terminate()
        answerer.wait(timeout=10)
        router.close()
    p50, p99 = percentiles(times, 50, 99)
    print(f"    query round trip: p50 {p50 * 1e3:.2f} ms p99 {p99 * 1e3:.2f} ms", flush=True)
    name = "bus.query_round_trip"
    return [
        Result(name, "p50", p50, "s"),
        Result(name, "p99", p99, "s"),
        Result(name, "samples", float(SAMPLES), "1"),
    ]
