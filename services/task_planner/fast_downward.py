"""Fast Downward, run for real: the translator in this process, the search as the planner's
own binary (both from the PyPI packages fast-downward.translate and up-fast-downward).

Calling the translator in-process saves the Python driver's start-up on every replan. The
search is a portfolio: ``astar(hmax())`` first, an admissible heuristic that supports the
domain's conditional effects (LM-cut does not), so plans are shortest; if it has not finished
within ``optimal_budget`` (large rearrangements), greedy best-first search with the FF
heuristic, which scales. An exhausted search proves the goal unreachable from the state.
"""

from __future__ import annotations

import contextlib
import io
import subprocess
import tempfile
import threading
import time
from dataclasses import dataclass
from pathlib import Path

import up_fast_downward

__all__ = ["FastDownward", "PlannerError", "SearchResult"]

BINARY = Path(up_fast_downward.__file__).parent / "downward/builds/release/bin/downward"
_TRANSLATOR_LOCK = threading.Lock()  # the translator keeps its options in a module global


class PlannerError(RuntimeError):
    """Fast Downward could not be run, or failed for another reason than unsolvability."""


@dataclass(frozen=True)
class SearchResult:
    solved: bool
    actions: list[tuple[str, tuple[str, ...]]]
    translate_time: float  # s
    search_time: float  # s
    reason: str = ""


OPTIMAL = "astar(hmax())"
SATISFICING = "lazy_greedy([ff()], preferred=[ff()])"


class FastDownward:
    def __init__(
        self,
        domain: Path,
        timeout: float = 20.0,
        optimal_budget: float = 0.5,
        searches: list[tuple[str, float]] | None = None,
    ):
        self.domain = Path(domain)
        self.timeout = timeout
        self.searches = searches or [(OPTIMAL, optimal_budget), (SATISFICING, timeout)]
        if not BINARY.exists():
            raise PlannerError(f"no Fast Downward search binary at {BINARY}")

    def translate(self, problem: str, workdir: Path) -> str:
        from fast_downward.translate import main as translate_main
        from fast_downward.translate import normalize, options, pddl_parser

        problem_path = workdir / "problem.pddl"
        problem_path.write_text(problem)
        with _TRANSLATOR_LOCK, contextlib.redirect_stdout(io.StringIO()):
            options.set_options(
                [str(self.domain), str(problem_path), "--sas-file", str(workdir / "output.sas")]
            )
            task = pddl_parser.open(
                domain_filename=str(self.domain), problem_filename=str(problem_path)
            )
            normalize.normalize(task)
            sas = translate_main.pddl_to_sas(task)
            out = io.StringIO()
            sas.output(out)
        return out.getvalue()

    def plan(self, problem: str) -> SearchResult:
        with tempfile.TemporaryDirectory(prefix="smmp-fd-") as tmp:
            work = Path(tmp)
            t0 = time.perf_counter()
            try:
                sas = self.translate(problem, work)
            except SystemExit as exc:  # the translator exits on unsolvable or bad input
                reason = (
                    "the translator proved the task unsolvable"
                    if exc.code in (0, None)
                    else f"the translator failed (exit {exc.code})"
                )
                return SearchResult(False, [], time.perf_counter() - t0, 0.0, reason)
            t1 = time.perf_counter()
            plan_file = work / "plan"
            for search, budget in self.searches:
                try:
                    run = subprocess.run(
                        [str(BINARY), "--search", search, "--internal-plan-file", str(plan_file)],
                        input=sas,
                        text=True,
                        capture_output=True,
                        timeout=budget,
                        cwd=work,
                    )
                except subprocess.TimeoutExpired:
                    continue  # on to the next, faster search
                if run.returncode in (11, 12):  # search unsolvable / unsolved incomplete
                    return SearchResult(
                        False,
                        [],
                        t1 - t0,
                        time.perf_counter() - t1,
                        "no sequence of pick and place reaches the goal",
                    )
                if run.returncode != 0 or not plan_file.exists():
                    raise PlannerError(
                        f"Fast Downward exited with {run.returncode}: "
                        f"{run.stdout[-400:]}{run.stderr[-400:]}"
                    )
                break
            else:
                return SearchResult(
                    False,
                    [],
                    t1 - t0,
                    time.perf_counter() - t1,
                    f"no plan found within {self.timeout:.0f} s",
                )
            actions = []
            for line in plan_file.read_text().splitlines():
                line = line.strip()
                if line.startswith("(") and line.endswith(")"):
                    name, *args = line[1:-1].split()
                    actions.append((name, tuple(args)))
            return SearchResult(True, actions, t1 - t0, time.perf_counter() - t1)
