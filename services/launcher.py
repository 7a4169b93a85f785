"""The launcher: a Zenoh router on loopback and every service as its own supervised process.

``smmp up --scene household --clock lockstep`` starts the router in this process (the PyPI
wheel runs ``mode: router``), starts each service, waits until every liveliness token is up,
and supervises them:

- a service that dies is restarted with exponential backoff; ``crash_limit`` exits within
  ``crash_window`` s mark it **failed**: it is not restarted again, an event says so, and
  ``/healthz`` shows it down;
- a service whose loop stops reporting its health for ``wedge_timeout`` s (a hung handler, a
  SIGSTOP) is killed and restarted like a crash;
- every child's output goes to ``<log dir>/<name>.log`` (default ``<data dir>/logs``);
- children stop by themselves when the launcher is gone (even after ``kill -9``: each node
  watches its parent, ``SMMP_PARENT_PID``), and a lock keeps a second stack off the same
  data directory.

On Ctrl-C or SIGTERM it stops them all: SIGTERM first, SIGKILL for whatever outlives the grace
period.
"""

from __future__ import annotations

import contextlib
import fcntl
import logging
import os
import signal
import socket
import subprocess
import sys
import threading
import time
import uuid
from collections import deque
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO

from pydantic import SecretStr

from schemas import Event, Health
from services import topics
from services.bus import Bus, BusError, Router
from services.settings import BusSettings, default_data_dir

__all__ = ["SERVICES", "Launcher", "StackRunning", "free_endpoint"]

log = logging.getLogger("smmp.launcher")

SERVICES = topics.SERVICE_NAMES


JOIN_TIMEOUT = 30.0  # s to wait for a router on another host (it may be starting too)


def _join(settings: BusSettings, timeout: float) -> Bus:
    """A client session of the router, retried while the router is not up yet."""
    deadline = time.monotonic() + timeout
    while True:
        try:
            return Bus(settings, "launcher")
        except BusError as err:
            if time.monotonic() > deadline:
                raise BusError(
                    f"no router at {settings.connect} after {timeout:.0f} s: {err}"
                ) from None
            time.sleep(1.0)


def free_endpoint() -> str:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    return f"tcp/127.0.0.1:{port}"


class StackRunning(RuntimeError):
    """Another launcher holds the data directory's lock."""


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
    crashes: deque[float] = field(default_factory=deque)  # monotonic times of recent exits
    failed: bool = False
    heartbeat: tuple[int, float] | None = None  # (pid, monotonic time) of its last report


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
        crash_limit: int = 5,
        crash_window: float = 120.0,
        wedge_timeout: float = 20.0,
        own_router: bool = True,
    ) -> None:
        """``crash_limit`` exits within ``crash_window`` s mark a service failed;
        ``wedge_timeout`` s without a health report from its loop get it restarted.
        ``own_router``: start the router at ``endpoint``; else join the one there (the stack
        spread over several hosts, one router for all)."""
        self.endpoint = endpoint or "tcp/127.0.0.1:7447"
        self.own_router = own_router
        self.root = root
        self.env = {
            **os.environ,
            **(env or {}),
            "SMMP_ZENOH_MODE": "client",
            "PYTHONUNBUFFERED": "1",
            "SMMP_PARENT_PID": str(os.getpid()),
            "SMMP_RUN_ID": (env or {}).get("SMMP_RUN_ID") or uuid.uuid4().hex[:12],
        }
        self.data_dir = Path(self.env.get("SMMP_DATA_DIR") or default_data_dir())
        self.log_dir = log_dir or self.data_dir / "logs"
        self.max_backoff = max_backoff
        self.crash_limit, self.crash_window = crash_limit, crash_window
        self.wedge_timeout = wedge_timeout
        self._data_lock: IO[str] | None = None
        self._events = None  # the router's event publisher, from start()
        self.router: Router | None = None
        self.bus: Bus | None = None  # the router's own session, or a client of the router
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
        self._lock_data_dir()
        if self.own_router:
            self.router = Router(
                [self.endpoint], root=self.root, credentials_file=self._credentials()
            )
            log.info("zenoh router listening on %s", self.endpoint)
            bus = self.router.bus
        else:
            password = self.env.get("SMMP_ZENOH_PASSWORD")
            settings = BusSettings(
                mode="client",
                connect=[self.endpoint],
                root=self.root,
                user=self.env.get("SMMP_ZENOH_USER"),
                password=SecretStr(password) if password else None,
            )
            bus = _join(settings, JOIN_TIMEOUT)
            log.info("joined the zenoh router at %s", self.endpoint)
        self.bus = bus
        bus.subscribe(topics.health("*"), self._on_health)
        self._events = bus.publisher(topics.EVENTS)
        for child in self.children.values():
            self._spawn(child)

    def _credentials(self) -> Path | None:
        """With ``SMMP_ZENOH_USER`` and ``SMMP_ZENOH_PASSWORD`` set, the router admits only
        sessions that present them (the children inherit both): the router's credentials file,
        readable by this user alone."""
        user, password = self.env.get("SMMP_ZENOH_USER"), self.env.get("SMMP_ZENOH_PASSWORD")
        if not (user and password):
            return None
        path = self.data_dir / "zenoh-credentials"
        path.touch(mode=0o600, exist_ok=True)
        path.chmod(0o600)
        path.write_text(f"{user}:{password}\n")
        return path

    def _lock_data_dir(self) -> None:
        """One stack per data directory: two would run two planners on the same goals."""
        self.data_dir.mkdir(parents=True, exist_ok=True)
        handle = (self.data_dir / "stack.lock").open("a+")
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            handle.seek(0)
            holder = handle.read().strip() or "?"
            handle.close()
            raise StackRunning(
                f"a stack already runs on {self.data_dir} (launcher pid {holder})"
            ) from None
        handle.truncate(0)
        handle.write(str(os.getpid()))
        handle.flush()
        self._data_lock = handle  # held (and so locked) until this process ends

    def _on_health(self, health: Health) -> None:
        child = self.children.get(health.service)
        if child is not None:
            child.heartbeat = (health.pid, time.monotonic())

    def heartbeat_age(self, name: str) -> float | None:
        """s since the running process of ``name`` last reported (None: not yet)."""
        child = self.children[name]
        if child.heartbeat is None or child.process is None:
            return None
        pid, at = child.heartbeat
        return time.monotonic() - at if pid == child.process.pid else None

    def _spawn(self, child: _Child) -> None:
        self.log_dir.mkdir(parents=True, exist_ok=True)
        child.log_path = self.log_dir / f"{child.name}.log"
        with child.log_path.open("ab") as out:  # the child keeps its own descriptor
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
        assert self.bus is not None
        return self.bus.alive(timeout=1.0)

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
        """Restart what died or wedged, with exponential backoff; fail a crash loop."""
        with self._lock:
            if self._stopping:
                return
            now = time.monotonic()
            for child in self.children.values():
                age = self.heartbeat_age(child.name)
                if age is not None and age > self.wedge_timeout:
                    log.warning("%s sent no health report for %.0f s: killing it", child.name, age)
                    self._emit(f"{child.name} wedged (no health report for {age:.0f} s)")
                    self.kill(child.name)
                    child.process.wait(10)
                proc = child.process
                if proc is not None and proc.poll() is not None:
                    self._exited(child, proc.returncode, now)
                if child.process is None and not child.failed and now >= child.next_start:
                    self._spawn(child)

    def _exited(self, child: _Child, code: int, now: float) -> None:
        child.exits.append(code)
        child.process, child.heartbeat = None, None
        child.crashes.append(now)
        while child.crashes and now - child.crashes[0] > self.crash_window:
            child.crashes.popleft()
        if len(child.crashes) >= self.crash_limit:
            child.failed = True
            why = f"{len(child.crashes)} exits in {self.crash_window:.0f} s"
            log.error("%s failed: %s; not restarted (see %s)", child.name, why, child.log_path)
            self._emit(f"{child.name} failed: {why}; not restarted", exits=child.exits[-5:])
            return
        child.restarts += 1
        if now - child.started_at > 30.0:
            child.restarts = 1  # it ran well for a while: forget old failures
        delay = min(self.max_backoff, 0.5 * 2 ** (child.restarts - 1))
        child.next_start = now + delay
        log.warning(
            "%s exited with %s; restart #%d in %.1f s", child.name, code, child.restarts, delay
        )

    def _emit(self, message: str, **data: object) -> None:
        if self._events is None:
            return
        self._events.put(
            Event(
                kind="service", source="launcher", message=message, wall_time=time.time(), data=data
            )
        )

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
        elif self.bus is not None:
            self.bus.close()
        self.router = self.bus = None
        if self._data_lock is not None:
            self._data_lock.close()
            self._data_lock = None

    def __enter__(self) -> Launcher:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.shutdown()
