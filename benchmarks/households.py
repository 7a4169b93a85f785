"""Generated households (``services.core.household_generator``), each with a random
rearrangement goal of 2-4 objects, through the real executive (Fast Downward), motion planner
and MPC in one process over the simulator (``tests.harness.in_process``): the goals' success
rate, the wall time per goal, and the contacts the simulator reported.

The goals run ``SMMP_BENCH_WORKERS`` at a time (2: one per core of the bench machine), each in
its own process, so a goal's wall time is measured beside another goal's."""

from __future__ import annotations

import os
import time
import uuid

from benchmarks.common import WORKERS, Result, fan_out, percentiles
from schemas import GoalState, GoalStatus
from services.core.household_generator import HouseholdOptions, generate_household
from services.core.scene import build_scene
from services.task_planner.domain import VkcDomain
from services.task_planner.executive import Executive
from services.task_planner.fast_downward import FastDownward
from tests.harness.in_process import InProcessPorts

# 40 in `make bench` (its first 20 all succeeded while 7 of the next 20 failed: 2026-12-25),
# 100 in `make bench-full`
HOUSEHOLDS = int(os.environ.get("SMMP_BENCH_HOUSEHOLDS", "40"))
OPTIONS = HouseholdOptions(movables=(2, 4))


def run_household(seed: int) -> tuple[GoalStatus, float, list[str], list[str]]:
    """The goal of household ``seed`` run to its end: its status, the wall time (s), the
    simulator's contacts, and the goal's facts."""
    household = generate_household(seed, OPTIONS)
    scene = build_scene(household.scene)
    domain = VkcDomain(scene)
    ports = InProcessPorts(scene)
    now = time.time()
    status = GoalStatus(
        id=uuid.uuid4().hex[:12],
        facts=household.goal,
        status=GoalState.queued,
        created=now,
        updated=now,
    )
    start = time.perf_counter()
    status = Executive(domain, FastDownward(domain.path), ports).run(status)
    return status, time.perf_counter() - start, ports.contacts, household.goal


def _run_in_worker(seed: int) -> tuple[int, GoalState, str | None, float, int, list[str], int]:
    """``run_household`` in a worker process, its answer as plain values."""
    status, wall, contacts, goal = run_household(seed)
    return seed, status.status, status.reason, wall, len(contacts), goal, len(status.plans)


def run() -> list[Result]:
    succeeded, walls, contact_goals = 0, [], 0
    for answer in fan_out([(_run_in_worker, (seed,)) for seed in range(HOUSEHOLDS)]):
        seed, state, reason, wall, contacts, goal, plans = answer
        ok = state is GoalState.succeeded
        succeeded += ok
        walls.append(wall)
        contact_goals += bool(contacts)
        why = "" if ok else f": {reason}"
        print(
            f"    household {seed}: {state.value} in {wall:.0f} s, {' '.join(goal)}, "
            f"{plans} plan(s), {contacts} contact step(s){why}",
            flush=True,
        )
    p50, p95 = percentiles(walls, 50, 95)
    name = "households"
    return [
        Result(name, "success_rate", 100.0 * succeeded / HOUSEHOLDS, "%"),
        Result(name, "wall_time_p50", p50, "s"),
        Result(name, "wall_time_p95", p95, "s"),
        Result(name, "goals_with_contacts", float(contact_goals), "1"),
        Result(name, "households", float(HOUSEHOLDS), "1"),
        Result(name, "goals_at_a_time", float(WORKERS), "1"),
    ]
