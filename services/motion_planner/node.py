"""The motion planner node: a queryable that answers plan requests from a worker pool.

The queryable's callback only hands the request to a worker thread, so a long plan blocks
neither the bus nor the requests behind it; the reply goes back through the query's
responder when the plan is done (a trajectory, or a typed error). In lockstep, each plan
holds the clock (:func:`services.topics.clock_hold`) until its reply is sent.
"""

from __future__ import annotations

import argparse
import itertools
import time
from concurrent.futures import ThreadPoolExecutor

from schemas import MotionPlanError, MotionPlanReply, MotionPlanRequest
from services import topics
from services.bus import Responder
from services.core.scene import load_scene
from services.motion_planner import MotionPlanner, PlanFailure
from services.node import Node, on_bus_thread

__all__ = ["MotionPlannerNode"]


class MotionPlannerNode(Node):
    """The motion planner's node: answers MotionPlanRequests on a pool of workers."""

    name = "motion_planner"
    description = "VKC whole-body trajectory optimization, time-parameterized with toppra."

    @classmethod
    def add_arguments(cls, parser: argparse.ArgumentParser) -> None:
        """``--workers``: plans solved at once."""
        parser.add_argument("--workers", type=int, default=2, help="plans solved at once")

    def setup(self) -> None:
        """The planner for the scene, its worker pool, and the queryable."""
        self.planner = MotionPlanner(load_scene(self.settings.scene))
        self.pool = ThreadPoolExecutor(
            max_workers=getattr(self.options, "workers", 2), thread_name_prefix="plan"
        )
        self.detail.update(requests=0, planned=0, failed=0, last_planning_time=None)
        self._holds = itertools.count()
        self.queryable(topics.MOTION_PLAN, self.on_request)

    @on_bus_thread  # hands the plan to the pool; planning must not block the loop or the bus
    def on_request(self, request: MotionPlanRequest, responder: Responder) -> None:
        """Hand the request to a worker; the reply (a trajectory or a typed error) follows from
        there."""
        self.detail["requests"] += 1
        self.pool.submit(self._plan, request, responder, time.monotonic())

    def _plan(self, req: MotionPlanRequest, responder: Responder, received: float) -> None:
        assert self.bus is not None
        hold = None
        if self.lockstep:  # the world waits for the plan
            hold = self.bus.token(topics.clock_hold(f"{self.name}-{next(self._holds)}"))
        try:
            self._answer(req, responder, received)
        finally:
            if hold is not None:
                hold.undeclare()

    def _answer(self, req: MotionPlanRequest, responder: Responder, received: float) -> None:
        deadline = received + req.timeout
        try:
            out = self.planner.plan(
                req.action,
                req.object,
                req.target,
                req.world,
                deadline=deadline,
                rng_seed=req.seed,
                then_target=req.then_target,
            )
            reply = MotionPlanReply(
                request_id=req.request_id,
                ok=True,
                trajectory=out.trajectory,
                planning_time=out.planning_time,
                iterations=out.sco.iterations,
                attempts=out.attempts,
            )
            self.detail["planned"] += 1
            self.detail["last_planning_time"] = round(out.planning_time, 3)
            self.log.info(
                "%s %s %s: %.2f s, %d iterations, %.1f s long",
                req.action,
                req.object,
                req.target or "",
                out.planning_time,
                out.sco.iterations,
                out.timed.duration,
            )
        except PlanFailure as failure:
            self.detail["failed"] += 1
            reply = MotionPlanReply(
                request_id=req.request_id,
                ok=False,
                error=MotionPlanError(kind=failure.kind, reason=failure.reason),
                planning_time=time.monotonic() - received,
            )
            self.log.warning("%s %s: %s", req.action, req.object, failure)
        except Exception as exc:  # a bug must answer the caller, not leave it waiting
            self.detail["failed"] += 1
            self.log.exception("planning %s %s failed", req.action, req.object)
            reply = MotionPlanReply(
                request_id=req.request_id,
                ok=False,
                error=MotionPlanError(kind="internal", reason=f"{type(exc).__name__}: {exc}"),
                planning_time=time.monotonic() - received,
            )
        responder.reply(reply)

    def teardown(self) -> None:
        """Stop the workers; a plan under way is abandoned."""
        self.pool.shutdown(wait=False, cancel_futures=True)
