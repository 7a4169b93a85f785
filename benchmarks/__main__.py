"""``python -m benchmarks [name...]``: run the benchmarks, print, write .bench/results.json."""

from __future__ import annotations

import argparse
import importlib
import sys
import time

from benchmarks.common import RESULTS, show, write_results
from services.core.threads import single_threaded_numerics

BENCHMARKS = (
    "bus",
    "sim",
    "motion",
    "spots",
    "task",
    "mpc",
    "encounters",
    "households",
    "story",
)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks", description=__doc__)
    parser.add_argument("names", nargs="*", help=f"any of {', '.join(BENCHMARKS)} (default all)")
    args = parser.parse_args(argv)
    single_threaded_numerics()  # as every service process runs (services/node.py)
    unknown = set(args.names) - set(BENCHMARKS)
    if unknown:
        parser.error(f"unknown benchmark(s) {sorted(unknown)}; choose from {BENCHMARKS}")
    for name in args.names or BENCHMARKS:
        start = time.monotonic()
        print(f"[{name}]", flush=True)
        results = importlib.import_module(f"benchmarks.{name}").run()
        show(results)
        write_results(results)
        print(f"  ({time.monotonic() - start:.0f} s)", flush=True)
    print(f"results: {RESULTS}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
