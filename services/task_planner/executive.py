"""The executive (Sec. II-C): plan with Fast Downward, run each action through the motion
planner and the controller, and after each pick/place pair ask the state validator for the
facts, replan, and switch to the new sequence when it differs.

A pure core: it talks to the rest of the system through :class:`Ports`, which the node
implements over the bus and tests implement with doubles.
"""

from __future__ import annotations

import logging
import time
import uuid
from dataclasses import dataclass
from typing import Protocol

from schemas import (
    Action,
    ActionResult,
    AttachReply,
    AttachRequest,
    FactSet,
    GoalState,
    GoalStatus,
    GroundTruth,
    MotionPlanReply,
    MotionPlanRequest,
    TaskPlan,
    Trajectory,
)
from schemas.limits import MAX_PLANS_KEPT
from services.task_planner.domain import VkcDomain
from services.task_planner.fast_downward import FastDownward

__all__ = ["Executive", "ExecutiveOptions", "Ports"]

log = logging.getLogger("smmp.task_planner")
POSE_TARGETS = {"open_pose": "open", "closed_pose": "closed"}
SETTLE = 0.05  # s of simulation time for a gripper change to reach the facts (debounced)


class Ports(Protocol):
    """What the executive needs from the rest of the system."""

    def facts(self, min_stamp: float) -> FactSet:
        """The validator's facts from a tracked state at or after ``min_stamp`` (s)."""

    def world(self, min_stamp: float = 0.0) -> GroundTruth:
        """The tracked world at or after ``min_stamp`` (s), as a planning snapshot."""

    def now(self) -> float:
        """The latest tracked state's simulation time (s)."""

    def plan_motion(self, request: MotionPlanRequest) -> MotionPlanReply:
        """A motion plan (or its typed failure) for the request."""

    def execute(self, action_id: str, trajectory: Trajectory) -> ActionResult:
        """Run the trajectory on the MPC; its result once the action ends."""

    def gripper(self, request: AttachRequest) -> AttachReply:
        """Close or open the gripper on an object."""

    def publish_status(self, status: GoalStatus) -> None:
        """Publish (and keep) a goal's status."""

    def publish_plan(self, plan: TaskPlan) -> None:
        """Publish a new version of a goal's plan."""

    def emit(self, kind: str, message: str, goal_id: str | None, **data: object) -> None:
        """An event for people watching."""


@dataclass(frozen=True)
class ExecutiveOptions:
    """How often a failed action is retried, and each motion plan's budget (s)."""

    action_retries: int = 2  # a failed action is retried (re-planned from the new state)
    motion_timeout: float = 30.0  # s of planning budget per action


class ActionFailed(RuntimeError):
    """An action did not complete (planning, execution or the gripper); the message says why.
    ``unreachable``: no motion does it from the world as it is (the motion planner's
    ``infeasible``), as opposed to one that was planned and did not go as planned."""

    def __init__(self, message: str, unreachable: bool = False) -> None:
        super().__init__(message)
        self.unreachable = unreachable


def _diff(before: list[str], after: list[str]) -> str:
    added = sorted(set(after) - set(before))
    removed = sorted(set(before) - set(after))
    parts = [f"+{f}" for f in added] + [f"-{f}" for f in removed]
    return " ".join(parts) if parts else "no change"


class Executive:
    """Runs a goal (Sec. II-A, II-C): plans with Fast Downward from the validator's facts, executes
    each pick/place (motion plan, MPC, gripper), and replans after each pick/place pair when the
    facts changed, or after a failure."""

    def __init__(
        self,
        domain: VkcDomain,
        planner: FastDownward,
        ports: Ports,
        options: ExecutiveOptions | None = None,
    ) -> None:
        self.domain, self.planner, self.ports = domain, planner, ports
        self.options = options or ExecutiveOptions()
        self.changed_at = 0.0  # simulation time of the last gripper change we made
        # objects whose pick no motion reached, set aside until something has been placed
        # (the domain's ``deferred``; the validator does not measure it)
        self.deferred: set[str] = set()
        self.ever_deferred: set[str] = set()  # once per goal each: no endless shuffling

    def new_epoch(self, stamp: float) -> None:
        """The simulator restarted and resumed at ``stamp``: a gripper change we made after
        that checkpoint is not in its world, and the facts after it must be measured anew."""
        self.changed_at = min(self.changed_at, stamp)

    def _settled(self) -> float:
        """A time after which perception and the validator have seen our last change."""
        return max(self.ports.now(), self.changed_at + SETTLE)

    # --- planning ------------------------------------------------------------------------
    def make_plan(
        self, status: GoalStatus, facts: FactSet, reason: str, fail: bool = True
    ) -> TaskPlan | None:
        """A new version of the goal's plan from ``facts`` and the deferred picks, made for
        ``reason``; None if no plan reaches the goal (and, with ``fail``, the goal failed with
        the planner's reason)."""
        state = [*facts.facts, *(f"(deferred {name})" for name in sorted(self.deferred))]
        problem = self.domain.problem(state, status.facts, name=f"goal_{status.id}")
        t0 = time.perf_counter()
        result = self.planner.plan(problem)
        elapsed = time.perf_counter() - t0
        if not result.solved:
            if fail:
                self._fail(
                    status,
                    f"no plan reaches the goal from {' '.join(facts.facts)}: {result.reason}",
                )
            return None
        actions = [Action(name=n, args=list(a)) for n, a in result.actions]
        version = status.plans[-1].version + 1 if status.plans else 1
        return TaskPlan(
            goal_id=status.id,
            version=version,
            actions=actions,
            reason=reason,
            facts=facts.facts,
            planning_time=elapsed,
            stamp=self.ports.now(),
        )

    def _adopt(self, status: GoalStatus, plan: TaskPlan, kind: str) -> None:
        status.plans.append(plan)
        del status.plans[:-MAX_PLANS_KEPT]  # a goal replanned without end keeps its latest
        self.ports.publish_plan(plan)
        self.ports.emit(
            kind,
            f"plan v{plan.version} ({plan.reason}): "
            + (", ".join(str(a) for a in plan.actions) or "nothing to do"),
            status.id,
            version=plan.version,
            actions=[str(a) for a in plan.actions],
            reason=plan.reason,
        )
        self._update(status)

    # --- running a goal ------------------------------------------------------------------
    def run(self, status: GoalStatus) -> GoalStatus:
        """Drive one goal to success or failure."""
        resumed = status.status in (GoalState.planning, GoalState.executing)
        self.deferred.clear()
        self.ever_deferred.clear()
        status.status = GoalState.planning
        self._update(status)
        facts = self.ports.facts(0.0)
        if self._holds(status, facts):
            return self._succeed(status, facts)
        reason = "resumed after a restart" if resumed else "initial plan"
        plan = self.make_plan(status, facts, reason)
        if plan is None:
            return status
        self._adopt(status, plan, "replan" if resumed else "plan")
        remaining = list(plan.actions)
        done = 0
        failures = 0
        while True:
            if not remaining:
                facts = self.ports.facts(self._settled())
                if self._holds(status, facts):
                    return self._succeed(status, facts)
                replaced = self._replace_plan(status, facts, "the goal does not hold")
                if replaced is None:
                    return status
                remaining = replaced
                continue
            action = remaining[0]
            status.status = GoalState.executing
            status.current_action = str(action)
            status.action_index = done
            status.progress = done / (done + len(remaining))
            self._update(status)
            try:
                following = remaining[1] if len(remaining) > 1 else None
                self.run_action(status, action, attempt=failures, following=following)
            except ActionFailed as err:
                failures += 1
                self.ports.emit("warning", f"{action} failed: {err}", status.id)
                if failures > self.options.action_retries:
                    why = f"{action} failed {failures} times; last: {err}"
                    deferring = self._defer(status, action, err, why)
                    if deferring is None:
                        return self._fail(status, why)
                    remaining, failures = deferring, 0
                    continue
                facts = self.ports.facts(self._settled())
                why = f"{action} failed ({err}); replanned from the state it left"
                replaced = self._replace_plan(status, facts, why)
                if replaced is None:
                    return status
                remaining = replaced
                continue
            failures = 0
            done += 1
            remaining.pop(0)
            if action.name != "place":
                continue
            self.deferred.clear()  # something moved: a deferred pick may have its way again
            # the end of a pick/place pair: check the world, replan, switch if it differs
            facts = self.ports.facts(self._settled())
            if self._holds(status, facts):
                return self._succeed(status, facts)
            plan = self.make_plan(status, facts, self._why(status, facts, "the world changed"))
            if plan is None:
                return status
            if [str(a) for a in plan.actions] != [str(a) for a in remaining]:
                self._adopt(status, plan, "replan")
                remaining = list(plan.actions)
            else:
                self.ports.emit(
                    "replan",
                    f"replanned after {action}: the sequence still holds",
                    status.id,
                    changed=False,
                )

    @staticmethod
    def _why(status: GoalStatus, facts: FactSet, reason: str) -> str:
        """``reason``, and what differs from the facts the last plan was made from."""
        return f"{reason}: {_diff(status.plans[-1].facts, facts.facts)}"

    def _defer(
        self, status: GoalStatus, action: Action, err: ActionFailed, why: str
    ) -> list[Action] | None:
        """A plan that does something else before ``action``, a pick no motion reached (what
        stands in front of the object may be in the goal too, or in the way of nothing else),
        adopted; None if ``action`` may not be deferred (it is no pick, it was planned and
        failed otherwise, or it was deferred once in this goal) or no such plan reaches the
        goal."""
        name = action.args[0]
        if action.name != "pick" or not err.unreachable or name in self.ever_deferred:
            return None
        self.deferred.add(name)
        self.ever_deferred.add(name)
        facts = self.ports.facts(self._settled())
        plan = self.make_plan(
            status, facts, f"{why}; deferred until something is placed", fail=False
        )
        if plan is None:
            self.deferred.discard(name)
            return None
        self.ports.emit("warning", f"{action} deferred: {err}", status.id)
        self._adopt(status, plan, "replan")
        return list(plan.actions)

    def _replace_plan(self, status: GoalStatus, facts: FactSet, reason: str) -> list[Action] | None:
        """Plan again from ``facts`` and adopt it; None if no plan reaches the goal (the goal
        has failed)."""
        plan = self.make_plan(status, facts, self._why(status, facts, reason))
        if plan is None:
            return None
        self._adopt(status, plan, "replan")
        return list(plan.actions)

    def run_action(
        self,
        status: GoalStatus,
        action: Action,
        attempt: int = 0,
        following: Action | None = None,
    ) -> None:
        """Run one action of the goal: plan its motion from the tracked world, execute it on the
        MPC, and close or open the gripper at its end. Raises :class:`ActionFailed` saying which
        step failed and why. ``attempt`` (0 the first time) seeds the motion planner's random
        base placements, so that a retry samples other ones instead of the same again.
        ``following``: the plan's next action; a pick whose object it places tells the motion
        planner where to, so that the grasp suits that place."""
        name = action.args[0]
        target = action.args[1] if len(action.args) > 1 else None
        target = POSE_TARGETS.get(target, target) if target else None
        version = status.plans[-1].version if status.plans else 0  # the history is trimmed
        action_id = f"{status.id}/{version}/{status.action_index}/{uuid.uuid4().hex[:6]}"
        self.ports.emit(
            "action_start", f"{action}", status.id, action=str(action), action_id=action_id
        )
        request = MotionPlanRequest(
            request_id=action_id,
            action=action.name,
            object=name,
            target=target,
            then_target=_place_target_after(action, following),
            world=self.ports.world(self.changed_at + 0.01),
            timeout=self.options.motion_timeout,
            seed=attempt,
        )
        reply = self.ports.plan_motion(request)
        if not reply.ok:
            assert reply.error is not None
            self._end(status, action, action_id, False, f"motion planning: {reply.error.reason}")
            raise ActionFailed(
                f"motion planning {reply.error.kind}: {reply.error.reason}",
                unreachable=reply.error.kind == "infeasible",
            )
        assert reply.trajectory is not None
        result = self.ports.execute(action_id, reply.trajectory)
        if not result.success:
            self._end(status, action, action_id, False, result.reason or "")
            raise ActionFailed(f"execution: {result.reason}")
        op = "attach" if action.name == "pick" else "detach"
        grip = self.ports.gripper(
            AttachRequest(
                op=op, object=name, link=reply.trajectory.link if op == "attach" else None
            )
        )
        if not grip.ok:
            self._end(status, action, action_id, False, grip.reason or "")
            raise ActionFailed(f"gripper {op}: {grip.reason}")
        if grip.stamp is not None:
            self.changed_at = grip.stamp
        self._end(status, action, action_id, True, grip.reason or "")

    # --- bookkeeping ---------------------------------------------------------------------
    def _end(self, status: GoalStatus, action: Action, action_id: str, ok: bool, why: str):
        self.ports.emit(
            "action_end",
            f"{action}: {'done' if ok else 'failed'} {why}".strip(),
            status.id,
            action=str(action),
            action_id=action_id,
            success=ok,
        )

    def _holds(self, status: GoalStatus, facts: FactSet) -> bool:
        return set(status.facts) <= set(facts.facts)

    def _succeed(self, status: GoalStatus, facts: FactSet) -> GoalStatus:
        status.status = GoalState.succeeded
        status.current_action = None
        status.progress = 1.0
        status.reason = None
        self._update(status)
        self.ports.emit(
            "goal",
            f"goal {status.id} reached: {' '.join(status.facts)}",
            status.id,
            status="succeeded",
            facts=facts.facts,
        )
        return status

    def _fail(self, status: GoalStatus, reason: str) -> GoalStatus:
        status.status = GoalState.failed
        status.reason = reason
        status.current_action = None
        self._update(status)
        self.ports.emit("goal", f"goal {status.id} failed: {reason}", status.id, status="failed")
        log.warning("goal %s failed: %s", status.id, reason)
        return status

    def _update(self, status: GoalStatus) -> None:
        status.updated = time.time()
        self.ports.publish_status(status)


def _place_target_after(action: Action, following: Action | None) -> str | None:
    """The target of ``following`` if ``action`` picks what it places, else None."""
    if action.name != "pick" or following is None or following.name != "place":
        return None
    if following.args[:1] != action.args[:1] or len(following.args) < 2:
        return None
    return POSE_TARGETS.get(following.args[1], following.args[1])
