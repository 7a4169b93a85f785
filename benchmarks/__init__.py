"""Benchmarks: ``make bench`` (``python -m benchmarks [name...]``) prints figures and writes
them to ``.bench/results.json`` as a list of ``{name, metric, value, unit}``."""

from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parent.parent
