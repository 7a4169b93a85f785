"""The launcher starts every service, sees them healthy, restarts one that dies, stops all."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from schemas import Event
from services import topics
from services.bus import Bus, BusError
from services.client import Client
from services.launcher import Launcher, free_endpoint
from services.settings import BusSettings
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
        env={**os.environ, "SMMP_DATA_DIR": str(tmp_path)},
    )
    assert out.returncode == 0, out.stderr[-2000:]
    assert "all services healthy" in out.stderr
    assert time.monotonic() - start < 120


def _launched(tmp_path, services, **kwargs) -> Launcher:
    return Launcher(
        services=services,
        endpoint=free_endpoint(),
        env={"SMMP_DATA_DIR": str(tmp_path)},
        **kwargs,
    )


@pytest.mark.service
def test_a_crash_loop_is_marked_failed_shown_by_healthz_and_told_as_an_event(tmp_path):
    port = int(free_endpoint().rsplit(":", 1)[1])
    launcher = Launcher(
        services=["gateway", "sim"],
        endpoint=free_endpoint(),
        env={"SMMP_DATA_DIR": str(tmp_path), "SMMP_GATEWAY_PORT": str(port)},
        extra_args={"sim": ["--scene", "no_such_scene"]},  # dies at every start
        crash_limit=3,
        crash_window=60.0,
    )
    events: list[Event] = []
    launcher.start()
    try:
        launcher.router.bus.subscribe(topics.EVENTS, events.append)
        assert launcher.wait_healthy(60, names=["gateway"]) == []
        wait_for(lambda: (launcher.poll(), launcher.children["sim"].failed)[1], 60, "failed")
        child = launcher.children["sim"]
        assert child.restarts == 2 and len(child.exits) == 3  # three starts, then no more
        time.sleep(2.0)
        launcher.poll()
        assert child.process is None and len(child.exits) == 3
        with Client(f"http://127.0.0.1:{port}") as api:
            resp = api.http.get("/healthz")
        assert resp.status_code == 503 and resp.json()["services"]["sim"] is False
        wait_for(lambda: [e for e in events if "sim failed" in e.message], 10, "event")
        assert (tmp_path / "logs" / "sim.log").read_text().count("no_such_scene") >= 3
    finally:
        launcher.shutdown()


@pytest.mark.service
def test_a_wedged_service_is_restarted(tmp_path):
    launcher = _launched(tmp_path, ["perception"], wedge_timeout=4.0)
    launcher.start()
    try:
        assert launcher.wait_healthy(60) == []
        child = launcher.children["perception"]
        first = child.process.pid
        wait_for(lambda: launcher.heartbeat_age("perception") is not None, 10, "a heartbeat")
        os.kill(first, signal.SIGSTOP)  # its loop and its session stop: no heartbeat
        wait_for(
            lambda: (launcher.poll(), child.process and child.process.pid != first)[1],
            30,
            "the restart",
        )
        assert child.restarts == 1 and child.exits == [-signal.SIGKILL]
        assert launcher.wait_healthy(60) == []
    finally:
        launcher.shutdown()


def _processes_with(text: str) -> list[int]:
    pids = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                cmdline = Path(f"/proc/{entry}/cmdline").read_bytes().decode(errors="replace")
            except OSError:
                continue
            if text in cmdline:
                pids.append(int(entry))
    return pids


@pytest.mark.service
def test_kill_9_of_the_launcher_leaves_no_service_behind_and_one_stack_per_data_dir(tmp_path):
    endpoint = free_endpoint()
    argv = [
        sys.executable,
        "-m",
        "services",
        "up",
        "--endpoint",
        endpoint,
        "--services",
        "perception,state_validator",
        "--timeout",
        "60",
    ]
    env = {**os.environ, "SMMP_DATA_DIR": str(tmp_path)}
    up = subprocess.Popen(argv, cwd=REPO_ROOT, env=env, stderr=subprocess.PIPE, text=True)
    try:
        wait_for(lambda: len(_processes_with(endpoint)) >= 3, 60, "the launcher's children")
        second = subprocess.run(
            [*argv[:5], free_endpoint(), *argv[6:]],
            env=env,
            capture_output=True,
            text=True,
            timeout=60,
        )
        assert second.returncode != 0 and "already runs" in second.stderr
        children = [p for p in _processes_with(endpoint) if p != up.pid]
        assert children
        up.kill()
        up.wait(10)
        wait_for(lambda: not _processes_with(endpoint), 20, "every service to exit")
    finally:
        for pid in _processes_with(endpoint):
            os.kill(pid, signal.SIGKILL)


@pytest.mark.service
def test_with_credentials_only_the_stacks_services_reach_the_bus(tmp_path):
    launcher = Launcher(
        services=["perception"],
        endpoint=free_endpoint(),
        env={
            "SMMP_DATA_DIR": str(tmp_path),
            "SMMP_ZENOH_USER": "smmp",
            "SMMP_ZENOH_PASSWORD": "a-long-random-secret",
        },
    )
    launcher.start()
    try:
        assert launcher.wait_healthy(60) == []  # the services authenticated
        assert oct((tmp_path / "zenoh-credentials").stat().st_mode & 0o777) == "0o600"
        for user, password in ((None, None), ("smmp", "guessed")):
            settings = BusSettings(connect=[launcher.endpoint], user=user, password=password)
            with pytest.raises(BusError):  # refused at connect: it cannot publish a command
                Bus(settings, "intruder")
        settings = BusSettings(
            connect=[launcher.endpoint], user="smmp", password="a-long-random-secret"
        )
        with Bus(settings, "operator") as bus:
            assert bus.alive("perception")
    finally:
        launcher.shutdown()
