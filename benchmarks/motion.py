"""Motion planning: success rate and planning time per action over seeded random starts,
and the QP backends compared on the same cases."""

from __future__ import annotations

import os
import time

import numpy as np

from benchmarks.common import Result, percentiles
from services.core.scene import load_scene
from services.motion_planner import MotionPlanner, PlanFailure, PlannerOptions
from services.motion_planner.sco import ScoOptions
from tests.harness.action_cases import ACTIONS, make_case

SEEDS = int(os.environ.get("SMMP_BENCH_MOTION_SEEDS", "50"))
SOLVER_SEEDS = int(os.environ.get("SMMP_BENCH_SOLVER_SEEDS", "10"))


def _run(scene, solver: str, seeds: int, prefix: str) -> list[Result]:
    planner = MotionPlanner(scene, options=PlannerOptions(sco=ScoOptions(solver=solver)))
    results = []
    for action in ACTIONS:
        times, ok, iterations = [], 0, []
        for seed in range(seeds):
            case = make_case(scene, action, seed)
            start = time.perf_counter()
            try:
                out = planner.plan(
                    case.action,
                    case.object,
                    case.target,
                    case.world,
                    deadline=time.monotonic() + 30,
                )
                ok += 1
                iterations.append(out.sco.iterations)
            except PlanFailure:
                pass
            times.append(time.perf_counter() - start)
        p50, p95 = percentiles(times, 50, 95)
        name = f"{prefix}.{action}"
        results += [
            Result(name, "success_rate", 100.0 * ok / seeds, "%"),
            Result(name, "planning_time_p50", p50, "s"),
            Result(name, "planning_time_p95", p95, "s"),
            Result(name, "sco_iterations_median", float(np.median(iterations or [0])), "1"),
            Result(name, "cases", float(seeds), "1"),
        ]
        print(f"    {name}: {ok}/{seeds} p50 {p50:.3f} s p95 {p95:.3f} s", flush=True)
    return results


def run() -> list[Result]:
    scene = load_scene("household")
    results = _run(scene, "proxsuite", SEEDS, "motion_planner")
    results += _run(scene, "osqp", SOLVER_SEEDS, "motion_planner.qp_osqp")
    return results
