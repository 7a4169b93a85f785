"""The service base: a node is a loop over typed events (after dora-rs).

**The concurrency rule.** A handler runs on the node's own loop thread, one at a time, unless
it is declared with :func:`on_bus_thread`: then it runs on zenoh's callback thread, at the
same time as the loop, and must guard what it shares with a lock. Only latches (store the
newest value, wake a waiter) and queryables that hand their work to a thread of their own and
answer later are declared so. The declaration is on the handler, where its thread safety is
decided; :meth:`Node.subscribe` and :meth:`Node.queryable` read it, so no call site can
choose differently.

A node gets, for free: ``python -m services.<name> --help``, settings from the environment
and flags, logging, a liveliness token, periodic health reports, and a graceful stop on
SIGTERM or Ctrl-C.
"""

from __future__ import annotations

import argparse
import logging
import os
import queue
import signal
import sys
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, ClassVar, TypeVar

from schemas import Event, Health, Message
from schemas.events import EventKind
from services import topics
from services.bus import Bus, Publisher, Responder
from services.core.threads import single_threaded_numerics
from services.settings import BusSettings, ServiceSettings
from services.topics import Service, Topic

__all__ = ["Node", "on_bus_thread", "run_node", "runs_on_bus_thread"]

M = TypeVar("M", bound=Message)
H = TypeVar("H", bound=Callable[..., Any])
log = logging.getLogger("smmp.node")


def on_bus_thread(handler: H) -> H:
    """Declare that ``handler`` runs on the bus's callback thread, concurrently with the
    node's loop (see the module's concurrency rule)."""
    handler.__smmp_bus_thread__ = True  # type: ignore[attr-defined]
    return handler


def runs_on_bus_thread(handler: Callable[..., Any]) -> bool:
    """Whether ``handler`` (a function or a bound method) was declared :func:`on_bus_thread`."""
    return bool(getattr(getattr(handler, "__func__", handler), "__smmp_bus_thread__", False))


@dataclass(order=True)
class _Timer:
    due: float
    period: float = field(compare=False)
    handler: Callable[[], None] = field(compare=False)


class Node:
    """Base of every service. Subclasses set ``name`` and implement :meth:`setup`."""

    name: ClassVar[str] = "node"
    description: ClassVar[str] = ""

    def __init__(
        self,
        settings: ServiceSettings | None = None,
        bus_settings: BusSettings | None = None,
        options: argparse.Namespace | None = None,
    ) -> None:
        self.settings = settings or ServiceSettings()
        self.bus_settings = bus_settings or BusSettings()
        self.options = options or argparse.Namespace()
        self.log = logging.getLogger(f"smmp.{self.name}")
        self._events: queue.Queue[tuple[Callable[..., None], tuple[Any, ...]]] = queue.Queue()
        self._timers: list[_Timer] = []
        self._stop = threading.Event()
        self._stop_requested = False  # by a signal handler, see request_stop
        self._started = time.monotonic()
        self.status: str = "starting"
        self.detail: dict[str, Any] = {}
        self.bus: Bus | None = None
        self._event_pub: Publisher[Event] | None = None
        self.sim_time = 0.0

    # --- for subclasses ------------------------------------------------------------------
    @classmethod
    def add_arguments(cls, parser: argparse.ArgumentParser) -> None:
        """Service-specific flags."""

    def setup(self) -> None:
        """Declare subscriptions, publishers, queryables and timers."""

    def teardown(self) -> None:
        """Release what setup took (the bus is closed after this)."""

    # --- wiring (call from setup) --------------------------------------------------------
    def key(self, relative: str) -> str:
        assert self.bus is not None
        return self.bus.key(relative)

    def publisher(self, topic: Topic[M]) -> Publisher[M]:
        """A publisher of ``topic``, delivered as the topic table says for this run's clock."""
        assert self.bus is not None
        return self.bus.publisher(topic, lockstep=self.lockstep)

    @property
    def lockstep(self) -> bool:
        """In lockstep a lost tick, state or command stalls the loop: its streams are lossless."""
        return self.settings.clock == "lockstep"

    def subscribe(self, topic: Topic[M], handler: Callable[[M], None]) -> None:
        """``handler(message)`` for each sample of ``topic``, on the loop thread unless it is
        declared :func:`on_bus_thread`."""
        assert self.bus is not None
        if runs_on_bus_thread(handler):
            self.bus.subscribe(topic, handler)
        else:
            self.bus.subscribe(topic, lambda m: self._events.put((handler, (m,))))

    def queryable(self, service: Service[M, Any], handler: Callable[[M, Responder], None]) -> None:
        """``handler(request, responder)``, on the loop thread unless declared
        :func:`on_bus_thread`; it may answer later, from any thread."""
        assert self.bus is not None
        if runs_on_bus_thread(handler):
            self.bus.queryable(service, handler)
        else:
            self.bus.queryable(service, lambda r, resp: self._events.put((handler, (r, resp))))

    def every(self, period: float, handler: Callable[[], None]) -> None:
        self._timers.append(_Timer(time.monotonic() + period, period, handler))

    def call_soon(self, handler: Callable[..., None], *args: Any) -> None:
        """Run ``handler(*args)`` on the loop thread (safe from any thread)."""
        self._events.put((handler, args))

    def emit(self, kind: EventKind, message: str, goal_id: str | None = None, **data: Any) -> None:
        if self._event_pub is None:
            return
        self._event_pub.put(
            Event(
                kind=kind,
                source=self.name,
                message=message,
                stamp=self.sim_time,
                wall_time=time.time(),
                goal_id=goal_id,
                data=data,
            )
        )

    # --- lifecycle -----------------------------------------------------------------------
    def stop(self) -> None:
        self._stop.set()
        self._events.put((lambda: None, ()))

    def request_stop(self) -> None:
        """Stop, from a signal handler: a flag that the loop turns into :meth:`stop` within
        its 0.5 s poll. A handler runs on the main thread between two bytecodes, possibly
        inside the event queue's ``get``, holding its lock; :meth:`stop` from there waited on
        that lock for ever."""
        self._stop_requested = True

    @property
    def stopping(self) -> bool:
        return self._stop_requested or self._stop.is_set()

    def health(self) -> Health:
        invalid = self.bus.stats.invalid if self.bus else 0
        return Health(
            service=self.name,
            status=self.status,
            pid=os.getpid(),
            uptime=time.monotonic() - self._started,
            invalid_payloads=invalid,
            detail=dict(self.detail),
        )

    def run(self) -> None:
        self.bus = Bus(self.bus_settings, self.name)
        try:
            self._event_pub = self.publisher(topics.EVENTS)
            health_pub = self.publisher(topics.health(self.name))
            self.every(self.settings.health_period, lambda: health_pub.put(self.health()))
            self.setup()
            self.bus.declare_token(self.name)
            self.status = "ok"
            health_pub.put(self.health())
            self.log.info("%s up (pid %d)", self.name, os.getpid())
            self._loop()
        finally:
            self.status = "stopping"
            try:
                self.teardown()
            finally:
                self.bus.close()
                self.log.info("%s stopped", self.name)

    def _orphaned(self) -> bool:
        """Launched by a launcher that is gone (even by ``kill -9``): nobody supervises us."""
        parent = self.settings.parent_pid
        return parent is not None and os.getppid() != parent

    def _loop(self) -> None:
        while not self._stop.is_set():
            if self._stop_requested:
                self.log.info("signalled: stopping")
                self.stop()
                break
            if self._orphaned():
                self.log.warning(
                    "the launcher (pid %s) is gone: stopping", self.settings.parent_pid
                )
                break
            timeout = 0.5
            if self._timers:
                self._timers.sort()
                timeout = max(0.0, min(timeout, self._timers[0].due - time.monotonic()))
            try:
                handler, args = self._events.get(timeout=timeout)
                self._dispatch(handler, args)
            except queue.Empty:
                pass
            now = time.monotonic()
            for timer in self._timers:
                if timer.due <= now:
                    timer.due = max(timer.due + timer.period, now)
                    self._dispatch(timer.handler, ())

    def _dispatch(self, handler: Callable[..., None], args: tuple[Any, ...]) -> None:
        try:
            handler(*args)
        except Exception:
            # One bad message must not take the service down; it is logged with its trace.
            self.log.exception("handler %s failed", getattr(handler, "__name__", handler))
            self.detail["handler_errors"] = self.detail.get("handler_errors", 0) + 1


def _parser(cls: type[Node]) -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog=f"python -m services.{cls.name}",
        description=cls.description or cls.__doc__,
    )
    bus = parser.add_argument_group("bus (env SMMP_ZENOH_*)")
    bus.add_argument("--mode", choices=["client", "peer", "router"], help="Zenoh mode")
    bus.add_argument("--connect", action="append", help="router endpoint, e.g. tcp/127.0.0.1:7447")
    bus.add_argument("--listen", action="append", help="endpoint to listen on")
    bus.add_argument("--root", help="key expression root (default smmp)")
    run = parser.add_argument_group("run (env SMMP_*)")
    run.add_argument("--scene", help="scene name or YAML path (default household)")
    run.add_argument("--clock", choices=["lockstep", "realtime"], help="simulation clock mode")
    run.add_argument("--log-level", help="DEBUG, INFO, WARNING...")
    run.add_argument("--data-dir", help="where the service keeps files")
    cls.add_arguments(parser)
    return parser


def build_node(cls: type[Node], argv: list[str] | None = None) -> Node:
    args = _parser(cls).parse_args(argv)
    bus_over = {k: getattr(args, k) for k in ("mode", "connect", "listen", "root")}
    run_over = {k: getattr(args, k) for k in ("scene", "clock", "log_level", "data_dir")}
    bus_settings = BusSettings(**{k: v for k, v in bus_over.items() if v is not None})
    settings = ServiceSettings(**{k: v for k, v in run_over.items() if v is not None})
    return cls(settings, bus_settings, args)


def run_node(cls: type[Node], argv: list[str] | None = None) -> int:
    """Entry point of ``python -m services.<name>``."""
    single_threaded_numerics()
    node = build_node(cls, argv)
    logging.basicConfig(
        level=node.settings.log_level.upper(),
        format=f"%(asctime)s {cls.name} %(levelname)s %(name)s: %(message)s",
        stream=sys.stderr,
    )

    def on_signal(signum: int, _frame: object) -> None:
        node.request_stop()  # no logging here: a handler must take no lock

    signal.signal(signal.SIGTERM, on_signal)
    signal.signal(signal.SIGINT, on_signal)
    node.run()
    return 0
