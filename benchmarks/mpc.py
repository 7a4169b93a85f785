"""MPC: solve time (p50, p99, max), the whole tick's time, iterations and missed 50 ms
deadlines over the two Fig. 5 closed loops at N = 100 (lockstep, in-process), the RTI's cost
gap to converged Ipopt on the same problems, sampled along the loop, and Fig. 5a's pick
among crowds of six and eight."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager

import numpy as np

from benchmarks import REPO_ROOT
from benchmarks.common import Result, percentiles
from services.core.robot_model import load_robot
from services.core.scene import load_scene
from services.mpc import blasfeo
from services.mpc.controller import Controller
from services.mpc.ocp import Ocp
from services.mpc.solver import HorizonSolver
from tests.harness.fig5 import CROWD, CROWD_OF_EIGHT, run_scenario

GAP_EVERY = 20  # ticks between cost-gap samples


def _cost_gaps(controller: Controller, action: str) -> tuple[list[float], list[float]]:
    """Record (xi0, P) along the RTI loop, then solve each sample with Ipopt to convergence:
    the RTI's relative cost gaps, and Ipopt's solve times (ms, its first warm-started solve)."""
    samples: list[tuple[HorizonSolver, np.ndarray, np.ndarray, float]] = []
    for solver in (controller.whole, controller.base):
        original = solver.solve

        def wrapped(xi0, P, guide=None, *, _orig=original, _solver=solver):
            res = _orig(xi0, P, guide)
            if res.ok and len(samples) < 1000 and (len(samples) % 1 == 0):
                samples.append((_solver, xi0.copy(), P.copy(), _solver.cost(_solver.W, P)))
            return res

        solver.solve = wrapped
    try:
        run_scenario(action, controller, "mpc")
    finally:
        for solver in (controller.whole, controller.base):
            del solver.solve
    gaps, ipopt_ms = [], []
    references = {}
    for i, (solver, xi0, P, rti_cost) in enumerate(samples):
        if i % GAP_EVERY:
            continue
        key = id(solver)
        if key not in references:
            ref = HorizonSolver(
                Ocp(controller.robot, controller.opts, solver.ocp.base_only), "ipopt"
            )
            ref.set_limits(solver.u_hi, solver.z_lo, solver.z_hi)
            references[key] = ref
        ref = references[key]
        ref.reset()
        best = np.inf
        for k in range(3):  # warm-started re-solves until Ipopt settles
            start = time.perf_counter()
            out = ref.solve(xi0, P)
            if k == 0:
                ipopt_ms.append(1e3 * (time.perf_counter() - start))
            best = min(best, out.cost)
        gaps.append((rti_cost - best) / max(abs(best), 1e-9))
    return gaps, ipopt_ms


@contextmanager
def _timed_ticks(controller: Controller) -> Iterator[list[float]]:
    """Wall time (ms) of each of the controller's ticks inside the block: the solve, and what
    a tick does around it (the detour's search, the references, the arm's clearance)."""
    ticks: list[float] = []
    tick = controller.tick

    def timed(*args, **kwargs):
        start = time.perf_counter()
        out = tick(*args, **kwargs)
        ticks.append(1e3 * (time.perf_counter() - start))
        return out

    controller.tick = timed
    try:
        yield ticks
    finally:
        del controller.tick


def _crowd(controller: Controller, crowd: list, label: str) -> list[Result]:
    """Fig. 5a's pick with more people around the robot's way (the detour searched most
    ticks): solve and tick times."""
    with _timed_ticks(controller) as ticks:
        run_ = run_scenario("pick", controller, "mpc", crowd=crowd)
    t, k = np.array(run_.solve_ms[1:]), np.array(ticks[1:])
    p50, p99 = percentiles(t, 50, 99)
    k50, k99 = percentiles(k, 50, 99)
    name = f"mpc.fig5_pick_crowd_of_{label}.N100"
    print(
        f"    pick, crowd of {label}: solve p50 {p50:.1f} ms p99 {p99:.1f} ms; tick p50 {k50:.1f}"
        f" ms p99 {k99:.1f} ms, {int((k > 50.0).sum())} ticks past 50 ms; "
        f"{'reached the goal' if run_.success else 'did not reach the goal'}, nearest person "
        f"{run_.min_distance:.3f} m",
        flush=True,
    )
    return [
        Result(name, "solve_time_p50", p50, "ms"),
        Result(name, "solve_time_p99", p99, "ms"),
        Result(name, "tick_time_p50", k50, "ms"),
        Result(name, "tick_time_p99", k99, "ms"),
        Result(name, "ticks_past_50ms", float((k > 50.0).sum()), "1"),
        Result(name, "success", float(run_.success), "1"),
        Result(name, "min_pedestrian_distance", run_.min_distance, "m"),
    ]


def _generic_blasfeo(p50: float, p99: float) -> list[Result]:
    """The pick's solve on casadi's own BLASFEO, measured now: the reference of the AVX2 one."""
    done = subprocess.run(
        [sys.executable, "-m", "tests.harness.pick_loop"],
        cwd=REPO_ROOT,
        env={**os.environ, "PYTHONPATH": str(REPO_ROOT), "SMMP_BLASFEO": "casadi"},
        capture_output=True,
        text=True,
        check=True,
    )
    seen = json.loads(done.stdout)
    # the first, converged solve is made before the loop
    g50, g99 = percentiles(seen["solve_ms"][1:], 50, 99)
    name = "mpc.fig5_pick.N100"
    print(
        f"    pick on casadi's generic BLASFEO ({seen['choice']}): solve p50 {g50:.1f} ms p99 "
        f"{g99:.1f} ms; this run's over it {p50 / g50:.2f}x / {p99 / g99:.2f}x",
        flush=True,
    )
    return [
        Result(name, "generic_blasfeo_solve_time_p50", g50, "ms"),
        Result(name, "generic_blasfeo_solve_time_p99", g99, "ms"),
        Result(name, "over_generic_blasfeo_p50", p50 / g50, "ratio"),
    ]


def run() -> list[Result]:
    controller = Controller(load_robot(), load_scene("closet"))
    choice = blasfeo.load()
    print(f"    HPIPM's BLASFEO: {choice.kind} ({choice.reason})", flush=True)
    results = [Result("mpc.blasfeo", "avx2", float(choice.kind == "avx2"), "1")]
    for action in ("pick", "place"):
        with _timed_ticks(controller) as ticks:
            run_ = run_scenario(action, controller, "mpc")
        t = np.array(run_.solve_ms[1:])  # the first, converged solve is made before the loop
        p50, p99 = percentiles(t, 50, 99)
        k50, k99 = percentiles(ticks[1:], 50, 99)
        name = f"mpc.fig5_{action}.N100"
        results += [
            Result(name, "solve_time_p50", p50, "ms"),
            Result(name, "solve_time_p99", p99, "ms"),
            Result(name, "tick_time_p50", k50, "ms"),
            Result(name, "tick_time_p99", k99, "ms"),
            Result(name, "solve_time_max", float(t.max()), "ms"),
            Result(name, "first_solve", run_.solve_ms[0], "ms"),
            Result(name, "iterations_median", float(np.median(run_.iterations[1:])), "1"),
            Result(name, "missed_50ms_deadlines", float((t > 50.0).sum()), "1"),
            Result(name, "ticks", float(len(t)), "1"),
            Result(name, "min_pedestrian_distance", run_.min_distance, "m"),
            Result(name, "final_grasp_error", run_.position_error or float("nan"), "m"),
        ]
        gaps, ipopt_ms = _cost_gaps(controller, action)
        g50, gmax = percentiles(np.abs(gaps), 50, 100)
        i50 = percentiles(ipopt_ms, 50)[0]
        results += [
            Result(name, "rti_vs_ipopt_cost_gap_median", g50, "ratio"),
            Result(name, "rti_vs_ipopt_cost_gap_max", gmax, "ratio"),
            Result(name, "cost_gap_samples", float(len(gaps)), "1"),
            Result(name, "ipopt_solve_time_p50", i50, "ms"),
            Result(name, "rti_over_ipopt_time", p50 / i50, "ratio"),
        ]
        print(
            f"    {action}: p50 {p50:.1f} ms p99 {p99:.1f} ms max {t.max():.1f} ms (the tick"
            f" p50 {k50:.1f} ms p99 {k99:.1f} ms), gap median {g50:.2e}; converged Ipopt p50"
            f" {i50:.1f} ms ({p50 / i50:.3f}x)",
            flush=True,
        )
        if action == "pick" and choice.kind == "avx2":
            results += _generic_blasfeo(p50, p99)
    return results + _crowd(controller, CROWD, "six") + _crowd(controller, CROWD_OF_EIGHT, "eight")
