"""A typed Python client of the REST front door, the one the CLI, the demo and the tests use.

    from services.client import Client

    with Client("http://127.0.0.1:8080", token=None) as api:
        goal = api.submit(["(on tea_can tea_table)", "(closed cabinet)"])
        done = api.wait(goal.id, timeout=600)
        print(done.status, done.reason)

Every answer is a model of ``schemas.rest`` (or of the bus contract it forwards); a refusal
raises :class:`ApiError` with the HTTP status and the gateway's sentence. ``events()`` follows
``/v1/events`` and, when the connection drops, reconnects with ``Last-Event-ID`` so that no
event the gateway still remembers is lost or seen twice.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Iterator
from typing import Any

import httpx
from pydantic import TypeAdapter, ValidationError

from schemas import (
    GoalAccepted,
    GoalState,
    GoalView,
    HealthView,
    InterventionReply,
    StateView,
    StreamEvent,
)
from schemas.interventions import Intervention

__all__ = ["DEFAULT_URL", "ApiError", "Client"]

DEFAULT_URL = "http://127.0.0.1:8080"
FINISHED = (GoalState.succeeded, GoalState.failed)

_stream_event: TypeAdapter[StreamEvent] = TypeAdapter(StreamEvent)
_intervention: TypeAdapter[Intervention] = TypeAdapter(Intervention)


class ApiError(RuntimeError):
    """The gateway refused a request: ``status`` is the HTTP status, ``detail`` its reason."""

    def __init__(self, status: int, detail: str, method: str = "", path: str = "") -> None:
        super().__init__(f"{method} {path}: {status} {detail}".strip())
        self.status, self.detail, self.method, self.path = status, detail, method, path


class Client:
    """The REST API of one gateway. ``token``: the bearer token, where the gateway asks one."""

    def __init__(
        self, url: str = DEFAULT_URL, token: str | None = None, timeout: float = 30.0
    ) -> None:
        self.url = url.rstrip("/")
        self.headers = {"Authorization": f"Bearer {token}"} if token else {}
        self.http = httpx.Client(base_url=self.url, timeout=timeout, headers=self.headers)
        self.last_event_id: str | None = None
        self.unreadable_events = 0  # events of a kind this client does not know, skipped

    # --- plumbing ------------------------------------------------------------------------
    def _call(self, method: str, path: str, ok: int = 200, **kwargs: Any) -> Any:
        resp = self.http.request(method, path, **kwargs)
        if resp.status_code != ok:
            try:
                detail = resp.json().get("detail", resp.text)
            except ValueError:
                detail = resp.text
            raise ApiError(resp.status_code, str(detail), method, path)
        return resp.json()

    def close(self) -> None:
        self.http.close()

    def __enter__(self) -> Client:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # --- goals ---------------------------------------------------------------------------
    def submit(self, facts: list[str]) -> GoalView:
        """Submit a goal (PDDL facts, e.g. ``"(on tea_can tea_table)"``); its first view."""
        accepted = GoalAccepted.model_validate(
            self._call("POST", "/v1/goals", ok=202, json={"facts": list(facts)})
        )
        return self.goal(accepted.id)

    def goal(self, goal_id: str) -> GoalView:
        """A goal's status, plans (with each replan's reason), current action and progress."""
        return GoalView.model_validate(self._call("GET", f"/v1/goals/{goal_id}"))

    def wait(
        self,
        goal_id: str,
        timeout: float | None = None,
        poll: float = 0.5,
        on_update: Callable[[GoalView], None] | None = None,
    ) -> GoalView:
        """Block until the goal succeeded or failed (``timeout`` in wall s, None: forever).

        ``on_update`` sees every view polled on the way. Raises ``TimeoutError``."""
        deadline = None if timeout is None else time.monotonic() + timeout
        while True:
            view = self.goal(goal_id)
            if on_update is not None:
                on_update(view)
            if view.status in FINISHED:
                return view
            if deadline is not None and time.monotonic() > deadline:
                raise TimeoutError(f"goal {goal_id} did not finish within {timeout:.0f} s")
            time.sleep(poll)

    # --- the world -----------------------------------------------------------------------
    def intervene(self, intervention: Intervention | dict[str, Any]) -> InterventionReply:
        """Change the world as a person would (move an object, set a joint, add or remove a
        pedestrian). A dict is validated as the typed union first."""
        model = _intervention.validate_python(intervention)
        body = model.model_dump(mode="json", exclude_none=True)
        return InterventionReply.model_validate(self._call("POST", "/v1/interventions", json=body))

    def state(self) -> StateView:
        """Tracked poses, the robot, pedestrians and the current facts."""
        return StateView.model_validate(self._call("GET", "/v1/state"))

    def health(self) -> HealthView:
        """Which services are up. A 503 (some are down) is an answer here, not an error."""
        resp = self.http.get("/healthz")
        if resp.status_code not in (200, 503):
            raise ApiError(resp.status_code, resp.text, "GET", "/healthz")
        return HealthView.model_validate(resp.json())

    # --- events --------------------------------------------------------------------------
    def events(
        self,
        last_event_id: str | None = None,
        stop: threading.Event | None = None,
        reconnect_delay: float = 0.5,
        on_connect: Callable[[], None] | None = None,
    ) -> Iterator[StreamEvent]:
        """Follow ``/v1/events`` until ``stop`` is set, reconnecting with ``Last-Event-ID``.

        ``last_event_id`` resumes after an event seen earlier (``self.last_event_id`` holds
        the newest one seen). ``on_connect`` runs each time the stream is open."""
        self.last_event_id = last_event_id or self.last_event_id
        stop = stop or threading.Event()
        while not stop.is_set():
            headers = {"Last-Event-ID": self.last_event_id} if self.last_event_id else {}
            try:
                with self.http.stream("GET", "/v1/events", headers=headers, timeout=None) as resp:
                    if resp.status_code != 200:
                        raise ApiError(resp.status_code, resp.read().decode(), "GET", "/v1/events")
                    if on_connect is not None:
                        on_connect()
                    yield from self._parse(resp.iter_lines(), stop)
            except httpx.HTTPError:
                pass  # the gateway went away or restarted: resume where we were
            stop.wait(reconnect_delay)

    def _parse(self, lines: Iterator[str], stop: threading.Event) -> Iterator[StreamEvent]:
        """The SSE wire format: ``id:``/``event:``/``data:`` fields, a blank line ends one."""
        event_id, data = None, []
        for line in lines:
            if stop.is_set():
                return
            if not line:
                if event_id is not None:
                    self.last_event_id = event_id  # seen, read or not: never asked for again
                if data:
                    try:
                        yield _stream_event.validate_json("\n".join(data))
                    except ValidationError:
                        # a newer gateway's kind of event: skip it, keep following the stream
                        self.unreadable_events += 1
                event_id, data = None, []
            elif line.startswith(":"):
                continue
            else:
                field, _, value = line.partition(":")
                value = value.removeprefix(" ")
                if field == "id":
                    event_id = value
                elif field == "data":
                    data.append(value)
