"""The gateway's view of the bus: queries to the services, the latest facts and tracked
state, live events for server-sent-event clients, and the services' liveliness."""

from __future__ import annotations

import asyncio
import functools
import secrets
import threading
from collections import deque
from dataclasses import dataclass
from typing import Any, TypeVar

from schemas import (
    ActionResult,
    Event,
    ExecuteAction,
    FactSet,
    GoalAccepted,
    GoalQuery,
    GoalRequest,
    GoalStatus,
    GoalStatusEvent,
    InterventionCommand,
    InterventionReply,
    Message,
    MpcPrediction,
    TrackedState,
)
from schemas.interventions import Intervention
from services import topics
from services.bus import Bus, BusTimeout, RemoteError
from services.core.robot_model import RobotModel, load_robot
from services.core.scene import Scene
from services.gateway.liveness import LivenessTracker, ServiceLiveness
from services.topics import Service

__all__ = ["GatewayBridge", "ServiceUnavailable", "StreamItem"]

R = TypeVar("R", bound=Message)
PATH_POINTS = 400  # a planned path is thinned to about this many points for the console


class ServiceUnavailable(RuntimeError):
    """The service that must answer did not (it is down or restarting)."""


@dataclass(frozen=True)
class StreamItem:
    """One server-sent event: its id (``<run>-<sequence>``), kind and JSON data."""

    id: str
    kind: str
    data: dict[str, Any]


class GatewayBridge:
    def __init__(
        self,
        bus: Bus,
        scene: Scene,
        query_timeout: float = 10.0,
        history: int = 2000,
        stable_after: float = 10.0,
    ) -> None:
        """``query_timeout`` (s): how long a service may take to answer before a 503.
        ``history``: how many events a client that reconnects with ``Last-Event-ID`` can
        catch up on. ``stable_after`` (s): how long a service's token must stay up after it
        was lost before the service counts as up again."""
        self.bus, self.scene, self.query_timeout = bus, scene, query_timeout
        self.lock = threading.Lock()
        self.facts: FactSet | None = None
        self._last_tracked: TrackedState | None = None
        self.goal_status: GoalStatus | None = None  # the latest goal's, as it changes
        self.action_id: str | None = None
        self.plan_path: list[list[float]] = []  # the executed action's base path (m)
        self.prediction: MpcPrediction | None = None
        self.listeners: list[tuple[asyncio.AbstractEventLoop, asyncio.Queue]] = []
        # ids of another gateway run are not comparable with ours: they carry the run's token
        self.run_token = secrets.token_hex(4)
        self._sequence = 0
        self.history: deque[tuple[int, StreamItem]] = deque(maxlen=history)
        bus.subscribe(topics.EVENTS, self._on_event)
        bus.subscribe(topics.FACTS, self._on_facts)
        # decoded when a request reads it, not 200 times a second (9 CPU s of a story)
        self._newest_tracked = bus.latest(topics.TRACKED)
        bus.subscribe(topics.GOAL_STATUS, self._on_status)
        bus.subscribe(topics.EXECUTE, self._on_execute)
        bus.subscribe(topics.MPC_PREDICTION, self._on_prediction)
        bus.subscribe(topics.MPC_RESULT, self._on_result)
        self.liveness = LivenessTracker(stable_after)
        bus.watch_liveliness("*", self.liveness.on_change)

    @functools.cached_property
    def robot(self) -> RobotModel:
        """The robot's model (its spheres drawn on the map), loaded on first use."""
        return load_robot(self.scene.robot.urdf, self.scene.robot.spheres)

    # --- latches and fan-out -------------------------------------------------------------
    def _on_facts(self, facts: FactSet) -> None:
        self.facts = facts

    @property
    def tracked(self) -> TrackedState | None:
        """The newest tracked state perception has published (None before the first)."""
        newest = self._newest_tracked.take()
        if newest is not None:
            self._last_tracked = newest
        return self._last_tracked

    def _on_execute(self, execute: ExecuteAction) -> None:
        if execute.cancel:
            if execute.action_id == self.action_id:
                self.action_id, self.plan_path = None, []
            return
        rows = execute.trajectory.positions
        stride = max(1, len(rows) // PATH_POINTS)
        path = [[row[0], row[1]] for row in rows[::stride]]
        if rows and (len(rows) - 1) % stride:
            path.append([rows[-1][0], rows[-1][1]])
        self.action_id, self.plan_path = execute.action_id, path

    def _on_result(self, result: ActionResult) -> None:
        if result.action_id == self.action_id:  # done: no plan to show any more
            self.action_id, self.plan_path = None, []

    def _on_prediction(self, prediction: MpcPrediction) -> None:
        self.prediction = prediction

    def _broadcast(self, kind: str, data: dict[str, Any]) -> None:
        # numbered, remembered and handed to every listener under one lock: ids stay in order
        # and a client that registers in between misses nothing and sees nothing twice
        with self.lock:
            self._sequence += 1
            item = StreamItem(f"{self.run_token}-{self._sequence}", kind, data)
            self.history.append((self._sequence, item))
            for loop, queue in list(self.listeners):
                try:
                    loop.call_soon_threadsafe(queue.put_nowait, item)
                except RuntimeError:  # the client's loop has gone
                    self.listeners = [(lp, q) for lp, q in self.listeners if q is not queue]

    def _on_event(self, event: Event) -> None:
        self._broadcast(event.kind, event.model_dump(mode="json"))

    def _on_status(self, status: GoalStatus) -> None:
        self.goal_status = status
        event = GoalStatusEvent(
            goal_id=status.id,
            status=status.status,
            current_action=status.current_action,
            progress=status.progress,
            reason=status.reason,
        )
        self._broadcast(event.kind, event.model_dump(mode="json"))

    def add_listener(self, last_event_id: str | None = None) -> tuple[asyncio.Queue, list]:
        """A queue of live :class:`StreamItem` s, and the remembered ones after
        ``last_event_id`` (all of them when the id is from another gateway run; none
        without an id)."""
        queue: asyncio.Queue = asyncio.Queue(maxsize=1000)
        with self.lock:
            self.listeners.append((asyncio.get_running_loop(), queue))
            backlog = self._after(last_event_id) if last_event_id else []
        return queue, backlog

    def _after(self, last_event_id: str) -> list[StreamItem]:
        run, _, sequence = last_event_id.strip().rpartition("-")
        if run != self.run_token or not sequence.isdigit():
            return [item for _, item in self.history]
        return [item for n, item in self.history if n > int(sequence)]

    def remove_listener(self, queue: asyncio.Queue) -> None:
        with self.lock:
            self.listeners = [(lp, q) for lp, q in self.listeners if q is not queue]

    # --- queries -------------------------------------------------------------------------
    def _query(self, service: Service[Any, R], request: Message) -> R:
        try:
            return self.bus.query(service, request, timeout=self.query_timeout)
        except BusTimeout as exc:
            raise ServiceUnavailable(str(exc)) from None

    def submit_goal(self, facts: list[str]) -> GoalAccepted:
        return self._query(topics.GOAL_SUBMIT, GoalRequest(facts=facts))

    def goal(self, goal_id: str) -> GoalStatus | None:
        try:
            return self._query(topics.GOAL_QUERY, GoalQuery(id=goal_id))
        except RemoteError as exc:
            if "unknown goal" in exc.message:
                return None
            raise

    def intervene(self, intervention: Intervention) -> InterventionReply:
        cmd = InterventionCommand(intervention=intervention, source="rest")
        return self._query(topics.INTERVENE, cmd)

    def health(self) -> dict[str, ServiceLiveness]:
        """Each service's liveness: up, down, or restarting (its token back too recently
        after a loss to count)."""
        return self.liveness.status(topics.SERVICE_NAMES)
