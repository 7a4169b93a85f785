"""Run by an installed smmp's interpreter (tests/test_wheel.py), by path, so that the checkout
is not on sys.path: the package must come from site-packages, with its data, and plan.

Plans a pick of the cabinet's handle with the motion planner's default options, then again
with PIQP (the default QP solver) made to fail every QP so that the OSQP fallback must carry
the plan (the image once had no osqp). Prints one JSON line of what it saw; exits non-zero on
a failure.
"""

from __future__ import annotations

import dataclasses
import json
import sys
import time

import services
from services.assets import pddl_dir, robots_dir
from services.core.scene import load_scene
from services.motion_planner import MotionPlanner, qp
from services.sim.world import World


def plan_pick(scene) -> float:
    world = World(scene).ground_truth()  # the robot where the scene starts it
    start = time.perf_counter()
    MotionPlanner(scene).plan("pick", "cabinet", None, world, deadline=time.monotonic() + 60)
    return time.perf_counter() - start


def main() -> int:
    scene = load_scene("household")
    default_s = plan_pick(scene)

    osqp_calls = 0
    osqp_solve = qp.Osqp.solve
    piqp_solve = qp.Piqp.solve

    def refuse(self, problem, z0=None):
        return dataclasses.replace(piqp_solve(self, problem, z0), ok=False)

    def count(self, problem, z0=None):
        nonlocal osqp_calls
        osqp_calls += 1
        return osqp_solve(self, problem, z0)

    qp.Piqp.solve, qp.Osqp.solve = refuse, count
    fallback_s = plan_pick(scene)
    print(
        json.dumps(
            {
                "package": services.__file__,
                "robots": str(robots_dir()),
                "pddl": str(pddl_dir()),
                "default_s": default_s,
                "fallback_s": fallback_s,
                "osqp_calls": osqp_calls,
            }
        )
    )
    return 0 if osqp_calls > 0 else 1


if __name__ == "__main__":
    sys.exit(main())
