"""The launcher starts every service, sees them healthy, restarts one that dies, stops all."""

from __future__ import annotations

import signal
import subprocess
import sys
import time

import pytest

from services.launcher import Launcher, free_endpoint
from tests import REPO_ROOT
from tests.conftest import wait_for


@pytest.mark.service
def test_launcher_restarts_a_dead_service_and_stops_all(tmp_path):
    launcher = Launcher(
        services=["perception", "state_validator"],
        endpoint=free_endpoint(),
        log_dir=tmp_path,
        env={"SMMP_DATA_DIR": str(tmp_path)},
    )
    launcher.start()
    try:
        assert launcher.wait_healthy(60) == []
        first = launcher.children["perception"].process.pid
        launcher.kill("perception")
        wait_for(lambda: "perception" not in launcher.alive(), 10, "the token to vanish")
        assert launcher.wait_healthy(30) == []
        child = launcher.children["perception"]
        assert child.process.pid != first and child.restarts == 1
        assert child.exits == [-signal.SIGKILL]
    finally:
        procs = [c.process for c in launcher.children.values()]
        launcher.shutdown()
    assert all(p.poll() is not None for p in procs)


@pytest.mark.service
def test_services_up_check_exits_zero_when_all_are_healthy(tmp_path):
    start = time.monotonic()
    out = subprocess.run(
        [
            sys.executable,
            "-m",
            "services",
            "up",
            "--check",
            "--endpoint",
            free_endpoint(),
            "--services",
            "perception,state_validator",
            "--log-dir",
            str(tmp_path),
        ],
        cwd=REPO_ROOT,
        capture_output=True,
        text=True,
        timeout=120,
        env={**__import__("os").environ, "SMMP_DATA_DIR": str(tmp_path)},
    )
    assert out.returncode == 0, out.stderr[-2000:]
    assert "all services healthy" in out.stderr
    assert time.monotonic() - start < 120
