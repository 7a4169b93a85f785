"""Manipulation anywhere, in the kitchen: success rate and p50/p95 planning time per (action,
spot class) from seeded random free starts, every door and drawer open. Picks from the open
shelf (the coffee can), from the drawer (the tea box), and of the box from every support at a
spot class drawn per start (centre, edge, corner), a failed pick counted only where some grasp
is clear (:mod:`benchmarks.graspability`); places into the shelf and into the drawer
from where a pick from a support ended (that pick told where the object goes next)."""

from __future__ import annotations

import os

import numpy as np

from benchmarks.common import Result
from benchmarks.graspability import GraspabilityOracle
from benchmarks.motion import _plan, _spot_cases, _summary
from services.core.scene import load_scene
from services.motion_planner import MotionPlanner
from tests.harness.action_cases import (
    SPOT_CLASSES,
    ActionCase,
    make_pick_from,
    make_place_after_pick,
)

# starts per class: 20 in `make bench`, 50 in `make bench-full`
SEEDS = int(os.environ.get("SMMP_BENCH_KITCHEN_SEEDS", "20"))
KITCHEN_SEEDS = SEEDS
SUPPORTS = ("tea_table", "desk", "counter")
# (class, movable, holder): the containers' classes
HOLDERS = (("shelf", "coffee_can", "shelf"), ("drawer", "tea_box", "drawer_unit"))


def _cases(planner: MotionPlanner, name: str, cases) -> list[Result]:
    times, iterations = [], []
    for case in cases:
        elapsed, its = _plan(planner, case)
        times.append(elapsed)
        if its is not None:
            iterations.append(its)
    return _summary(name, times, iterations, len(times))


def run() -> list[Result]:
    scene = load_scene("kitchen")
    planner = MotionPlanner(scene)
    results: list[Result] = []
    oracle = GraspabilityOracle(scene)
    for kind, movable, holder in HOLDERS:
        cases = (make_pick_from(scene, movable, holder, kind, seed) for seed in range(SEEDS))
        results += _spot_cases(planner, oracle, f"kitchen.pick_from.{kind}", cases)
    for support in SUPPORTS:
        cases = (
            make_pick_from(scene, "tea_box", support, SPOT_CLASSES[seed % 3], seed)
            for seed in range(KITCHEN_SEEDS)
        )
        results += _spot_cases(planner, oracle, f"kitchen.pick_box_from.{support}", cases)
    rng = np.random.default_rng(0)
    for kind, movable, holder in HOLDERS:
        starts, skipped = [], 0
        for seed in range(KITCHEN_SEEDS):
            source = SUPPORTS[int(rng.integers(0, len(SUPPORTS)))]
            spot = SPOT_CLASSES[int(rng.integers(0, len(SPOT_CLASSES)))]
            world = make_place_after_pick(scene, source, spot, seed, planner, movable, holder)
            if world is None:
                skipped += 1
                continue
            starts.append(ActionCase(f"place-in-{kind}", "place", movable, holder, world))
        name = f"kitchen.place_in.{kind}"
        results += _cases(planner, name, starts)
        results.append(Result(name, "starts_whose_pick_failed", float(skipped), "1"))
    return results
