"""Benchmarks: ``make bench`` (``python -m benchmarks [name...]``) prints figures and writes
them to ``.bench/results.json`` as a list of ``{name, metric, value, unit}``."""
