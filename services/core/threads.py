"""One thread for the numerical libraries of a service process.

Each service is a process of its own, on a machine whose cores the services share (here 2
cores, 8 services), and each already does its numerics on one thread. OpenBLAS's default, a
thread per core, makes numpy's small matrix products wake and spin a thread on every core: the
motion planner alone then took both cores and planned slower (an open-door plan 1.38 s against
0.99 s single-threaded, same starts, this machine).
"""

from __future__ import annotations

import os

from threadpoolctl import threadpool_limits

__all__ = ["single_threaded_numerics"]


_POOL_SIZES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


def single_threaded_numerics() -> None:
    """Limit the BLAS and OpenMP pools of this process to one thread, from now on: those
    loaded already (threadpoolctl), and those loaded later (scipy's own OpenBLAS reads its
    size from the environment when it loads)."""
    for name in _POOL_SIZES:
        os.environ.setdefault(name, "1")
    threadpool_limits(limits=1)
