"""The typed Zenoh bus: the only module of the project that imports ``zenoh``.

Payloads are the JSON of :class:`schemas.Message` models; the encoding is
``application/json;<schema name>/<version>``. Anything that arrives is validated against the
model the receiver declared; a payload that does not validate is counted and logged and never
reaches the service's callback.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Generic, TypeVar

import zenoh
from pydantic import ValidationError

from schemas import Message
from services.settings import BusSettings
from services.topics import Service, Topic, alive

__all__ = [
    "Bus",
    "BusError",
    "BusStats",
    "BusTimeout",
    "Latest",
    "RemoteError",
    "Responder",
    "Router",
]

log = logging.getLogger("smmp.bus")
M = TypeVar("M", bound=Message)
R = TypeVar("R", bound=Message)


class BusError(RuntimeError):
    """Base of the bus's errors."""


class BusTimeout(BusError):
    """No reply arrived before the timeout."""

    def __init__(self, key: str, timeout: float) -> None:
        super().__init__(f"no reply on {key!r} within {timeout:.2f} s")
        self.key, self.timeout = key, timeout


class RemoteError(BusError):
    """The queryable answered with an error."""

    def __init__(self, key: str, message: str) -> None:
        super().__init__(f"{key!r} answered an error: {message}")
        self.key, self.message = key, message


@dataclass
class BusStats:
    received: int = 0
    published: int = 0
    invalid: int = 0
    callback_errors: int = 0
    last_invalid: str | None = None
    _lock: threading.Lock = field(default_factory=threading.Lock, repr=False)

    def count_invalid(self, key: str, why: str) -> None:
        with self._lock:
            self.invalid += 1
            self.last_invalid = f"{key}: {why}"
            n = self.invalid
        if n <= 10 or n % 100 == 0:
            log.warning("invalid payload #%d on %s: %s", n, key, why)


def _config(settings: BusSettings) -> zenoh.Config:
    import json

    conf = zenoh.Config()
    conf.insert_json5("mode", json.dumps(settings.mode))
    if settings.connect and settings.mode != "router":
        conf.insert_json5("connect/endpoints", json.dumps(settings.connect))
    if settings.listen:
        conf.insert_json5("listen/endpoints", json.dumps(settings.listen))
    conf.insert_json5("scouting/multicast/enabled", json.dumps(settings.multicast_scouting))
    if settings.user and settings.password:
        conf.insert_json5("transport/auth/usrpwd/user", json.dumps(settings.user))
        secret = settings.password.get_secret_value()
        conf.insert_json5("transport/auth/usrpwd/password", json.dumps(secret))
    if settings.credentials_file is not None and settings.mode == "router":
        path = json.dumps(str(settings.credentials_file))
        conf.insert_json5("transport/auth/usrpwd/dictionary_file", path)
    return conf


def _encoding(model: type[Message]) -> zenoh.Encoding:
    return zenoh.Encoding.APPLICATION_JSON.with_schema(model.schema_id())


def _schema_of(encoding: zenoh.Encoding) -> str | None:
    text = str(encoding)
    return text.split(";", 1)[1] if ";" in text else None


class Latest(Generic[M]):
    """The newest sample of a topic (``Bus.latest``), decoded when taken."""

    def __init__(self, sub: zenoh.Subscriber, model: type[M], stats: BusStats) -> None:
        self._sub, self._model, self._stats = sub, model, stats

    def take(self) -> M | None:
        """The newest valid sample since the last take; None if none arrived (an invalid one
        is counted and dropped, as a subscriber's)."""
        sample = self._sub.try_recv()
        if sample is None:
            return None
        self._stats.received += 1
        try:
            return _decode(self._model, sample.payload.to_bytes(), sample.encoding)
        except (ValidationError, ValueError) as exc:
            self._stats.count_invalid(str(sample.key_expr), _short(exc))
            return None


def _decode(model: type[M], payload: bytes, encoding: zenoh.Encoding | None) -> M:
    if encoding is not None:
        claimed = _schema_of(encoding)
        if claimed is not None and claimed != model.schema_id():
            raise ValueError(f"encoding names schema {claimed!r}, expected {model.schema_id()!r}")
    return model.model_validate_json(payload)


def _close_with_timeout(closer: Callable[[], Any], timeout: float, what: str) -> None:
    done = threading.Event()

    def run() -> None:
        try:
            closer()
        except Exception as exc:  # closing is best effort; a dead router must not hang us
            log.debug("closing %s: %s", what, exc)
        finally:
            done.set()

    threading.Thread(target=run, name=f"close-{what}", daemon=True).start()
    if not done.wait(timeout):
        log.warning("closing %s took more than %.1f s; abandoned", what, timeout)


class Publisher(Generic[M]):
    """Publishes one model on one key."""

    def __init__(self, bus: Bus, key: str, model: type[M], express: bool, lossless: bool) -> None:
        self.key, self.model, self._bus = key, model, bus
        self._pub = bus.session.declare_publisher(
            key,
            encoding=_encoding(model),
            express=express,
            congestion_control=(
                zenoh.CongestionControl.BLOCK if lossless else zenoh.CongestionControl.DROP
            ),
            reliability=zenoh.Reliability.RELIABLE,
        )

    @property
    def lossless(self) -> bool:
        """Whether zenoh blocks rather than drops this publisher's samples under congestion."""
        return self._pub.congestion_control == zenoh.CongestionControl.BLOCK

    def put(self, message: M) -> None:
        if not isinstance(message, self.model):
            raise TypeError(f"{self.key} carries {self.model.__name__}, not {type(message)}")
        self._pub.put(message.to_json_bytes())
        self._bus.stats.published += 1


class Responder:
    """Answers one query, now or later from any thread (a long plan must not block the bus)."""

    def __init__(self, query: zenoh.Query, key: str) -> None:
        self._query, self._key, self._done = query, key, False
        self._lock = threading.Lock()

    def reply(self, message: Message) -> None:
        with self._lock:
            if self._done:
                return
            self._done = True
            self._query.reply(self._key, message.to_json_bytes(), encoding=_encoding(type(message)))
            self._query.drop()

    def error(self, text: str) -> None:
        with self._lock:
            if self._done:
                return
            self._done = True
            self._query.reply_err(text.encode(), encoding=zenoh.Encoding.TEXT_PLAIN)
            self._query.drop()


class Bus:
    """A Zenoh session with typed publish, subscribe, queryable, query and liveliness."""

    def __init__(self, settings: BusSettings | None = None, name: str = "anonymous") -> None:
        self.settings = settings or BusSettings()
        self.name = name
        self.root = self.settings.root
        self.stats = BusStats()
        try:
            self.session = zenoh.open(_config(self.settings))
        except zenoh.ZError as exc:  # no router there, or it refused our credentials
            where = ", ".join(self.settings.connect) or "the network"
            raise BusError(f"{name} cannot join the bus at {where}: {exc}") from None
        self._entities: list[Any] = []
        self._closed = False

    def key(self, *parts: str) -> str:
        return "/".join([self.root, *parts])

    # --- publish / subscribe -------------------------------------------------------------
    def publisher(self, topic: Topic[M], lockstep: bool = False) -> Publisher[M]:
        """A publisher of ``topic``, delivered as the topic table says: a lossless sample is
        never dropped when a queue on the way is full (the put waits), for commands, results
        and the lockstep handshake (``lockstep``: the clock of the run). Otherwise zenoh may
        drop a sample under congestion, which suits streams whose newest sample supersedes
        the last (a slow subscriber once lost an ExecuteAction that way, behind 200 Hz
        tracked states)."""
        pub = Publisher(
            self, self.key(topic.key), topic.model, topic.express, topic.lossless(lockstep)
        )
        self._entities.append(pub._pub)
        return pub

    def subscribe(self, topic: Topic[M], callback: Callable[[M], None]) -> zenoh.Subscriber:
        """``callback(message)`` on the bus's thread for each valid sample of ``topic`` (its
        key may hold a ``*``); an invalid one is counted and dropped."""
        model = topic.model

        def on_sample(sample: zenoh.Sample) -> None:
            self.stats.received += 1
            try:
                message = _decode(model, sample.payload.to_bytes(), sample.encoding)
            except (ValidationError, ValueError) as exc:
                self.stats.count_invalid(str(sample.key_expr), _short(exc))
                return
            try:
                callback(message)
            except Exception:
                self.stats.callback_errors += 1
                log.exception("subscriber callback on %s failed", sample.key_expr)

        sub = self.session.declare_subscriber(self.key(topic.key), on_sample)
        self._entities.append(sub)
        return sub

    def latest(self, topic: Topic[M]) -> Latest[M]:
        """The newest sample of ``topic``, read when its consumer asks (``Latest.take``).

        zenoh keeps only the newest sample (a ring of one), so a consumer slower than the
        stream never falls behind it: with a callback per sample, a 20 Hz controller starved of
        CPU decoded a 200 Hz stream in order and acted on states seconds old (traced across
        hosts), as the samples waited in the sockets' buffers."""
        sub = self.session.declare_subscriber(self.key(topic.key), zenoh.handlers.RingChannel(1))
        self._entities.append(sub)
        return Latest(sub, topic.model, self.stats)

    def subscribe_raw(
        self, key_expr: str, callback: Callable[[str, bytes, str | None], None]
    ) -> zenoh.Subscriber:
        """Every sample under ``key_expr`` as (key, JSON bytes, schema id or None): for the
        recorder, which validates against whichever model the encoding names."""

        def on_sample(sample: zenoh.Sample) -> None:
            self.stats.received += 1
            try:
                callback(
                    str(sample.key_expr), sample.payload.to_bytes(), _schema_of(sample.encoding)
                )
            except Exception:
                self.stats.callback_errors += 1
                log.exception("raw subscriber on %s failed", sample.key_expr)

        sub = self.session.declare_subscriber(key_expr, on_sample)
        self._entities.append(sub)
        return sub

    # --- queries -------------------------------------------------------------------------
    def queryable(
        self, service: Service[M, Any], handler: Callable[[M, Responder], None]
    ) -> zenoh.Queryable:
        """``handler(request, responder)`` answers through the responder, now or later."""
        key, request_model = self.key(service.key), service.request

        def on_query(query: zenoh.Query) -> None:
            responder = Responder(query, key)
            raw = query.payload.to_bytes() if query.payload is not None else b""
            try:
                request = _decode(request_model, raw, query.encoding)
            except (ValidationError, ValueError) as exc:
                why = _short(exc)
                self.stats.count_invalid(key, why)
                responder.error(f"invalid {request_model.schema_id()}: {why}")
                return
            try:
                handler(request, responder)
            except Exception as exc:
                self.stats.callback_errors += 1
                log.exception("queryable %s failed", key)
                responder.error(f"{type(exc).__name__}: {exc}")

        qbl = self.session.declare_queryable(key, on_query)
        self._entities.append(qbl)
        return qbl

    def query(self, service: Service[Any, R], request: Message, timeout: float = 5.0) -> R:
        """Send ``request`` and return the first valid reply; raise on timeout or error."""
        if not isinstance(request, service.request):
            raise TypeError(f"{service.key} takes {service.request.__name__}, not {request}")
        key, reply_model = self.key(service.key), service.reply
        replies = self.session.get(
            key,
            payload=request.to_json_bytes(),
            encoding=_encoding(type(request)),
            timeout=timeout,
        )
        errors = []
        for reply in replies:
            if reply.ok is not None:
                try:
                    return _decode(reply_model, reply.ok.payload.to_bytes(), reply.ok.encoding)
                except (ValidationError, ValueError) as exc:
                    self.stats.count_invalid(key, _short(exc))
                    errors.append(f"invalid reply: {_short(exc)}")
            else:
                errors.append(reply.err.payload.to_string())
        if errors:
            raise RemoteError(key, "; ".join(errors))
        raise BusTimeout(key, timeout)

    # --- liveliness ----------------------------------------------------------------------
    def declare_token(self, service: str) -> zenoh.LivelinessToken:
        """``service``'s liveliness token: up while this session lives."""
        token = self.session.liveliness().declare_token(self.key(alive(service)))
        self._entities.append(token)
        return token

    def alive(self, service: str = "*", timeout: float = 1.0) -> list[str]:
        """Names of the services (matching ``service``, ``*`` for all) whose token is up."""
        prefix = self.key(alive(""))
        found = []
        for reply in self.session.liveliness().get(self.key(alive(service)), timeout=timeout):
            if reply.ok is not None:
                found.append(str(reply.ok.key_expr).removeprefix(prefix))
        return sorted(found)

    def token(self, key: str) -> zenoh.LivelinessToken:
        """A liveliness token at ``key`` (e.g. :func:`services.topics.clock_hold`), up until its
        ``undeclare()`` or the end of this session."""
        return self.session.liveliness().declare_token(self.key(key))

    def watch_liveliness(
        self,
        service: str,
        callback: Callable[[str, bool], None],
        keys: Callable[[str], str] | None = None,
    ) -> zenoh.Subscriber:
        """``callback(name, alive)`` when a matching service's token appears (True) or
        vanishes (False); the tokens already up are reported at once. ``keys`` maps a name to
        its token's key: a service's liveliness by default."""
        keys = keys or alive
        prefix = self.key(keys(""))

        def on_sample(sample: zenoh.Sample) -> None:
            try:
                name = str(sample.key_expr).removeprefix(prefix)
                callback(name, sample.kind == zenoh.SampleKind.PUT)
            except Exception:
                log.exception("liveliness callback failed")

        sub = self.session.liveliness().declare_subscriber(
            self.key(keys(service)), on_sample, history=True
        )
        self._entities.append(sub)
        return sub

    # --- shutdown ------------------------------------------------------------------------
    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        deadline = time.monotonic() + self.settings.close_timeout
        for entity in reversed(self._entities):
            remaining = max(0.1, deadline - time.monotonic())
            _close_with_timeout(entity.undeclare, min(0.5, remaining), type(entity).__name__)
        self._entities.clear()
        _close_with_timeout(self.session.close, max(0.2, deadline - time.monotonic()), "session")

    def __enter__(self) -> Bus:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class Router:
    """A Zenoh router in this process (the PyPI wheel runs ``mode: router``)."""

    def __init__(
        self, listen: list[str], root: str = "smmp", credentials_file: Path | None = None
    ) -> None:
        """``credentials_file``: admit only sessions with a user and password listed there."""
        settings = BusSettings(
            mode="router", listen=listen, connect=[], root=root, credentials_file=credentials_file
        )
        self.bus = Bus(settings, "router")
        self.listen = listen

    def close(self) -> None:
        self.bus.close()


def _short(exc: Exception) -> str:
    if isinstance(exc, ValidationError):
        parts = []
        for err in exc.errors()[:3]:
            loc = ".".join(str(p) for p in err["loc"]) or "<root>"
            parts.append(f"{loc}: {err['msg']}")
        return "; ".join(parts)
    return str(exc)
