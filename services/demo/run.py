"""``make demo``: a scene's story through the REST API.

The story (``robots/scenes/<scene>.story.yaml``, see ``services.core.story_file``) gives the
goal and what people do meanwhile: the household's is Fig. 6 (the can from the closed
cabinet to the tea table while a person moves it to the desk and reopens the cabinet), the
closet's Fig. 5 (the door opened while two people cross the robot's way). Prints the story,
writes an MCAP and plots, and exits 0 only when the goal's facts hold.
"""

from __future__ import annotations

import shutil
import time
from pathlib import Path

from services.core.scene import load_scene
from services.core.story_file import Story as StoryFile
from services.core.story_file import load_story
from services.demo.story import Story, Trigger
from services.launcher import SERVICES, Launcher, free_endpoint

__all__ = ["run_demo", "triggers"]


def triggers(story: StoryFile) -> list[Trigger]:
    """The story's interventions as the REST driver's triggers."""
    return [
        Trigger(
            step.during.action,
            step.during.occurrence,
            step.do.model_dump(mode="json", exclude_none=True),
            delay=step.during.delay,
        )
        for step in story.interventions
    ]


def _free_port() -> int:
    return int(free_endpoint().rsplit(":", 1)[1])


def run_demo(
    scene: str, clock: str, output: Path, timeout: float, story_file: Path | None = None
) -> int:
    loaded = load_scene(scene)
    told = load_story(loaded, story_file)  # before anything starts: a bad story is an error
    if output.exists():
        shutil.rmtree(output)
    output.mkdir(parents=True)
    port = _free_port()
    mcap = output / f"{loaded.name}.mcap"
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
        story.triggers = triggers(told)
        print(f"goal: {' '.join(told.goal)}")
        goal = story.wait(story.submit(told.goal).id, timeout)
        state = story.state()
        holds = set(told.goal) <= set(state.facts)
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
