"""The task planner node: takes goals, keeps them on disk, and runs them one at a time
through the executive on a worker thread (its calls block on the motion planner and the MPC,
which must not stall the node's own loop)."""

from __future__ import annotations

import threading
import time
import uuid
from collections import deque

from schemas import GoalAccepted, GoalList, GoalQuery, GoalRequest, GoalState, GoalStatus
from schemas.limits import MAX_GOALS_LISTED
from services import topics
from services.bus import BusError, Responder
from services.core.scene import load_scene
from services.node import Node, on_bus_thread
from services.task_planner.domain import GoalError, VkcDomain
from services.task_planner.executive import Executive
from services.task_planner.fast_downward import FastDownward
from services.task_planner.ports import TRACKED_RATE, BusPorts
from services.task_planner.store import GoalStore, StoreError

__all__ = ["TaskPlannerNode"]

ACTIVE = (GoalState.queued, GoalState.planning, GoalState.executing)


class TaskPlannerNode(Node):
    name = "task_planner"
    description = "Fast Downward over the VKC domain; runs and replans goals (Sec. II-A, II-C)."

    def setup(self) -> None:
        scene = load_scene(self.settings.scene)
        self.domain = VkcDomain(scene)
        self.planner = FastDownward(self.domain.path)
        self.planner.prestart()  # the first goal's searches load while we wait for it
        # keyed by the scene's name: ``--scene`` may be a path to a file of the user's
        self.store = GoalStore(self.settings.data_dir / "goals" / scene.name)
        self.lock = threading.Lock()
        self.goals: dict[str, GoalStatus] = {g.id: g for g in self.store.load_all()}
        self.queue: deque[str] = deque(g.id for g in self.goals.values() if g.status in ACTIVE)
        self.wake = threading.Event()
        status_pub = self.publisher(topics.GOAL_STATUS)
        plan_pub = self.publisher(topics.TASK_PLAN)
        self.ports = BusPorts(self.bus, self.emit, self._remember, status_pub, plan_pub)
        self.ports.on_progress = self._on_progress
        self.ports.on_clock = lambda stamp: setattr(self, "sim_time", stamp)
        self.executive = Executive(self.domain, self.planner, self.ports)
        self.ports.on_epoch = self.executive.new_epoch
        self.every(1.0 / TRACKED_RATE, self.ports.take_newest)
        self.queryable(topics.GOAL_SUBMIT, self.on_submit)
        self.queryable(topics.GOAL_QUERY, self.on_query)
        self.current: GoalStatus | None = None
        self.last_progress_pub = 0.0
        self.detail.update(goals=len(self.goals), resumed=len(self.queue))
        if self.queue:
            self.log.info("resuming %d goal(s) from disk: %s", len(self.queue), list(self.queue))
        self.worker = threading.Thread(target=self._work, name="executive", daemon=True)
        self.worker.start()

    def teardown(self) -> None:
        self.planner.close()

    # --- queries -------------------------------------------------------------------------
    @on_bus_thread  # under self.lock; answered while the executive's thread plans
    def on_submit(self, request: GoalRequest, responder: Responder) -> None:
        try:
            facts = self.domain.check_goal(request.facts)
        except GoalError as err:
            responder.reply(
                GoalAccepted(
                    id=request.id or "", status=GoalState.failed, accepted=False, reason=str(err)
                )
            )
            return
        goal_id = request.id or uuid.uuid4().hex[:12]
        with self.lock:
            if goal_id in self.goals:
                existing = self.goals[goal_id]
                responder.reply(GoalAccepted(id=goal_id, status=existing.status))
                return
            now = time.time()
            status = GoalStatus(
                id=goal_id, facts=facts, status=GoalState.queued, created=now, updated=now
            )
            try:
                self.store.save(status)  # first: a goal that cannot be kept is not accepted
            except StoreError as err:
                self.log.error("refused goal %s: %s", goal_id, err)
                responder.error(str(err))
                return
            self.goals[goal_id] = status
            self.queue.append(goal_id)
        self.emit(
            "goal",
            f"goal {goal_id} queued: {' '.join(facts)}",
            goal_id=goal_id,
            status="queued",
            facts=facts,
        )
        self.ports.status_pub.put(status)
        self.wake.set()
        responder.reply(GoalAccepted(id=goal_id, status=GoalState.queued))

    @on_bus_thread  # under self.lock
    def on_query(self, query: GoalQuery, responder: Responder) -> None:
        with self.lock:
            if query.id is None:
                newest = sorted(self.goals.values(), key=lambda g: g.created)[-MAX_GOALS_LISTED:]
                responder.reply(GoalList(goals=[g.model_copy() for g in newest]))
                return
            goal = self.goals.get(query.id)
        if goal is None:
            responder.error(f"unknown goal {query.id!r}")
        else:
            responder.reply(goal.model_copy(deep=True))

    # --- the worker ----------------------------------------------------------------------
    def _remember(self, status: GoalStatus) -> None:
        """Keep ``status`` in memory and on disk; a :class:`StoreError` ends the goal's run
        (``_work`` fails the goal with the reason)."""
        with self.lock:
            self.goals[status.id] = status
            self.store.save(status)

    def _fail(self, goal: GoalStatus, reason: str) -> None:
        """Fail ``goal`` for good: told on the bus even where it cannot be stored."""
        goal.status, goal.reason, goal.updated = GoalState.failed, reason, time.time()
        try:
            self.ports.publish_status(goal)
        except StoreError as err:
            self.log.error("goal %s failed (%s); %s", goal.id, reason, err)
            self.detail["store_errors"] = self.detail.get("store_errors", 0) + 1
            self.ports.status_pub.put(goal)
        self.emit("warning", f"goal {goal.id} failed: {reason}", goal_id=goal.id)

    def _on_progress(self, action_id: str, progress: float) -> None:
        goal = self.current
        if goal is None or not action_id.startswith(goal.id + "/"):
            return
        plan = goal.plans[-1] if goal.plans else None
        total = max(len(plan.actions), 1) if plan else 1
        done = goal.action_index
        goal.progress = min(1.0, (done + progress) / max(total, done + 1))
        now = time.monotonic()
        if now - self.last_progress_pub > 0.5:
            self.last_progress_pub = now
            self.ports.status_pub.put(goal)

    def _work(self) -> None:
        while not self.stopping:
            self.wake.wait(0.5)
            self.wake.clear()
            while self.queue and not self.stopping:
                with self.lock:
                    goal = self.goals[self.queue[0]]
                self.current = goal
                try:
                    self.executive.run(goal)
                except BusError as exc:
                    self.log.error("goal %s interrupted: %s; retrying", goal.id, exc)
                    time.sleep(2.0)
                    continue
                except StoreError as exc:
                    self._fail(goal, str(exc))
                except Exception as exc:
                    self.log.exception("goal %s crashed the executive", goal.id)
                    self._fail(goal, f"internal error: {exc}")
                self.current = None
                with self.lock:
                    self.queue.popleft()
