"""Fig. 5a's pick in closed loop in a process of its own, as JSON on stdout: which BLASFEO
HPIPM ran on (``SMMP_BLASFEO`` chooses), the files mapped, the commands and the solve times.
``python -m tests.harness.pick_loop [SECONDS]`` (the scenario's own limit without one); the
BLASFEO test and the MPC bench compare one library with the other through it."""

from __future__ import annotations

import json
import sys

from services.core.robot_model import load_robot
from services.core.scene import load_scene
from services.mpc import blasfeo
from services.mpc.controller import Controller
from tests.harness.fig5 import run_scenario


def main(argv: list[str]) -> None:
    limit = {"limit_s": float(argv[0])} if argv else {}
    run = run_scenario("pick", Controller(load_robot(), load_scene("closet")), "mpc", **limit)
    json.dump(
        {
            "choice": blasfeo.load().kind,
            "mapped": [str(p) for p in blasfeo.mapped()],
            "commands": [c.tolist() for c in run.commands],
            "solve_ms": run.solve_ms,
        },
        sys.stdout,
    )


if __name__ == "__main__":
    main(sys.argv[1:])
