"""The executive's ports over the bus: facts from the state validator, the world from
perception, plans from the motion planner, execution by the MPC, the gripper from the sim."""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from typing import Any

from schemas import (
    ActionProgress,
    ActionResult,
    AttachReply,
    AttachRequest,
    ExecuteAction,
    FactSet,
    FactsQuery,
    GoalStatus,
    GroundTruth,
    MotionPlanError,
    MotionPlanReply,
    MotionPlanRequest,
    ObjectState,
    PedestrianState,
    TaskPlan,
    TrackedState,
    Trajectory,
)
from services import topics
from services.bus import Bus, BusError, Publisher

__all__ = ["TRACKED_RATE", "BusPorts", "world_from_tracked"]

# Hz (wall) at which the newest tracked state is taken: the task level reads the world at
# action boundaries. A callback on each of perception's 200 Hz frames cost the task planner
# 4-7 CPU s of a Fig. 6 story (the wake-ups and locks; decoding one is 40 us), on the cores
# the simulator and the MPC share
TRACKED_RATE = 20.0


def world_from_tracked(state: TrackedState) -> GroundTruth:
    """The world as the robot knows it (tracked, not true), in the planner's snapshot form."""
    return GroundTruth(
        step=state.step,
        stamp=state.stamp,
        robot=state.robot,
        objects=[ObjectState(name=o.name, pose=o.pose, joints=o.joints) for o in state.objects],
        pedestrians=[
            PedestrianState(
                id=p.id, position=p.position, velocity=p.velocity, radius=p.radius, height=p.height
            )
            for p in state.pedestrians
        ],
    )


class BusPorts:
    def __init__(
        self,
        bus: Bus,
        emit: Callable[..., None],
        on_status: Callable[[GoalStatus], None],
        status_pub: Publisher[GoalStatus],
        plan_pub: Publisher[TaskPlan],
    ) -> None:
        self.bus = bus
        self._emit = emit
        self._on_status = on_status
        self.status_pub, self.plan_pub = status_pub, plan_pub
        self.execute_pub = bus.publisher(topics.EXECUTE)
        self.lock = threading.Condition()
        self.tracked: TrackedState | None = None
        self.results: dict[str, ActionResult] = {}
        self.progress: dict[str, float] = {}
        self.controller_up = False
        self.controller_restarts = 0
        self.on_progress: Callable[[str, float], None] | None = None
        self.on_clock: Callable[[float], None] | None = None
        # the simulator resumed from a checkpoint: its clock may have gone back a little
        self.on_epoch: Callable[[float], None] | None = None
        self._newest_tracked = bus.latest(topics.TRACKED)
        bus.subscribe(topics.MPC_RESULT, self._on_result)
        bus.subscribe(topics.MPC_PROGRESS, self._on_progress)
        bus.watch_liveliness("mpc", self._on_controller)

    # --- latches -------------------------------------------------------------------------
    def take_newest(self) -> None:
        """Take the newest tracked state, if one came (the node's timer, ``TRACKED_RATE``)."""
        state = self._newest_tracked.take()
        if state is not None:
            self._on_tracked(state)

    def _on_tracked(self, state: TrackedState) -> None:
        with self.lock:
            held = self.tracked
            if held is not None and state.epoch < held.epoch:
                return  # measured before the simulator's restart, delivered after it
            new_epoch = held is not None and state.epoch > held.epoch
            self.tracked = state
            self.lock.notify_all()
        if new_epoch and self.on_epoch is not None:
            self.on_epoch(state.stamp)
        if self.on_clock is not None:
            self.on_clock(state.stamp)

    def _on_result(self, result: ActionResult) -> None:
        with self.lock:
            self.results[result.action_id] = result
            self.lock.notify_all()

    def _on_progress(self, progress: ActionProgress) -> None:
        self.progress[progress.action_id] = progress.progress
        if self.on_progress is not None:
            self.on_progress(progress.action_id, progress.progress)

    def _on_controller(self, _key: str, up: bool) -> None:
        with self.lock:
            if self.controller_up and not up:
                self.controller_restarts += 1
            self.controller_up = up
            self.lock.notify_all()

    # --- ports ---------------------------------------------------------------------------
    def now(self) -> float:
        return self.tracked.stamp if self.tracked is not None else 0.0

    def world(self, min_stamp: float = 0.0) -> GroundTruth:
        """The latest tracked world, from a measurement at or after ``min_stamp``.

        Stamps compare only within an epoch: a state of a later epoch than the one current at
        the call is after ``min_stamp`` whatever its stamp (the resumed clock starts from the
        last checkpoint, which may be a little before it)."""
        with self.lock:
            epoch = self.tracked.epoch if self.tracked is not None else 0

            def fresh() -> bool:
                state = self.tracked
                return state is not None and (state.epoch > epoch or state.stamp >= min_stamp)

            if not self.lock.wait_for(fresh, timeout=30):
                raise BusError(f"no tracked state from perception at or after {min_stamp:.2f} s")
            return world_from_tracked(self.tracked)

    def facts(self, min_stamp: float) -> FactSet:
        last: Exception | None = None
        for _ in range(5):
            try:
                return self.bus.query(
                    topics.FACTS_SNAPSHOT, FactsQuery(min_stamp=min_stamp), timeout=10
                )
            except BusError as exc:
                last = exc
                time.sleep(1.0)
        raise BusError(f"no facts from the state validator: {last}")

    def plan_motion(self, request: MotionPlanRequest) -> MotionPlanReply:
        last = ""
        for _ in range(3):  # the planner may be restarting: ask again
            try:
                return self.bus.query(topics.MOTION_PLAN, request, timeout=request.timeout + 15)
            except BusError as exc:
                last = str(exc)
                time.sleep(2.0)
        return MotionPlanReply(
            request_id=request.request_id,
            ok=False,
            error=MotionPlanError(
                kind="timed_out", reason=f"no answer from the motion planner: {last}"
            ),
        )

    def execute(self, action_id: str, trajectory: Trajectory) -> ActionResult:
        budget = 2.0 * trajectory.times[-1] + 30.0  # s of simulation time
        with self.lock:
            restarts = self.controller_restarts
            start = self.now()
        self.execute_pub.put(ExecuteAction(action_id=action_id, trajectory=trajectory))
        wall_deadline = time.monotonic() + 20 * budget + 120

        def over() -> bool:
            return (
                action_id in self.results
                or self.controller_restarts != restarts
                or self.now() - start > budget
                or time.monotonic() > wall_deadline
            )

        with self.lock:
            self.lock.wait_for(over)
            if action_id in self.results:
                return self.results.pop(action_id)
            if self.controller_restarts != restarts:
                reason = "the controller restarted during the action"
            else:
                reason = f"the action did not end within {budget:.0f} s"
        self.execute_pub.put(ExecuteAction(action_id=action_id, trajectory=trajectory, cancel=True))
        return ActionResult(action_id=action_id, stamp=self.now(), success=False, reason=reason)

    def gripper(self, request: AttachRequest) -> AttachReply:
        try:
            return self.bus.query(topics.ATTACH, request, timeout=10)
        except BusError as exc:
            return AttachReply(ok=False, reason=f"no answer from the gripper: {exc}")

    def publish_status(self, status: GoalStatus) -> None:
        self._on_status(status)
        self.status_pub.put(status)

    def publish_plan(self, plan: TaskPlan) -> None:
        self.plan_pub.put(plan)

    def emit(self, kind: str, message: str, goal_id: str | None, **data: Any) -> None:
        self._emit(kind, message, goal_id=goal_id, **data)
