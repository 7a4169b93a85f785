"""The Fig. 6 story through the whole stack in lockstep, as ``make demo`` runs it: start-up,
goal wall time against simulated time, CPU seconds per service, and the CPU that everything
but the motion planner takes while the clock is held for a plan."""

from __future__ import annotations

import os
import tempfile
import threading
import time
from pathlib import Path

from benchmarks.common import Result
from services import topics
from services.core.scene import load_scene
from services.core.story_file import load_story
from services.demo.run import triggers
from services.demo.story import Story
from services.launcher import Launcher
from tests.harness.stack import running_stack

_TICK = os.sysconf("SC_CLK_TCK")


def _cpu_seconds(pid: int) -> float:
    """User + system CPU (s) of a process so far; 0 once it is gone."""
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except OSError:
        return 0.0
    return (int(fields[11]) + int(fields[12])) / _TICK  # utime, stime


class _CpuWhileHeld:
    """Samples every service's CPU and whether a clock hold is up, every ``period`` s."""

    # a whole period inside a hold counts; plans take 0.1-0.4 s now, so a 0.25 s period
    # caught none of them in a fast hour (the CPU clock's 10 ms ticks bound it from below)
    def __init__(self, launcher: Launcher, period: float = 0.05) -> None:
        self.launcher, self.period = launcher, period
        self.holds: set[str] = set()
        self.held_wall = 0.0
        self.held_cpu: dict[str, float] = {}
        self._stop = threading.Event()
        assert launcher.bus is not None
        launcher.bus.watch_liveliness("*", self._on_hold, topics.clock_hold)
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def _on_hold(self, name: str, up: bool) -> None:
        (self.holds.add if up else self.holds.discard)(name)

    def cpu(self) -> dict[str, float]:
        return {
            name: _cpu_seconds(child.process.pid) if child.process else 0.0
            for name, child in self.launcher.children.items()
        }

    def _run(self) -> None:
        last, held = self.cpu(), bool(self.holds)
        while not self._stop.wait(self.period):
            now, still = self.cpu(), bool(self.holds)
            if held and still:  # a whole sample period inside a hold
                self.held_wall += self.period
                for name, seconds in now.items():
                    used = max(seconds - last.get(name, 0.0), 0.0)
                    self.held_cpu[name] = self.held_cpu.get(name, 0.0) + used
            last, held = now, still

    def stop(self) -> None:
        self._stop.set()
        self._thread.join()


def run(scene: str = "household", timeout: float = 600.0) -> list[Result]:
    told = load_story(load_scene(scene), None)
    start = time.monotonic()
    with (
        tempfile.TemporaryDirectory(prefix="smmp-story-") as tmp,
        running_stack(Path(tmp), scene) as (launcher, url),
    ):
        startup = time.monotonic() - start
        sampler = _CpuWhileHeld(launcher)
        story = Story(url, printer=lambda _s: None)
        try:
            story.triggers = triggers(told)
            submitted = time.monotonic()
            goal = story.wait(story.submit(told.goal).id, timeout)
            wall = time.monotonic() - submitted
            cpu = sampler.cpu()
        finally:
            sampler.stop()
            story.close()
    stamps = [e.stamp for e in story.events if getattr(e, "stamp", None) is not None]
    simulated = max(stamps) - min(stamps) if stamps else float("nan")
    total = time.monotonic() - start
    others = [n for n in sampler.held_cpu if n != "motion_planner"]
    held_share = (
        100.0 * sum(sampler.held_cpu[n] for n in others) / sampler.held_wall
        if sampler.held_wall
        else float("nan")
    )
    print(
        f"    {scene}: {goal.status}; start-up {startup:.0f} s, goal {wall:.1f} s wall for "
        f"{simulated:.1f} s simulated ({simulated / wall:.2f}x), {total:.0f} s in all",
        flush=True,
    )
    print(
        f"    while a plan held the clock ({sampler.held_wall:.1f} s): everything but the "
        f"planner {held_share:.1f} % of one core; CPU s per service: "
        + ", ".join(f"{n} {s:.1f}" for n, s in sorted(cpu.items(), key=lambda c: -c[1])),
        flush=True,
    )
    name = f"story.lockstep.{scene}"
    return [
        Result(name, "succeeded", float(goal.status == "succeeded"), "1"),
        Result(name, "startup_wall", startup, "s"),
        Result(name, "goal_wall", wall, "s"),
        Result(name, "goal_simulated", simulated, "s"),
        Result(name, "simulated_over_wall", simulated / wall, "x"),
        Result(name, "run_wall", total, "s"),
        Result(name, "held_wall", sampler.held_wall, "s"),
        Result(name, "cpu_while_held_but_planner", held_share, "% of a core"),
        *(Result(name, f"cpu_{n}", s, "s") for n, s in sorted(cpu.items())),
    ]
