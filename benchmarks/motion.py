"""Motion planning: success rate and planning time per action over seeded random starts,
the QP backends compared on the same cases, the can placed on every support and into the
cabinet from the end of a pick, and the can picked from every spot class (centre,
edge, corner) of every support."""

from __future__ import annotations

import os
import time

import numpy as np

from benchmarks.common import Result, fan_out, percentiles
from benchmarks.graspability import GraspabilityOracle
from services.core.scene import load_scene
from services.motion_planner import MotionPlanner, PlanFailure, PlannerOptions
from services.motion_planner.sco import ScoOptions
from tests.harness.action_cases import (
    ACTIONS,
    PLACE_TARGETS,
    SPOT_CLASSES,
    ActionCase,
    make_case,
    make_pick_from_support,
    make_place_after_pick,
)

SEEDS = int(os.environ.get("SMMP_BENCH_MOTION_SEEDS", "50"))
SOLVER_SEEDS = int(os.environ.get("SMMP_BENCH_SOLVER_SEEDS", "10"))
SPOT_SEEDS = int(os.environ.get("SMMP_BENCH_SPOT_SEEDS", "50"))
SUPPORTS = ("tea_table", "desk")
PLACE_SEEDS = int(os.environ.get("SMMP_BENCH_PLACE_SEEDS", "20"))
REFERENCE_SOLVERS = (("osqp", "qp_osqp"), ("osqp-proxsuite", "qp_osqp_proxsuite"))


def _plan(planner: MotionPlanner, case) -> tuple[float, int | None]:
    """Wall time (s) of one plan with a 30 s budget, and its SCO iterations (None: failed)."""
    start = time.perf_counter()
    try:
        out = planner.plan(
            case.action, case.object, case.target, case.world, deadline=time.monotonic() + 30
        )
        iterations = out.sco.iterations
    except PlanFailure:
        iterations = None
    return time.perf_counter() - start, iterations


def _summary(name: str, times: list[float], iterations: list[int], cases: int) -> list[Result]:
    p50, p95 = percentiles(times, 50, 95)
    ok = len(iterations)
    print(f"    {name}: {ok}/{cases} p50 {p50:.3f} s p95 {p95:.3f} s", flush=True)
    return [
        Result(name, "success_rate", 100.0 * ok / cases, "%"),
        Result(name, "planning_time_p50", p50, "s"),
        Result(name, "planning_time_p95", p95, "s"),
        Result(name, "sco_iterations_median", float(np.median(iterations or [0])), "1"),
        Result(name, "cases", float(cases), "1"),
    ]


def _spot_cases(
    planner: MotionPlanner, oracle: GraspabilityOracle, name: str, cases
) -> list[Result]:
    """Picks from seeded starts, a failed one counted only if the oracle finds a grasp clear
    of everything (the rest set aside as ungraspable where the object stands); the times are
    the counted cases'."""
    times, iterations, all_cases, set_aside = [], [], 0, 0
    for case in cases:
        all_cases += 1
        elapsed, its = _plan(planner, case)
        if its is None and not (verdict := oracle(case)).graspable:
            set_aside += 1
            print(f"    {name}: set aside ({verdict.pair} at {verdict.clearance:.3f} m)")
            continue
        times.append(elapsed)
        if its is not None:
            iterations.append(its)
    results = _summary(name, times, iterations, len(times))
    results.append(Result(name, "set_aside_ungraspable", float(set_aside), "1"))
    rate = 100.0 * len(iterations) / max(all_cases, 1)
    results.append(Result(name, "success_rate_of_all_starts", rate, "%"))
    return results


def _action_times(solver: str, action: str, seeds: int) -> tuple[list[float], list[int]]:
    """One action of the household from ``seeds`` seeded starts with ``solver``'s QP path:
    the wall times (s) of all, the SCO iterations of those planned (a worker's job)."""
    scene = load_scene("household")
    planner = MotionPlanner(scene, options=PlannerOptions(sco=ScoOptions(solver=solver)))
    times, iterations = [], []
    for seed in range(seeds):
        elapsed, its = _plan(planner, make_case(scene, action, seed))
        times.append(elapsed)
        if its is not None:
            iterations.append(its)
    return times, iterations


def _spots_of(support: str, kind: str, seeds: int) -> list[Result]:
    """The can picked from one spot class of one support, from seeded random free starts
    (those where no grasp of the can is clear set aside, :mod:`benchmarks.graspability`)."""
    scene = load_scene("household")
    cases = (make_pick_from_support(scene, support, kind, seed) for seed in range(seeds))
    name = f"motion_planner.pick_from.{support}.{kind}"
    return _spot_cases(MotionPlanner(scene), GraspabilityOracle(scene), name, cases)


def places_after_picks(
    scene_name: str,
    name: str,
    movable: str,
    target: str,
    starts: list[tuple[int, str, str]],
    then_target: str | None = None,
) -> list[Result]:
    """``movable`` placed on or into ``target`` from where its pick from ``(seed, source
    support, spot class)`` ended (told ``then_target``): the executive's pick-place pairs.
    Starts whose pick fails are counted apart, not as failed places."""
    scene = load_scene(scene_name)
    planner = MotionPlanner(scene)
    times, iterations, skipped = [], [], 0
    for seed, source, kind in starts:
        start = make_place_after_pick(scene, source, kind, seed, planner, movable, then_target)
        if start is None:
            skipped += 1
            continue
        elapsed, its = _plan(planner, ActionCase(name, "place", movable, target, start))
        times.append(elapsed)
        if its is not None:
            iterations.append(its)
    results = _summary(name, times, iterations, len(times))
    return [*results, Result(name, "starts_whose_pick_failed", float(skipped), "1")]


def _place_starts(seeds: int) -> dict[str, list[tuple[int, str, str]]]:
    """Per place target, the seeded starts' (seed, source support, spot class)."""
    rng = np.random.default_rng(0)
    out: dict[str, list[tuple[int, str, str]]] = {}
    for target in PLACE_TARGETS:
        out[target] = []
        for seed in range(seeds):
            sources = [s for s in SUPPORTS if s != target]
            source = sources[int(rng.integers(0, 1 + (target == "cabinet")))]
            kind = SPOT_CLASSES[int(rng.integers(0, len(SPOT_CLASSES)))]
            out[target].append((seed, source, kind))
    return out


def _ratios(ours: dict, reference: dict, prefix: str, tag: str) -> list[Result]:
    """Per action, our planning time p50 over the reference's on the same starts (the
    reference's, the first of ours), both from this run."""
    out = []
    for action, times in reference.items():
        ratio = float(np.median(ours[action][: len(times)]) / np.median(times))
        out.append(Result(f"{prefix}.{action}", f"planning_time_over_{tag}", ratio, "ratio"))
        print(f"    {action}: {ratio:.2f}x the time with {tag[3:]}", flush=True)
    return out


def run() -> list[Result]:
    """Every group of starts is a job of its own, ``WORKERS`` at a time (2: the plans are
    timed beside another plan, as the households' goals are)."""
    ours = ScoOptions().solver
    # the QP path against OSQP alone, and against OSQP with dense ProxQP behind it (the
    # default until 2026-12-21)
    runs = [(ours, "", SEEDS)] + [(s, t, SOLVER_SEEDS) for s, t in REFERENCE_SOLVERS]
    action_jobs = [(solver, action, seeds) for solver, _, seeds in runs for action in ACTIONS]
    spot_jobs = [(support, kind, SPOT_SEEDS) for support in SUPPORTS for kind in SPOT_CLASSES]
    place_jobs = list(_place_starts(PLACE_SEEDS).items())
    jobs = [(_action_times, j) for j in action_jobs] + [(_spots_of, j) for j in spot_jobs]
    jobs += [
        (places_after_picks, ("household", f"motion_planner.place_on.{t}", "tea_can", t, st))
        for t, st in place_jobs
    ]
    answers = fan_out(jobs)
    results: list[Result] = []
    times_of: dict[str, dict[str, list[float]]] = {}
    for _, tag, seeds in runs:
        prefix = f"motion_planner.{tag}" if tag else "motion_planner"
        times_of[tag] = {}
        for action in ACTIONS:
            times, iterations = next(answers)
            results += _summary(f"{prefix}.{action}", times, iterations, seeds)
            times_of[tag][action] = times
        if tag:
            results += _ratios(times_of[""], times_of[tag], "motion_planner", tag)
    for answer in answers:
        results += answer
    return results
