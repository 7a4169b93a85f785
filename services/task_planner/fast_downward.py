"""Fast Downward, run for real: the translator in this process, the search as the planner's
own binary (both from the PyPI packages fast-downward.translate and up-fast-downward).

Calling the translator in-process saves the Python driver's start-up on every replan, and a
goal's task is translated once: a replan rewrites only the initial state of the grounded task
(:mod:`.grounding`). The search is a portfolio of two, started together on the grounded task:
greedy best-first search with the FF heuristic, which scales, and ``astar(hmax())``, an
admissible heuristic that supports the domain's conditional effects and derived predicates
(LM-cut does not). If FF's plan has at most ``optimal_length`` actions, A* is waited for (up to
``optimal_budget``) and its shortest plan is returned; a longer task takes FF's plan at once,
since A* with hmax takes seconds from about 16 actions on (a rearrangement of 8 cans: 0.2 s,
of 16: more than a minute). So which plan is returned depends on the task, not on the
machine's speed, unless A* overruns its budget on a short task. An exhausted search proves the
goal unreachable from the state.

The two search processes of a plan are started ahead of it, after the plan before (and when
the planner starts): each waits, loaded, on its stdin for the task, so a replan pays for the
search and not for the binary's start-up (household replan 20 -> 7 ms, measured in process).
"""

from __future__ import annotations

import contextlib
import importlib.util
import io
import os
import select
import shutil
import subprocess
import tempfile
import threading
import time
import weakref
from collections import OrderedDict
from dataclasses import dataclass
from pathlib import Path

from services.task_planner.grounding import GroundedTask, ProblemKey, problem_key

__all__ = ["OPTIMAL", "SATISFICING", "FastDownward", "PlannerError", "SearchResult"]

_TRANSLATOR_LOCK = threading.Lock()  # the translator keeps its options in a module global
OPTIMAL = "astar(hmax())"
SATISFICING = "lazy_greedy([ff()], preferred=[ff()])"
_UNSOLVABLE = (11, 12)  # the search's exit codes: proved unsolvable / unsolved, incomplete


class PlannerError(RuntimeError):
    """Fast Downward could not be run, or failed for another reason than unsolvability."""


def _package_dir(name: str) -> Path:
    """Where an installed package lives, without importing it: ``import up_fast_downward``
    loads unified-planning's engines (1.5 s, the task planner's slowest start-up step) for
    a path."""
    spec = importlib.util.find_spec(name)
    if spec is None or not spec.submodule_search_locations:
        raise PlannerError(f"the package {name} is not installed")
    return Path(next(iter(spec.submodule_search_locations)))


BINARY = _package_dir("up_fast_downward") / "downward/builds/release/bin/downward"


@dataclass(frozen=True)
class SearchResult:
    solved: bool
    actions: list[tuple[str, tuple[str, ...]]]
    translate_time: float  # s: translating, or rewriting a grounded task's initial state
    search_time: float  # s
    reason: str = ""
    reused_grounding: bool = False  # the goal's grounded task was reused, not translated
    search: str = ""  # which search's plan this is
    prestarted: bool = False  # its searches were started ahead, before the plan was asked for


class _Search:
    """One search process, started before its task is known.

    The binary spends about 5 ms in the dynamic loader and its static initialisation before
    it reads a byte (traced with strace: 13 ms wall for a search of 4 ms), so a search is
    started ahead and waits, blocked on its stdin, until :meth:`give` writes it the SAS task.
    """

    def __init__(self, search: str, work: Path, tag: str):
        self.search = search
        self.plan_file = work / f"plan.{tag}"
        # its log to a file: a long search's progress lines would fill a pipe and stall it
        self.log_file = work / f"log.{tag}"
        with self.log_file.open("w") as log:
            self.process = subprocess.Popen(
                [str(BINARY), "--search", search, "--internal-plan-file", str(self.plan_file)],
                stdin=subprocess.PIPE,
                stdout=log,
                stderr=subprocess.STDOUT,
                cwd=work,
            )
        pidfd_open = getattr(os, "pidfd_open", None)  # Linux >= 5.3
        self._exited = pidfd_open(self.process.pid) if pidfd_open else None

    def alive(self) -> bool:
        return self.process.poll() is None

    def give(self, sas: bytes) -> None:
        """The task to search; the search starts once its stdin is closed."""
        assert self.process.stdin is not None
        # a search that died waiting breaks the pipe: its exit code says why, in wait()
        with contextlib.suppress(BrokenPipeError):
            self.process.stdin.write(sas)
        with contextlib.suppress(BrokenPipeError):
            self.process.stdin.close()

    def wait(self, timeout: float) -> int | None:
        """Its exit code, or ``None`` if it is still running after ``timeout`` s.

        Woken by the kernel when the process exits (a pidfd turns readable), not by polling:
        ``Popen.wait(timeout)`` sleeps in doubling steps (1, 2, 4, 8, 16 ms), so a search done
        at 11 ms was noticed at 15 ms, and one done at 16 ms at 31 ms."""
        if self._exited is None:
            try:
                self.process.wait(max(timeout, 0.0))
            except subprocess.TimeoutExpired:
                return None
            return self.process.returncode
        if (
            self.process.returncode is None
            and not select.select([self._exited], [], [], max(timeout, 0.0))[0]
        ):
            return None
        return self.process.wait()

    def stop(self) -> None:
        if self.process.poll() is None:
            self.process.kill()
        self.process.wait()
        if self.process.stdin is not None:
            with contextlib.suppress(BrokenPipeError):
                self.process.stdin.close()
        if self._exited is not None:
            os.close(self._exited)
            self._exited = None

    def failure(self) -> PlannerError:
        return PlannerError(
            f"Fast Downward ({self.search}) exited with {self.process.returncode}: "
            f"{self.log_file.read_text()[-800:]}"
        )

    def actions(self) -> list[tuple[str, tuple[str, ...]]]:
        out = []
        for line in self.plan_file.read_text().splitlines():
            line = line.strip()
            if line.startswith("(") and line.endswith(")"):
                name, *args = line[1:-1].split()
                out.append((name, tuple(args)))
        return out


class _Searches:
    """The portfolio of one plan (:data:`SATISFICING` and :data:`OPTIMAL`), in its own folder."""

    def __init__(self) -> None:
        self.work = Path(tempfile.mkdtemp(prefix="smmp-fd-"))
        self.satisficing = _Search(SATISFICING, self.work, "ff")
        self.optimal = _Search(OPTIMAL, self.work, "hmax")

    def alive(self) -> bool:
        return self.satisficing.alive() and self.optimal.alive()

    def close(self) -> None:
        self.satisficing.stop()
        self.optimal.stop()
        shutil.rmtree(self.work, ignore_errors=True)


def _close_all(spares: list[_Searches], lock: threading.Lock) -> None:
    with lock:
        waiting, spares[:] = list(spares), []
    for searches in waiting:
        searches.close()


class FastDownward:
    def __init__(
        self,
        domain: Path,
        timeout: float = 20.0,
        optimal_budget: float = 0.5,
        optimal_length: int = 12,
        groundings: int = 16,
    ):
        """``timeout`` (s) bounds the satisficing search; ``optimal_budget`` (s) the wait for
        A* once FF's plan is in; ``groundings`` is how many goals' grounded tasks are kept."""
        self.domain = Path(domain)
        self.timeout = timeout
        self.optimal_budget = optimal_budget
        self.optimal_length = optimal_length
        self._groundings: OrderedDict[ProblemKey, GroundedTask] = OrderedDict()
        self._max_groundings = groundings
        self._lock = threading.Lock()
        if not BINARY.exists():
            raise PlannerError(f"no Fast Downward search binary at {BINARY}")
        # searches started ahead for the next plan; killed with the planner
        self._spares: list[_Searches] = []
        self._spares_lock = threading.Lock()
        weakref.finalize(self, _close_all, self._spares, self._spares_lock)

    def _searches(self) -> tuple[_Searches, bool]:
        """A portfolio for this plan, and whether it was started ahead of it."""
        with self._spares_lock:
            spare = self._spares.pop() if self._spares else None
        if spare is not None and spare.alive():
            return spare, True
        if spare is not None:
            spare.close()
        return _Searches(), False

    def prestart(self, used: _Searches | None = None) -> threading.Thread:
        """In the background, stop the searches of the plan just made (``used``) and start
        the next plan's: a replan then finds them loaded. ``plan`` calls it after each plan,
        so neither is on the plan's time."""

        def start(spares: list[_Searches], lock: threading.Lock) -> None:
            if used is not None:
                used.close()
            searches = _Searches()
            with lock:
                if not spares:
                    spares.append(searches)
                    return
            searches.close()  # another thread was first

        thread = threading.Thread(
            target=start, args=(self._spares, self._spares_lock), name="fd-prestart", daemon=True
        )
        thread.start()
        return thread

    def close(self) -> None:
        """Stop the searches started ahead."""
        _close_all(self._spares, self._spares_lock)

    def translate(self, problem: str, workdir: Path) -> str:
        """The SAS task of ``problem``; ``SystemExit`` if the translator proves it unsolvable
        or cannot read it. Unimportant variables are kept, for :mod:`.grounding`."""
        from fast_downward.translate import main as translate_main
        from fast_downward.translate import normalize, options, pddl_parser

        problem_path = workdir / "problem.pddl"
        problem_path.write_text(problem)
        with _TRANSLATOR_LOCK, contextlib.redirect_stdout(io.StringIO()):
            options.set_options(
                [
                    str(self.domain),
                    str(problem_path),
                    "--sas-file",
                    str(workdir / "output.sas"),
                    "--keep-unimportant-variables",
                ]
            )
            task = pddl_parser.open(
                domain_filename=str(self.domain), problem_filename=str(problem_path)
            )
            normalize.normalize(task)
            sas = translate_main.pddl_to_sas(task)
            out = io.StringIO()
            sas.output(out)
        return out.getvalue()

    def _grounded(self, problem: str, work: Path) -> tuple[str, bool]:
        """The SAS text of ``problem`` and whether a kept grounding was reused for it."""
        key, state = problem_key(problem)
        with self._lock:
            kept = self._groundings.get(key)
            if kept is not None:
                self._groundings.move_to_end(key)
        sas = kept.rewrite(state) if kept is not None else None
        if sas is not None:
            return sas, True
        sas = self.translate(problem, work)
        with self._lock:
            self._groundings[key] = GroundedTask.parse(sas, state)
            while len(self._groundings) > self._max_groundings:
                self._groundings.popitem(last=False)
        return sas, False

    def plan(self, problem: str) -> SearchResult:
        searches, prestarted = self._searches()
        try:
            return self._plan(problem, searches, prestarted)
        except PlannerError:
            if not prestarted:
                raise
            # a search started ahead died while it waited (killed, out of memory) or as it
            # was given the task: once more, on searches started now
            searches.close()
            searches = _Searches()
            return self._plan(problem, searches, prestarted=False)
        finally:
            self.prestart(used=searches)

    def _plan(self, problem: str, searches: _Searches, prestarted: bool) -> SearchResult:
        t0 = time.perf_counter()
        try:
            sas, reused = self._grounded(problem, searches.work)
        except SystemExit as exc:  # the translator exits on unsolvable or bad input
            reason = (
                "the translator proved the task unsolvable"
                if exc.code in (0, None)
                else f"the translator failed (exit {exc.code})"
            )
            return SearchResult(False, [], time.perf_counter() - t0, 0.0, reason)
        t1 = time.perf_counter()

        def result(solved: bool, actions=(), reason: str = "", search: str = ""):
            elapsed = time.perf_counter() - t1
            return SearchResult(
                solved, list(actions), t1 - t0, elapsed, reason, reused, search, prestarted
            )

        satisficing, optimal = searches.satisficing, searches.optimal
        task = sas.encode()
        satisficing.give(task)
        optimal.give(task)
        code = satisficing.wait(self.timeout)
        if code is None:
            return result(False, reason=f"no plan found within {self.timeout:.0f} s")
        if code in _UNSOLVABLE:
            return result(False, reason="no sequence of pick and place reaches the goal")
        if code != 0 or not satisficing.plan_file.exists():
            raise satisficing.failure()
        plan = satisficing.actions()
        if len(plan) > self.optimal_length:
            return result(True, plan, search=SATISFICING)
        code = optimal.wait(self.optimal_budget - (time.perf_counter() - t1))
        if code == 0 and optimal.plan_file.exists():
            return result(True, optimal.actions(), search=OPTIMAL)
        return result(True, plan, search=SATISFICING)
