"""TEST DOUBLE (tests only): the executive's ports over an in-process simulated world.

Honest about what it is: motion plans come from the real MotionPlanner library, but there is
no MPC: an action is "executed" by replaying the planned trajectory kinematically in the
simulator (what the gripper holds follows, a door held at its handle turns). Facts come from
the real perception tracker and state-validator rules over that world.
"""

from __future__ import annotations

import time

import numpy as np

from schemas import (
    ActionResult,
    AttachReply,
    AttachRequest,
    FactSet,
    GoalStatus,
    GroundTruth,
    MotionPlanError,
    MotionPlanReply,
    MotionPlanRequest,
    TaskPlan,
    Trajectory,
)
from schemas.interventions import Intervention
from services.core.scene import Scene
from services.motion_planner import MotionPlanner, PlanFailure
from services.perception.tracker import Tracker, TrackerOptions
from services.sim.interventions import apply_intervention
from services.sim.world import Refused, World
from services.state_validator.rules import facts_of
from services.task_planner.ports import world_from_tracked


class ReplayPorts:
    def __init__(self, scene: Scene) -> None:
        self.scene = scene
        self.sim = World(scene, check_contacts=False)
        self.tracker = Tracker(TrackerOptions(position_noise=0, yaw_noise=0, joint_noise=0))
        self.planner = MotionPlanner(scene)
        self.events: list[tuple[str, str, dict]] = []
        self.statuses: list[GoalStatus] = []
        self.plans: list[TaskPlan] = []
        # (action label, occurrence, fraction of its duration, intervention)
        self.hooks: list[tuple[str, int, float, Intervention]] = []
        self.fail_motion: set[str] = set()  # "pick x" labels whose motion plan is refused
        self.requests: list[MotionPlanRequest] = []
        self.runs: dict[str, int] = {}
        self.current: str | None = None
        self.applied: list[str] = []

    def during(
        self, action: str, occurrence: int, intervention: Intervention, fraction: float = 0.5
    ) -> None:
        """A person does ``intervention`` while the robot runs ``action`` (its n-th run)."""
        self.hooks.append((action, occurrence, fraction, intervention))

    def _tracked(self):
        truth = self.sim.ground_truth()
        self.tracker.update(truth)
        return self.tracker.state(self.sim.time, self.sim.step_index, truth.robot)

    def now(self) -> float:
        return self.sim.time

    def world(self, min_stamp: float = 0.0) -> GroundTruth:
        return world_from_tracked(self._tracked())

    def facts(self, min_stamp: float) -> FactSet:
        facts = sorted(facts_of(self.scene, self._tracked(), robot=self.planner.robot))
        return FactSet(stamp=self.sim.time, version=len(self.events), facts=facts)

    def plan_motion(self, request: MotionPlanRequest) -> MotionPlanReply:
        self.requests.append(request)
        label = f"{request.action} {request.object}"
        if label in self.fail_motion:
            return MotionPlanReply(
                request_id=request.request_id,
                ok=False,
                error=MotionPlanError(kind="infeasible", reason="refused by the test double"),
            )
        try:
            out = self.planner.plan(
                request.action,
                request.object,
                request.target,
                request.world,
                deadline=time.monotonic() + request.timeout,
                rng_seed=request.seed,
                then_target=request.then_target,
            )
        except PlanFailure as f:
            return MotionPlanReply(
                request_id=request.request_id,
                ok=False,
                error=MotionPlanError(kind=f.kind, reason=f.reason),
            )
        return MotionPlanReply(
            request_id=request.request_id,
            ok=True,
            trajectory=out.trajectory,
            planning_time=out.planning_time,
        )

    def execute(self, action_id: str, trajectory: Trajectory) -> ActionResult:
        start = self.sim.time
        label = self.current
        self.runs[label] = self.runs.get(label, 0) + 1
        duration = trajectory.times[-1]
        for t, x in zip(trajectory.times, trajectory.positions, strict=True):
            self.sim.set_configuration(np.array(x[:3]), np.array(x[3:9]))
            self.sim.time = start + t
            for k, (action, n, fraction, do) in enumerate(self.hooks):
                if action == label and n == self.runs[label] and t >= fraction * duration:
                    self.hooks.pop(k)
                    self.applied.append(apply_intervention(self.sim, do))
                    break
        return ActionResult(action_id=action_id, stamp=self.sim.time, success=True)

    def gripper(self, request: AttachRequest) -> AttachReply:
        try:
            if request.op == "attach":
                d = self.sim.attach(request.object, request.link, request.tolerance)
                return AttachReply(ok=True, distance=d, stamp=self.sim.time)
            return AttachReply(ok=True, reason=self.sim.detach(request.object), stamp=self.sim.time)
        except Refused as err:
            return AttachReply(ok=False, reason=err.reason, distance=err.distance)

    def publish_status(self, status: GoalStatus) -> None:
        self.statuses.append(status.model_copy(deep=True))

    def publish_plan(self, plan: TaskPlan) -> None:
        self.plans.append(plan)

    def emit(self, kind: str, message: str, goal_id: str | None, **data: object) -> None:
        self.events.append((kind, message, dict(data)))
        if kind == "action_start":
            self.current = str(data["action"])
