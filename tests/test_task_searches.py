"""Fast Downward's search processes are started ahead of the plan that uses them: a replan
finds them loaded and waiting on their input, a spare that died is replaced, and the planner
leaves no process behind."""

from __future__ import annotations

import gc
import os
import signal
import subprocess
import sys

import pytest

from services.core.scene import load_scene
from services.task_planner.domain import VkcDomain
from services.task_planner.fast_downward import SATISFICING, FastDownward, _Search, _Searches
from tests import REPO_ROOT

GOAL = ["(on tea_can tea_table)", "(closed cabinet)"]
START = ["(closed cabinet)", "(handempty)", "(inside tea_can cabinet)"]
MOVED = ["(closed cabinet)", "(handempty)", "(on tea_can desk)"]


@pytest.fixture(scope="module")
def domain():
    return VkcDomain(load_scene("household"))


def _names(result):
    return [" ".join([n, *a]) for n, a in result.actions]


def _spare_pids(planner: FastDownward) -> list[int]:
    # the processes themselves are what the test is about; the planner does not list them
    return [
        search.process.pid
        for searches in planner._spares
        for search in (searches.satisficing, searches.optimal)
    ]


def _running(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except FileNotFoundError:
        return False


def test_a_replan_uses_the_searches_started_ahead_and_plans_as_a_cold_start(domain):
    planner = FastDownward(domain.path)
    first = planner.plan(domain.problem(START, GOAL))
    assert first.solved and not first.prestarted
    planner.prestart().join()
    waiting = _spare_pids(planner)
    assert len(waiting) == 2 and all(_running(pid) for pid in waiting)
    replan = planner.plan(domain.problem(MOVED, GOAL))
    cold = FastDownward(domain.path).plan(domain.problem(MOVED, GOAL))
    assert replan.prestarted and replan.reused_grounding
    assert _names(replan) == _names(cold) == ["pick tea_can", "place tea_can tea_table"]
    planner.close()


def test_the_planner_stops_its_spares_when_closed_or_dropped(domain):
    planner = FastDownward(domain.path)
    planner.prestart().join()
    closed = _spare_pids(planner)
    planner.close()
    assert closed and not any(_running(pid) for pid in closed)
    dropped = FastDownward(domain.path)
    dropped.prestart().join()
    gone = _spare_pids(dropped)
    del dropped
    gc.collect()
    assert gone and not any(_running(pid) for pid in gone)


def _kill_spares(planner: FastDownward) -> None:
    pids = _spare_pids(planner)
    for pid in pids:
        os.kill(pid, signal.SIGKILL)
    for searches in planner._spares:
        for search in (searches.satisficing, searches.optimal):
            search.process.wait(10)


def test_a_spare_that_died_waiting_is_replaced_by_a_fresh_search(domain):
    planner = FastDownward(domain.path)
    planner.prestart().join()
    _kill_spares(planner)
    result = planner.plan(domain.problem(MOVED, GOAL))
    assert result.solved and not result.prestarted
    assert _names(result) == ["pick tea_can", "place tea_can tea_table"]
    planner.close()


def test_a_spare_that_dies_as_it_is_given_the_task_is_planned_again(domain, monkeypatch):
    """Dead after the planner looked: the search fails, and the plan is made on fresh
    searches instead of failing the goal."""
    planner = FastDownward(domain.path)
    planner.prestart().join()
    _kill_spares(planner)
    monkeypatch.setattr(_Searches, "alive", lambda self: True)  # as it looked a moment before
    result = planner.plan(domain.problem(MOVED, GOAL))
    assert result.solved and not result.prestarted
    assert _names(result) == ["pick tea_can", "place tea_can tea_table"]
    planner.close()


def test_a_search_waits_for_its_task_and_its_exit_is_seen(domain, tmp_path):
    planner = FastDownward(domain.path)
    sas = planner.translate(domain.problem(MOVED, GOAL), tmp_path).encode()
    search = _Search(SATISFICING, tmp_path, "ff")
    assert search.wait(0.2) is None  # loaded, blocked on its stdin
    search.give(sas)
    assert search.wait(30) == 0
    assert [" ".join([n, *a]) for n, a in search.actions()] == [
        "pick tea_can",
        "place tea_can tea_table",
    ]
    search.stop()
    broken = _Search(SATISFICING, tmp_path, "empty")
    broken.give(b"")  # no task at all: Fast Downward's input error, not a hang
    code = broken.wait(30)
    assert code is not None and code != 0
    assert "end of task" in broken.failure().args[0]
    broken.stop()


def test_the_task_planner_starts_without_loading_unified_planning():
    """Only the search binary's path is needed from up-fast-downward; importing the package
    loads unified-planning's engines, 1.5 s of the stack's slowest start-up."""
    loaded = subprocess.run(
        [
            sys.executable,
            "-c",
            "import sys, services.task_planner.node; print('unified_planning' in sys.modules)",
        ],
        cwd=REPO_ROOT,
        capture_output=True,
        text=True,
        check=True,
    ).stdout.strip()
    assert loaded == "False"
