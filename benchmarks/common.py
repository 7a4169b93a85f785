"""What every benchmark shares: percentiles and the results file."""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from benchmarks import REPO_ROOT

__all__ = ["RESULTS", "Result", "percentiles", "write_results"]

RESULTS = REPO_ROOT / ".bench" / "results.json"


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
