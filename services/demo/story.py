"""Driving the system through its REST API as a user would: submit a goal, follow the events,
intervene when a condition holds. Shared by ``make demo``, the CLI and the end-to-end tests;
it speaks through :class:`services.client.Client`."""

from __future__ import annotations

import threading
from collections.abc import Callable
from dataclasses import dataclass, field

from schemas import Event, GoalStatusEvent, GoalView, StateView, StreamEvent
from services.client import ApiError, Client

__all__ = ["Story", "Trigger"]


@dataclass
class Trigger:
    """Do ``body`` (an intervention) while the ``occurrence``-th run of ``action`` goes on:
    once the goal's progress shows the robot moving in it, or ``delay`` s after it began."""

    action: str
    occurrence: int
    body: dict
    delay: float = 2.0
    done: bool = False
    armed_at: float | None = None


@dataclass
class Story:
    base_url: str
    printer: Callable[[str], None] = print
    token: str | None = None
    connect_timeout: float = 30.0
    events: list[StreamEvent] = field(default_factory=list)
    triggers: list[Trigger] = field(default_factory=list)
    runs: dict[str, int] = field(default_factory=dict)
    current: str | None = None
    interventions: list[dict] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.api = Client(self.base_url, token=self.token)
        self._stop = threading.Event()
        self._connected = threading.Event()
        self._lock = threading.Lock()
        self._thread = threading.Thread(target=self._listen, daemon=True)
        self._thread.start()
        # what happens after the goal is submitted must be seen: wait for the stream to open
        if not self._connected.wait(self.connect_timeout):
            raise TimeoutError(f"no event stream from {self.base_url}/v1/events")

    def _listen(self) -> None:
        with Client(self.base_url, token=self.token) as stream:
            for event in stream.events(stop=self._stop, on_connect=self._connected.set):
                self._on_event(event)

    def _on_event(self, event: StreamEvent) -> None:
        with self._lock:
            self.events.append(event)
        if isinstance(event, GoalStatusEvent):
            if self.current is not None:
                self._maybe_intervene(event)
            return
        self._tell(event)

    def _tell(self, event: Event) -> None:
        k = event.kind
        if k == "action_start":
            self.current = event.data.get("action")
            self.runs[self.current] = self.runs.get(self.current, 0) + 1
            self.printer(f"  [t={event.stamp:6.1f} s] action  {self.current} ...")
            for trig in self.triggers:
                if (
                    not trig.done
                    and trig.action == self.current
                    and self.runs[self.current] == trig.occurrence
                ):
                    threading.Timer(trig.delay, self._fire, args=(trig,)).start()
        elif k == "action_end":
            ok = "done" if event.data.get("success") else "FAILED"
            self.printer(f"  [t={event.stamp:6.1f} s] action  {event.data.get('action')} {ok}")
        elif k in ("plan", "replan", "intervention", "collision", "safe_stop", "warning"):
            self.printer(f"  [t={event.stamp:6.1f} s] {k:7s} {event.message}")

    def _maybe_intervene(self, status: GoalStatusEvent) -> None:
        for trig in self.triggers:
            if trig.done or self.current != trig.action:
                continue
            if self.runs.get(trig.action, 0) != trig.occurrence:
                continue
            # the second status of the action carries progress: the robot is moving
            if trig.armed_at is None:
                trig.armed_at = status.progress
                continue
            if status.progress <= trig.armed_at:
                continue
            self._fire(trig)

    def _fire(self, trig: Trigger) -> None:
        with self._lock:
            if trig.done:
                return
            trig.done = True
        threading.Thread(target=self._intervene, args=(trig.body,), daemon=True).start()

    def _intervene(self, body: dict) -> None:
        self.printer(f"  [human]        {body}")
        try:
            reply = self.api.intervene(body)
            record = {"body": body, "status": 200, "reply": reply.model_dump(mode="json")}
        except ApiError as err:
            record = {"body": body, "status": err.status, "reply": {"detail": err.detail}}
        self.interventions.append(record)

    # --- the user's side ------------------------------------------------------------------
    def submit(self, facts: list[str]) -> GoalView:
        return self.api.submit(facts)

    def wait(self, goal_id: str, timeout: float) -> GoalView:
        return self.api.wait(goal_id, timeout)

    def state(self) -> StateView:
        return self.api.state()

    def collisions(self) -> list[Event]:
        """The collision events seen so far."""
        with self._lock:
            return [e for e in self.events if isinstance(e, Event) and e.kind == "collision"]

    def close(self) -> None:
        self._stop.set()
        self.api.close()
