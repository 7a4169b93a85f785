"""What every benchmark shares: percentiles, the results file, and the worker processes."""

from __future__ import annotations

import json
import os
from collections.abc import Callable, Iterator
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict, dataclass
from multiprocessing import get_context
from pathlib import Path
from typing import Any

import numpy as np

from benchmarks import REPO_ROOT

__all__ = ["RESULTS", "WORKERS", "Result", "fan_out", "percentiles", "write_results"]

RESULTS = REPO_ROOT / ".bench" / "results.json"
# jobs at a time, each in a process of its own: one per core of the bench machine (2)
WORKERS = int(os.environ.get("SMMP_BENCH_WORKERS", "2"))


@dataclass(frozen=True)
class Result:
    name: str
    metric: str
    value: float
    unit: str


def percentiles(values: list[float] | np.ndarray, *qs: float) -> list[float]:
    arr = np.asarray(values, dtype=float)
    if arr.size == 0:
        return [float("nan")] * len(qs)
    return [float(np.percentile(arr, q)) for q in qs]


def write_results(results: list[Result], path: Path = RESULTS) -> None:
    """Merge into the shared file: a rerun of one benchmark replaces only its own rows."""
    path.parent.mkdir(parents=True, exist_ok=True)
    old = json.loads(path.read_text()) if path.exists() else []
    names = {r.name for r in results}
    kept = [r for r in old if r["name"] not in names]
    path.write_text(json.dumps(kept + [asdict(r) for r in results], indent=2) + "\n")


def show(results: list[Result]) -> None:
    for r in results:
        print(f"  {r.name:<38} {r.metric:<22} {r.value:>12.4g} {r.unit}")


def _single_threaded(fn: Callable[..., Any], args: tuple) -> Any:
    from services.core.threads import single_threaded_numerics

    single_threaded_numerics()  # as in the parent and in every service process
    return fn(*args)


def fan_out(calls: list[tuple[Callable[..., Any], tuple]]) -> Iterator[Any]:
    """``fn(*args)`` for each ``(fn, args)`` of ``calls``, ``WORKERS`` at a time in spawned
    processes, answered in the calls' order. Each ``fn`` is a module-level function (pickled).

    The planners are single-threaded (BLAS threads off), so two jobs on two cores time as
    one would alone, up to the memory bus and the machine's other load; a figure measured
    with others at the same time says so in its bench's docstring."""
    with ProcessPoolExecutor(WORKERS, mp_context=get_context("spawn")) as pool:
        yield from pool.map(_single_threaded, *zip(*calls, strict=True))
