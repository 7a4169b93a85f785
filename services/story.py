"""Driving the system through its REST API as a user would: submit a goal, follow the events,
intervene when a condition holds. Shared by ``make demo``, the CLI and the end-to-end tests."""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import httpx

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
    events: list[dict] = field(default_factory=list)
    triggers: list[Trigger] = field(default_factory=list)
    runs: dict[str, int] = field(default_factory=dict)
    current: str | None = None
    interventions: list[dict] = field(default_factory=list)

    def __post_init__(self) -> None:
        headers = {"Authorization": f"Bearer {self.token}"} if self.token else {}
        self.client = httpx.Client(base_url=self.base_url, timeout=30.0, headers=headers)
        self._stop = threading.Event()
        self._lock = threading.Lock()
        self._thread = threading.Thread(target=self._listen, daemon=True)
        self._thread.start()

    def _listen(self) -> None:
        while not self._stop.is_set():
            try:
                with httpx.stream("GET", f"{self.base_url}/v1/events", timeout=None) as resp:
                    kind = None
                    for line in resp.iter_lines():
                        if self._stop.is_set():
                            return
                        if line.startswith("event:"):
                            kind = line[6:].strip()
                        elif line.startswith("data:"):
                            self._on_event(kind, json.loads(line[5:]))
            except httpx.HTTPError:
                time.sleep(0.5)

    def _on_event(self, kind: str | None, event: dict) -> None:
        with self._lock:
            self.events.append(event)
        k = event.get("kind")
        if k == "action_start":
            self.current = event["data"].get("action")
            self.runs[self.current] = self.runs.get(self.current, 0) + 1
            self.printer(f"  [t={event['stamp']:6.1f} s] action  {self.current} ...")
            for trig in self.triggers:
                if (
                    not trig.done
                    and trig.action == self.current
                    and self.runs[self.current] == trig.occurrence
                ):
                    threading.Timer(trig.delay, self._fire, args=(trig,)).start()
        elif k == "action_end":
            ok = "done" if event["data"].get("success") else "FAILED"
            self.printer(
                f"  [t={event['stamp']:6.1f} s] action  {event['data'].get('action')} {ok}"
            )
        elif k in ("plan", "replan") or k in ("intervention", "collision", "safe_stop", "warning"):
            self.printer(f"  [t={event['stamp']:6.1f} s] {k:7s} {event['message']}")
        elif k == "goal_status" and self.current is not None:
            self._maybe_intervene(event)

    def _maybe_intervene(self, status: dict) -> None:
        for trig in self.triggers:
            if trig.done or self.current != trig.action:
                continue
            if self.runs.get(trig.action, 0) != trig.occurrence:
                continue
            # the second status of the action carries progress: the robot is moving
            if trig.armed_at is None:
                trig.armed_at = status.get("progress", 0.0)
                continue
            if status.get("progress", 0.0) <= trig.armed_at:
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
        resp = self.client.post("/v1/interventions", json=body)
        self.interventions.append({"body": body, "status": resp.status_code, "reply": resp.json()})

    # --- the user's side ------------------------------------------------------------------
    def submit(self, facts: list[str]) -> str:
        resp = self.client.post("/v1/goals", json={"facts": facts})
        resp.raise_for_status()
        return resp.json()["id"]

    def wait(self, goal_id: str, timeout: float) -> dict:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            goal = self.client.get(f"/v1/goals/{goal_id}").json()
            if goal.get("status") in ("succeeded", "failed"):
                return goal
            time.sleep(0.5)
        raise TimeoutError(f"goal {goal_id} did not finish within {timeout:.0f} s")

    def state(self) -> dict:
        return self.client.get("/v1/state").json()

    def close(self) -> None:
        self._stop.set()
        self.client.close()
