"""The launcher: a Zenoh router on loopback and every service as its own supervised process.

``python -m services up --scene household --clock lockstep`` starts the router in this process
(the PyPI wheel runs ``mode: router``), starts each service, waits until every liveliness token
is up, restarts a service that dies (exponential backoff, logged), and on Ctrl-C or SIGTERM
stops them all: SIGTERM first, SIGKILL for whatever outlives the grace period.
"""

from __future__ import annotations

import contextlib
import logging
import os
import signal
import socket
import subprocess
import sys
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

from services import topics
from services.bus import Router

__all__ = ["SERVICES", "Launcher", "free_endpoint"]

log = logging.getLogger("smmp.launcher")

SERVICES = (
    "sim",
    "perception",
    "state_validator",
    "task_planner",
    "motion_planner",
    "mpc",
    "gateway",
    "recorder",
)


def free_endpoint() -> str:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    return f"tcp/127.0.0.1:{port}"


@dataclass
class _Child:
    name: str
    argv: list[str]
    process: subprocess.Popen | None = None
    restarts: int = 0
    next_start: float = 0.0
    started_at: float = 0.0
    log_path: Path | None = None
    exits: list[int] = field(default_factory=list)


class Launcher:
    """Starts, watches and stops the router and the services."""

    def __init__(
        self,
        services: tuple[str, ...] | list[str] = SERVICES,
        scene: str = "household",
        clock: str = "lockstep",
        endpoint: str | None = None,
        extra_args: dict[str, list[str]] | None = None,
        env: dict[str, str] | None = None,
        log_dir: Path | None = None,
        root: str = "smmp",
        max_backoff: float = 10.0,
    ) -> None:
        self.endpoint = endpoint or "tcp/127.0.0.1:7447"
        self.root = root
        self.env = {
            **os.environ,
            **(env or {}),
            "SMMP_ZENOH_MODE": "client",
            "PYTHONUNBUFFERED": "1",
        }
        self.log_dir = log_dir
        self.max_backoff = max_backoff
        self.router: Router | None = None
        self._lock = threading.Lock()
        self._stopping = False
        self.children: dict[str, _Child] = {}
        for name in services:
            argv = [
                sys.executable,
                "-m",
                f"services.{name}",
                "--connect",
                self.endpoint,
                "--scene",
                scene,
                "--clock",
                clock,
                "--root",
                root,
                *(extra_args or {}).get(name, []),
            ]
            self.children[name] = _Child(name, argv)

    # --- lifecycle -----------------------------------------------------------------------
    def start(self) -> None:
        self.router = Router([self.endpoint], root=self.root)
        log.info("zenoh router listening on %s", self.endpoint)
        for child in self.children.values():
            self._spawn(child)

    def _spawn(self, child: _Child) -> None:
        out = subprocess.DEVNULL
        if self.log_dir is not None:
            self.log_dir.mkdir(parents=True, exist_ok=True)
            child.log_path = self.log_dir / f"{child.name}.log"
            out = child.log_path.open("ab")
        child.process = subprocess.Popen(
            child.argv,
            env=self.env,
            stdout=out,
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )
        child.started_at = time.monotonic()
        log.info("started %s (pid %d)", child.name, child.process.pid)

    def alive(self) -> list[str]:
        """Names of the services whose liveliness token is up."""
        assert self.router is not None
        prefix = f"{self.root}/{topics.ALIVE}/"
        keys = self.router.bus.alive(f"{prefix}*", timeout=1.0)
        return sorted(k[len(prefix) :] for k in keys)

    def wait_healthy(self, timeout: float = 60.0, names: list[str] | None = None) -> list[str]:
        """Block until every (named) service's token is up; return those still missing."""
        wanted = set(names or self.children)
        deadline = time.monotonic() + timeout
        missing = wanted
        while time.monotonic() < deadline:
            self.poll()
            missing = wanted - set(self.alive())
            if not missing:
                return []
            time.sleep(0.2)
        return sorted(missing)

    def poll(self) -> None:
        """Restart any service that died, with exponential backoff."""
        with self._lock:
            if self._stopping:
                return
            now = time.monotonic()
            for child in self.children.values():
                proc = child.process
                if proc is not None and proc.poll() is not None:
                    child.exits.append(proc.returncode)
                    child.restarts += 1
                    if now - child.started_at > 30.0:
                        child.restarts = 1  # it ran well for a while: forget old failures
                    delay = min(self.max_backoff, 0.5 * 2 ** (child.restarts - 1))
                    child.next_start = now + delay
                    child.process = None
                    log.warning(
                        "%s exited with %s; restart #%d in %.1f s",
                        child.name,
                        proc.returncode,
                        child.restarts,
                        delay,
                    )
                if child.process is None and now >= child.next_start:
                    self._spawn(child)

    def kill(self, name: str, sig: int = signal.SIGKILL) -> None:
        """Kill one service (tests use this to prove restarts)."""
        proc = self.children[name].process
        if proc is not None and proc.poll() is None:
            os.killpg(proc.pid, sig)

    def supervise(self, stop: threading.Event) -> None:
        while not stop.wait(0.25):
            self.poll()

    def shutdown(self, grace: float = 8.0) -> None:
        with self._lock:
            self._stopping = True
        procs = [c.process for c in self.children.values() if c.process is not None]
        for proc in procs:
            if proc.poll() is None:
                with contextlib.suppress(ProcessLookupError):
                    os.killpg(proc.pid, signal.SIGTERM)
        deadline = time.monotonic() + grace
        for proc in procs:
            try:
                proc.wait(timeout=max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                log.warning("pid %d ignored SIGTERM; killing", proc.pid)
                with contextlib.suppress(ProcessLookupError):
                    os.killpg(proc.pid, signal.SIGKILL)
                proc.wait(timeout=5)
        if self.router is not None:
            self.router.close()
            self.router = None

    def __enter__(self) -> Launcher:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.shutdown()
