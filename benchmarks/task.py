"""Task planning: replanning latency on the household domain (a fact change published ->
a new plan published, over the bus), and Fast Downward's planning time for rearranging
2, 4, 8 and 16 objects."""

from __future__ import annotations

import os
import subprocess
import sys
import threading
import time

import numpy as np

from benchmarks import REPO_ROOT
from benchmarks.common import Result, percentiles
from schemas import (
    FactSet,
    GoalRequest,
    GoalStatus,
    MotionPlanError,
    MotionPlanReply,
    TaskPlan,
)
from services import topics
from services.bus import Bus, Router
from services.core.scene import load_scene
from services.launcher import free_endpoint
from services.perception.tracker import Tracker
from services.settings import BusSettings
from services.sim.world import World
from services.task_planner.domain import DOMAIN_PATH
from services.task_planner.fast_downward import FastDownward


def _rearrangement(n: int, seed: int, state_seed: int | None = None) -> str:
    """n cans on n + 2 tables and in a closed cabinet; each must go to another table.
    ``state_seed`` (default ``seed``) places the cans: the same goal from other states is what
    a replan sees after people moved things."""
    goal_rng = np.random.default_rng(seed)
    state_rng = np.random.default_rng(seed if state_seed is None else 1000 + state_seed)
    cans = [f"can{i}" for i in range(n)]
    tables = [f"table{i}" for i in range(n + 2)]
    init = ["(handempty)", "(articulated cabinet)", "(container cabinet)", "(closed cabinet)"]
    init += [f"(movable {c})" for c in cans] + [f"(support {t})" for t in tables]
    goal = []
    for c in cans:
        if state_rng.random() < 0.25:
            init.append(f"(inside {c} cabinet)")
        else:
            init.append(f"(on {c} {tables[int(state_rng.integers(len(tables)))]})")
        goal.append(f"(on {c} {tables[int(goal_rng.integers(len(tables)))]})")
    goal.append("(closed cabinet)")
    objects = " ".join(["cabinet", *cans, *tables])
    return (
        f"(define (problem rearrange{n}) (:domain vkc) (:objects {objects} - entity)"
        f" (:init {' '.join(init)}) (:goal (and {' '.join(goal)})))"
    )


def _unified_planning(problem: str) -> float:
    """unified-planning's own Fast Downward on the same task (its driver, translator and
    search, satisficing): the reference for the replan figures. Seconds from text to plan."""
    import tempfile

    from unified_planning.io import PDDLReader
    from unified_planning.shortcuts import OneshotPlanner, get_environment

    get_environment().credits_stream = None
    with tempfile.TemporaryDirectory() as tmp:
        path = f"{tmp}/problem.pddl"
        with open(path, "w") as f:
            f.write(problem)
        t0 = time.perf_counter()
        parsed = PDDLReader().parse_problem(str(DOMAIN_PATH), path)
        with OneshotPlanner(name="fast-downward") as planner:
            result = planner.solve(parsed)
        elapsed = time.perf_counter() - t0
    assert result.plan is not None, result.status
    return elapsed


def _scaling(goals: int = 3, replans: int = 5) -> list[Result]:
    """Per size: the first plan of a goal (translated), its replans from other states (the
    grounding reused), and unified-planning's Fast Downward on the first problem."""
    out = []
    for n in (2, 4, 8, 16):
        first, again, reference = [], [], []
        for seed in range(goals):
            fd = FastDownward(DOMAIN_PATH, timeout=120)
            t0 = time.perf_counter()
            result = fd.plan(_rearrangement(n, seed))
            first.append(time.perf_counter() - t0)
            assert result.solved, result.reason
            for k in range(replans):
                t0 = time.perf_counter()
                result = fd.plan(_rearrangement(n, seed, state_seed=k))
                again.append(time.perf_counter() - t0)
                assert result.solved and result.reused_grounding, result.reason
            reference.append(_unified_planning(_rearrangement(n, seed)))
        (f50, f95), (r50, r95) = percentiles(first, 50, 95), percentiles(again, 50, 95)
        u50 = percentiles(reference, 50)[0]
        name = f"task_planner.rearrange_{n}"
        out += [
            Result(name, "planning_time_p50", f50, "s"),
            Result(name, "planning_time_p95", f95, "s"),
            Result(name, "replan_time_p50", r50, "s"),
            Result(name, "replan_time_p95", r95, "s"),
            Result(name, "unified_planning_p50", u50, "s"),
            Result(name, "replan_over_unified_planning", r50 / u50, "1"),
        ]
        print(
            f"    rearrange {n}: first plan p50 {f50 * 1e3:.1f} ms, replan p50 {r50 * 1e3:.1f}"
            f" p95 {r95 * 1e3:.1f} ms; unified-planning's Fast Downward p50 {u50 * 1e3:.0f} ms"
            f" ({r50 / u50:.3f}x)",
            flush=True,
        )
    return out


def _replan_latency(samples: int = 40) -> list[Result]:
    """Facts published by a fake validator; the real task planner process replans."""
    endpoint = free_endpoint()
    router = Router([endpoint])
    data = REPO_ROOT / ".bench" / "task_planner_data"
    env = {**os.environ, "SMMP_ZENOH_MODE": "client", "SMMP_DATA_DIR": str(data)}
    subprocess.run(["rm", "-rf", str(data)], check=False)
    proc = subprocess.Popen(
        [sys.executable, "-m", "services.task_planner", "--connect", endpoint],
        cwd=REPO_ROOT,
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    bus = Bus(BusSettings(connect=[endpoint]), "bench")
    latencies: list[float] = []
    stop = threading.Event()
    try:
        # the bench answers the validator's snapshot query with changing facts
        states = [
            ["(closed cabinet)", "(handempty)", "(inside tea_can cabinet)"],
            ["(closed cabinet)", "(handempty)", "(on tea_can desk)"],
            ["(open cabinet)", "(handempty)", "(on tea_can desk)"],
        ]
        last_sent = {"t": 0.0, "i": 0}
        first_plan: dict[str, float] = {}
        done = threading.Event()

        def snapshot(_q, responder) -> None:
            i = last_sent["i"]
            last_sent["i"] += 1
            last_sent["t"] = time.perf_counter()
            responder.reply(FactSet(stamp=0.0, version=i + 1, facts=states[i % len(states)]))

        def refuse(request, responder) -> None:  # a motion planner that refuses at once
            responder.reply(
                MotionPlanReply(
                    request_id=request.request_id,
                    ok=False,
                    error=MotionPlanError(kind="infeasible", reason="bench"),
                )
            )

        bus.queryable(topics.FACTS_SNAPSHOT, snapshot)
        bus.queryable(topics.MOTION_PLAN, refuse)

        def on_plan(plan: TaskPlan) -> None:
            if plan.goal_id not in first_plan:
                # the facts answered just before are what this plan was made from
                first_plan[plan.goal_id] = time.perf_counter() - last_sent["t"]

        def on_status(status: GoalStatus) -> None:
            if status.status.value in ("succeeded", "failed"):
                done.set()

        bus.subscribe(topics.TASK_PLAN, on_plan)
        bus.subscribe(topics.GOAL_STATUS, on_status)
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and not bus.alive("task_planner"):
            time.sleep(0.1)
        # what perception would say: the robot and the objects where the scene puts them
        world = World(load_scene("household"), check_contacts=False)
        tracked = Tracker().update(world.ground_truth())
        publisher = bus.publisher(topics.TRACKED)
        t0 = time.monotonic()

        def perceive() -> None:  # at 50 Hz, with the clock advancing as perception's would
            while not stop.wait(0.02):
                publisher.put(tracked.model_copy(update={"stamp": time.monotonic() - t0}))

        threading.Thread(target=perceive, daemon=True).start()
        time.sleep(0.5)
        for k in range(samples):
            done.clear()
            reply = bus.query(
                topics.GOAL_SUBMIT, GoalRequest(facts=["(holding tea_can)"], id=f"b{k}"), timeout=10
            )
            assert reply.accepted
            done.wait(30)
            if f"b{k}" in first_plan:
                latencies.append(first_plan[f"b{k}"])
    finally:
        stop.set()
        proc.terminate()
        proc.wait(10)
        bus.close()
        router.close()
    p50, p95 = percentiles(latencies, 50, 95)
    print(
        f"    replan latency: p50 {p50 * 1e3:.1f} ms p95 {p95 * 1e3:.1f} ms "
        f"({len(latencies)} samples)",
        flush=True,
    )
    return [
        Result("task_planner.replan_latency.household", "p50", p50, "s"),
        Result("task_planner.replan_latency.household", "p95", p95, "s"),
        Result("task_planner.replan_latency.household", "samples", len(latencies), "1"),
    ]


def run() -> list[Result]:
    return _replan_latency() + _scaling()
