"""``make demo``: the experiment of Fig. 6 through the REST API.

The goal ``(on tea_can tea_table)`` and ``(closed cabinet)`` with the can inside the closed
cabinet; while the robot closes the cabinet the human moves the can to the desk; while the
robot places the can (again) the human opens the cabinet; the robot replans each time.
Prints the story, writes an MCAP and plots, and exits 0 only when the final facts hold.
"""

from __future__ import annotations

import shutil
import time
from pathlib import Path

from services.demo.story import Story, Trigger
from services.launcher import SERVICES, Launcher, free_endpoint

GOAL = ["(on tea_can tea_table)", "(closed cabinet)"]
DESK = [1.8, 2.2, 0.8]


def fig6_triggers() -> list[Trigger]:
    return [
        Trigger(
            "place cabinet closed_pose",
            1,
            {"kind": "move_object", "object": "tea_can", "position": DESK},
        ),
        Trigger(
            "place tea_can tea_table", 2, {"kind": "set_joint", "object": "cabinet", "value": 1.57}
        ),
    ]


def _free_port() -> int:
    return int(free_endpoint().rsplit(":", 1)[1])


def run_demo(scene: str, clock: str, output: Path, timeout: float) -> int:
    if output.exists():
        shutil.rmtree(output)
    output.mkdir(parents=True)
    port = _free_port()
    mcap = output / "fig6.mcap"
    launcher = Launcher(
        services=SERVICES,
        scene=scene,
        clock=clock,
        endpoint=free_endpoint(),
        log_dir=output / "logs",
        env={"SMMP_DATA_DIR": str(output / "data"), "SMMP_GATEWAY_PORT": str(port)},
        extra_args={"recorder": ["--output", str(mcap)]},
    )
    start = time.monotonic()
    print(f"starting the router and {len(SERVICES)} services ({clock} clock) ...", flush=True)
    launcher.start()
    story = None
    try:
        missing = launcher.wait_healthy(240)
        if missing:
            print(f"not healthy: {missing}; see {output / 'logs'}")
            return 1
        print(f"all healthy after {time.monotonic() - start:.0f} s: {', '.join(launcher.alive())}")
        print(f"console: http://127.0.0.1:{port}/  live 3D view: ws://127.0.0.1:8765 (Foxglove)")
        story = Story(f"http://127.0.0.1:{port}", printer=lambda s: print(s, flush=True))
        story.triggers = fig6_triggers()
        print(f"goal: {' '.join(GOAL)}")
        goal = story.wait(story.submit(GOAL).id, timeout)
        state = story.state()
        holds = set(GOAL) <= set(state.facts)
        print(f"\ngoal {goal.id}: {goal.status}" + (f" ({goal.reason})" if goal.reason else ""))
        for plan in goal.plans:
            print(f"  plan v{plan.version} ({plan.reason}): {', '.join(plan.actions)}")
        print(f"final facts: {' '.join(state.facts)}")
        print(
            f"interventions: {len(story.interventions)}, replans: {len(goal.plans) - 1}, "
            f"collision events: {len(story.collisions())}"
        )
    finally:
        if story is not None:
            story.close()
        launcher.shutdown()
    from services.demo.plots import write_run_plots

    plots = write_run_plots(mcap, output)
    print(
        f"MCAP: {mcap} ({mcap.stat().st_size / 1e6:.1f} MB); plots: "
        + ", ".join(str(p) for p in plots)
    )
    print(f"wall time: {time.monotonic() - start:.0f} s")
    ok = goal.status == "succeeded" and holds
    print("demo: the goal holds" if ok else "demo: FAILED")
    return 0 if ok else 1
