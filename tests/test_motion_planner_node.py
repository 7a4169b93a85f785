"""The motion planner as a process: plans over the bus, typed errors, never blocks."""

from __future__ import annotations

import threading
import time

import pytest

from schemas import MotionPlanReply, MotionPlanRequest
from services import topics
from services.core.scene import load_scene
from tests.conftest import wait_for
from tests.harness.action_cases import make_case


@pytest.mark.service
def test_plans_over_the_bus_and_a_long_plan_does_not_block_others(router, client, spawn):
    spawn("services.motion_planner", "--scene", "household")
    wait_for(lambda: client.alive("motion_planner"), 60, "the motion planner")
    case = make_case(load_scene("household"), "open-door", 0)
    replies: dict[str, tuple[float, MotionPlanReply]] = {}

    def ask(request: MotionPlanRequest) -> None:
        reply = client.query(topics.MOTION_PLAN, request, timeout=60)
        replies[request.request_id] = (time.monotonic(), reply)

    long = threading.Thread(
        target=ask,
        args=(
            MotionPlanRequest(
                request_id="door", action="place", object="cabinet", target="open", world=case.world
            ),
        ),
    )
    long.start()
    time.sleep(0.05)
    ask(MotionPlanRequest(request_id="teapot", action="pick", object="teapot", world=case.world))
    long.join()
    t_door, door = replies["door"]
    t_teapot, teapot = replies["teapot"]
    assert door.ok and door.trajectory.articulated and len(door.trajectory.times) > 10
    assert not teapot.ok and teapot.error.kind == "unknown_object"
    assert "teapot" in teapot.error.reason
    assert t_teapot < t_door, "the quick refusal must not wait for the long plan"

    free = make_case(load_scene("household"), "pick-handle", 0)
    late = client.query(
        topics.MOTION_PLAN,
        MotionPlanRequest(
            request_id="t", action="pick", object="cabinet", world=free.world, timeout=0.001
        ),
        timeout=30,
    )
    assert not late.ok and late.error.kind == "timed_out"


@pytest.mark.service
def test_in_lockstep_a_plan_holds_the_clock_until_its_reply(router, client, spawn):
    """Each plan's hold token is up while it plans and gone once the reply is out."""
    spawn("services.motion_planner", "--scene", "household", "--clock", "lockstep")
    wait_for(lambda: client.alive("motion_planner"), 60, "the motion planner")
    holds: list[tuple[float, str, bool]] = []
    client.watch_liveliness(
        "*", lambda name, up: holds.append((time.monotonic(), name, up)), topics.clock_hold
    )
    case = make_case(load_scene("household"), "open-door", 0)
    request = MotionPlanRequest(
        request_id="door", action="place", object="cabinet", target="open", world=case.world
    )
    reply = client.query(topics.MOTION_PLAN, request, timeout=60)
    answered = time.monotonic()
    assert reply.ok
    wait_for(lambda: len(holds) >= 2, 10, "the hold to be released")
    (up_at, name, up), (_, same, down) = holds[:2]
    assert up and not down and name == same and name.startswith("motion_planner")
    assert up_at < answered - 0.5 * reply.planning_time, "the hold was up while it planned"
