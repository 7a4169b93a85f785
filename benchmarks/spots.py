"""Manipulation anywhere, in the kitchen: success rate and p50/p95 planning time per (action,
spot class) from seeded random free starts, every door and drawer open. Picks from the open
shelf (the coffee can), from the drawer (the tea box), and of the box from every support at a
spot class drawn per start (centre, edge, corner), a failed pick counted only where some grasp
is clear (:mod:`benchmarks.graspability`); places into the shelf and into the drawer
from where a pick from a support ended (that pick told where the object goes next)."""

from __future__ import annotations

import os

import numpy as np

from benchmarks.common import Result, fan_out
from benchmarks.graspability import GraspabilityOracle
from benchmarks.motion import _spot_cases, places_after_picks
from services.core.scene import load_scene
from services.motion_planner import MotionPlanner
from tests.harness.action_cases import (
    SPOT_CLASSES,
    make_pick_from,
)

# starts per class: 20 in `make bench`, 50 in `make bench-full`
SEEDS = int(os.environ.get("SMMP_BENCH_KITCHEN_SEEDS", "20"))
SUPPORTS = ("tea_table", "desk", "counter")
# (class, movable, holder): the containers' classes
HOLDERS = (("shelf", "coffee_can", "shelf"), ("drawer", "tea_box", "drawer_unit"))


def _picks_from(kind: str, movable: str, holder: str, seeds: int) -> list[Result]:
    """``movable`` picked from ``holder`` at spot class ``kind`` (a container's classes) or,
    where ``kind`` is None, at a class drawn per start (a support's)."""
    scene = load_scene("kitchen")
    name = f"kitchen.pick_from.{kind}" if kind else f"kitchen.pick_box_from.{holder}"
    cases = (
        make_pick_from(scene, movable, holder, kind or SPOT_CLASSES[seed % 3], seed)
        for seed in range(seeds)
    )
    return _spot_cases(MotionPlanner(scene), GraspabilityOracle(scene), name, cases)


def run() -> list[Result]:
    """Every class is a job of its own, ``WORKERS`` at a time (the plans timed beside another
    plan)."""
    calls: list = [(_picks_from, (kind, m, holder, SEEDS)) for kind, m, holder in HOLDERS]
    calls += [(_picks_from, (None, "tea_box", support, SEEDS)) for support in SUPPORTS]
    rng = np.random.default_rng(0)
    for kind, movable, holder in HOLDERS:
        starts = []
        for seed in range(SEEDS):
            source = SUPPORTS[int(rng.integers(0, len(SUPPORTS)))]
            spot = SPOT_CLASSES[int(rng.integers(0, len(SPOT_CLASSES)))]
            starts.append((seed, source, spot))
        name = f"kitchen.place_in.{kind}"
        calls.append((places_after_picks, ("kitchen", name, movable, holder, starts, holder)))
    return [result for results in fan_out(calls) for result in results]
