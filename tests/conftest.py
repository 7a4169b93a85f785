"""Shared fixtures: a Zenoh router on a free loopback port, process helpers."""

from __future__ import annotations

import os
import subprocess
import sys
import time
from collections.abc import Callable, Iterator

import pytest

from services.bus import Bus, Router
from services.core.threads import single_threaded_numerics
from services.launcher import free_endpoint
from services.settings import BusSettings
from tests import REPO_ROOT

single_threaded_numerics()  # in-process services compute as their processes do


@pytest.fixture
def router() -> Iterator[Router]:
    r = Router([free_endpoint()])
    yield r
    r.close()


@pytest.fixture
def client(router: Router) -> Iterator[Bus]:
    bus = Bus(BusSettings(mode="client", connect=router.listen), "test-client")
    yield bus
    bus.close()


@pytest.fixture
def spawn(router: Router) -> Iterator[Callable[..., subprocess.Popen]]:
    procs: list[subprocess.Popen] = []

    def start(module: str, *args: str) -> subprocess.Popen:
        env = {**os.environ, "SMMP_ZENOH_MODE": "client", "PYTHONUNBUFFERED": "1"}
        proc = subprocess.Popen(
            [sys.executable, "-m", module, "--connect", router.listen[0], *args],
            cwd=REPO_ROOT,
            env=env,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
        )
        procs.append(proc)
        return proc

    yield start
    for proc in procs:
        if proc.poll() is None:
            proc.terminate()
    for proc in procs:
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()


def wait_for(predicate: Callable[[], object], timeout: float, what: str) -> object:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(0.05)
    raise AssertionError(f"timed out after {timeout:.0f} s waiting for {what}")
