"""The QP backends of the trajectory optimizer on small problems with known answers."""

from __future__ import annotations

import numpy as np
import pytest

from services.motion_planner.qp import QpProblem, QpResult, WithFallback, make_solver
from services.motion_planner.sco import ScoOptions


def _problem(seed: int, n: int = 12, m: int = 8) -> QpProblem:
    rng = np.random.default_rng(seed)
    M = rng.normal(size=(n, n))
    C = rng.normal(size=(m, n))
    return QpProblem(
        H=M @ M.T + np.eye(n),
        g=rng.normal(size=n) * 5,
        A=np.zeros((0, n)),
        b=np.zeros(0),
        C=C,
        l=np.full(m, -1.0),
        u=np.full(m, 1.0),
        lb=np.full(n, -0.5),
        ub=np.full(n, 0.5),
    )


def _row_violation(p: QpProblem, z: np.ndarray) -> float:
    return float(np.abs(np.clip(p.C @ z, p.l, p.u) - p.C @ z).max())


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_backends_agree_and_respect_the_constraints(seed):
    p = _problem(seed)
    answers = {}
    for name in ("proxsuite-only", "osqp", "piqp"):
        result = make_solver(name).solve(p)
        assert result.ok, (name, result.status)
        assert _row_violation(p, result.z) < 1e-4
        assert np.all(result.z >= p.lb - 1e-4) and np.all(result.z <= p.ub + 1e-4)
        answers[name] = result.z
    assert np.allclose(answers["proxsuite-only"], answers["osqp"], atol=1e-3)
    assert np.allclose(answers["proxsuite-only"], answers["piqp"], atol=1e-5)
    # the answer is a minimizer: no feasible random perturbation lowers the cost
    z = answers["proxsuite-only"]
    cost = 0.5 * z @ p.H @ z + p.g @ z
    rng = np.random.default_rng(seed)
    for _ in range(200):
        w = np.clip(z + rng.normal(size=p.n) * 0.01, p.lb, p.ub)
        if np.all(p.C @ w >= p.l) and np.all(p.C @ w <= p.u):
            assert 0.5 * w @ p.H @ w + p.g @ w >= cost - 1e-6


class _Never:
    name = "never"

    def __init__(self) -> None:
        self.calls = 0

    def solve(self, problem: QpProblem, z0: np.ndarray | None = None) -> QpResult:
        self.calls += 1
        return QpResult(np.zeros(problem.n), False, "MAX_ITER_REACHED", 1000)


def test_fallback_stops_asking_a_solver_that_keeps_missing():
    first = _Never()
    solver = WithFallback(first, make_solver("osqp"), give_up=2)
    p = _problem(3)
    results = [solver.solve(p) for _ in range(5)]
    assert all(r.ok for r in results)
    assert first.calls == 2
    assert solver.fallbacks == 5


class _MissesNowAndThen:
    """A solver that misses the QPs numbered in ``misses`` (from 0) and solves the others."""

    name = "now-and-then"

    def __init__(self, misses: set[int]) -> None:
        self.misses, self.calls = misses, 0
        self.inner = make_solver("osqp")

    def solve(self, problem: QpProblem, z0: np.ndarray | None = None) -> QpResult:
        self.calls += 1
        if self.calls - 1 in self.misses:
            return QpResult(np.zeros(problem.n), False, "MAX_ITER_REACHED", 4000)
        return self.inner.solve(problem, z0)


def test_isolated_misses_do_not_send_the_rest_to_the_slow_solver():
    """OSQP misses a QP now and then and solves the next; dense ProxQP, the fallback, is
    5-20x slower on the large ones: only misses in a row give the first solver up."""
    first = _MissesNowAndThen({1, 4, 7})
    solver = WithFallback(first, make_solver("proxsuite-only"), give_up=2)
    p = _problem(4)
    results = [solver.solve(p) for _ in range(10)]
    assert all(r.ok for r in results)
    assert first.calls == 10  # asked every time: never two misses in a row
    assert solver.fallbacks == 3  # only the missed QPs went to the second


def _recorded_qp(name: str) -> QpProblem:
    """An SCO QP recorded from a plan (``tests/scenes/requests/<name>.npz``: the matrices as
    COO triplets)."""
    from pathlib import Path

    import scipy.sparse as sp

    data = np.load(Path(__file__).parent / "scenes" / "requests" / f"{name}.npz")

    def matrix(k: str) -> np.ndarray:
        shape = tuple(data[f"{k}_shape"])
        return sp.coo_matrix((data[f"{k}_val"], (data[f"{k}_row"], data[f"{k}_col"])), shape)

    n = int(data["H_shape"][0])
    return QpProblem(
        H=matrix("H").toarray(),
        g=data["g"],
        A=np.zeros((0, n)),
        b=np.zeros(0),
        C=matrix("C").toarray(),
        l=data["l"],
        u=data["u"],
        lb=data["lb"],
        ub=data["ub"],
    )


def test_the_fast_osqp_path_solves_a_cabinet_pick_qp_as_proxqp_does():
    """``osqp-proxsuite``, OSQP to 1e-4 first: it gets at least 98 % of the decrease ProxQP
    (to 1e-6) gets from z = 0 (the SCO's predicted merit reduction, which its trust-region
    test compares with the actual one), and its rows hold to 0.5 mm."""
    # one SCO QP of the household's can pick from inside the open cabinet (316 variables, 629
    # rows), the slowest of that plan for dense ProxQP (recorded 2026-12-18)
    p = _recorded_qp("cabinet_pick_qp")
    solver = make_solver("osqp-proxsuite")
    fast = solver.solve(p)
    exact = make_solver("proxsuite-only").solve(p)
    assert fast.ok and exact.ok
    assert solver.fallbacks == 0, "OSQP converged by itself"

    def cost(z: np.ndarray) -> float:
        return float(0.5 * z @ p.H @ z + p.g @ z)

    assert cost(exact.z) < 0.0
    assert cost(fast.z) <= 0.98 * cost(exact.z)
    assert _row_violation(p, fast.z) < 5e-4
    assert np.all(fast.z >= p.lb - 5e-4) and np.all(fast.z <= p.ub + 5e-4)


def test_the_default_path_solves_a_place_qp_that_osqp_does_not_without_a_fallback():
    """One SCO QP of a place into the household's cabinet (365 variables, 1018 rows; seed 8
    of the motion bench's places, recorded 2026-12-21): OSQP to 1e-4 spends its 4000
    iterations on it, and the old default then handed it, and every QP after it, to dense
    ProxQP (3.6 s for this one). The default, PIQP, solves it itself, to ProxQP's optimum."""
    p = _recorded_qp("cabinet_place_qp")
    assert not make_solver("osqp-proxsuite").first.solve(p).ok  # the miss that was
    solver = make_solver(ScoOptions().solver)
    result = solver.solve(p)
    assert result.ok and solver.fallbacks == 0, result.status
    assert result.iterations < 100
    exact = make_solver("proxsuite-only").solve(p)
    assert exact.ok

    def cost(z: np.ndarray) -> float:
        return float(0.5 * z @ p.H @ z + p.g @ z)

    assert abs(cost(result.z) - cost(exact.z)) <= 1e-5 * abs(cost(exact.z))
    assert _row_violation(p, result.z) < 1e-5
