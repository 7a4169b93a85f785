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
"""

from __future__ import annotations

import contextlib
import io
import subprocess
import tempfile
import threading
import time
from collections import OrderedDict
from dataclasses import dataclass
from pathlib import Path

import up_fast_downward

from services.task_planner.grounding import GroundedTask, ProblemKey, problem_key

__all__ = ["OPTIMAL", "SATISFICING", "FastDownward", "PlannerError", "SearchResult"]

BINARY = Path(up_fast_downward.__file__).parent / "downward/builds/release/bin/downward"
_TRANSLATOR_LOCK = threading.Lock()  # the translator keeps its options in a module global
OPTIMAL = "astar(hmax())"
SATISFICING = "lazy_greedy([ff()], preferred=[ff()])"
_UNSOLVABLE = (11, 12)  # the search's exit codes: proved unsolvable / unsolved, incomplete


class PlannerError(RuntimeError):
    """Fast Downward could not be run, or failed for another reason than unsolvability."""


@dataclass(frozen=True)
class SearchResult:
    solved: bool
    actions: list[tuple[str, tuple[str, ...]]]
    translate_time: float  # s: translating, or rewriting a grounded task's initial state
    search_time: float  # s
    reason: str = ""
    reused_grounding: bool = False  # the goal's grounded task was reused, not translated
    search: str = ""  # which search's plan this is


class _Search:
    """One search process on the task in ``work``, its plan written to its own file."""

    def __init__(self, search: str, work: Path, tag: str):
        self.search = search
        self.plan_file = work / f"plan.{tag}"
        # its log to a file: a long search's progress lines would fill a pipe and stall it
        self.log_file = work / f"log.{tag}"
        with (work / "output.sas").open() as sas, self.log_file.open("w") as log:
            self.process = subprocess.Popen(
                [str(BINARY), "--search", search, "--internal-plan-file", str(self.plan_file)],
                stdin=sas,
                stdout=log,
                stderr=subprocess.STDOUT,
                cwd=work,
            )

    def wait(self, timeout: float) -> int | None:
        """Its exit code, or ``None`` if it is still running after ``timeout`` s."""
        try:
            self.process.wait(max(timeout, 0.0))
        except subprocess.TimeoutExpired:
            return None
        return self.process.returncode

    def stop(self) -> None:
        if self.process.poll() is None:
            self.process.kill()
        self.process.wait()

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
        with tempfile.TemporaryDirectory(prefix="smmp-fd-") as tmp:
            work = Path(tmp)
            t0 = time.perf_counter()
            try:
                sas, reused = self._grounded(problem, work)
            except SystemExit as exc:  # the translator exits on unsolvable or bad input
                reason = (
                    "the translator proved the task unsolvable"
                    if exc.code in (0, None)
                    else f"the translator failed (exit {exc.code})"
                )
                return SearchResult(False, [], time.perf_counter() - t0, 0.0, reason)
            (work / "output.sas").write_text(sas)
            t1 = time.perf_counter()

            def result(solved: bool, actions=(), reason: str = "", search: str = ""):
                elapsed = time.perf_counter() - t1
                return SearchResult(solved, list(actions), t1 - t0, elapsed, reason, reused, search)

            satisficing = _Search(SATISFICING, work, "ff")
            optimal = _Search(OPTIMAL, work, "hmax")
            try:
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
            finally:
                satisficing.stop()
                optimal.stop()
