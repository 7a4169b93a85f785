"""Convex QP sub-problems of the optimizer, and the backends that solve them.

    min 1/2 z'Hz + g'z   s.t.  A z = b,  l <= C z <= u,  lb <= z <= ub

Backends: PIQP (sparse proximal interior point), proxsuite (dense ProxQP, with box
constraints, warm-started) and OSQP (sparse ADMM). :func:`make_solver` and the README give the
measurements behind the default.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np
import scipy.sparse as sp

__all__ = ["Osqp", "Piqp", "ProxsuiteDense", "QpProblem", "QpResult", "QpSolver", "make_solver"]


@dataclass
class QpProblem:
    """min 1/2 z'Hz + g'z s.t. Az = b, l <= Cz <= u, lb <= z <= ub (``C`` dense or a scipy
    sparse matrix: the SCO assembles its rows sparse)."""

    H: np.ndarray
    g: np.ndarray
    A: np.ndarray
    b: np.ndarray
    C: np.ndarray | sp.spmatrix
    l: np.ndarray
    u: np.ndarray
    lb: np.ndarray
    ub: np.ndarray

    @property
    def n(self) -> int:
        """Number of variables."""
        return self.g.size


@dataclass
class QpResult:
    """A QP's solution ``z``, whether the solver converged, its status and iterations."""

    z: np.ndarray
    ok: bool
    status: str
    iterations: int


class QpSolver(Protocol):
    """A QP solver: ``solve(problem, z0)`` with an optional warm start."""

    name: str

    def solve(self, problem: QpProblem, z0: np.ndarray | None = None) -> QpResult:
        """Solve ``problem``, warm-started at ``z0`` if given."""


class ProxsuiteDense:
    """Dense proxsuite (ProxQP): interior-free proximal ALM, accurate, its iterations dense."""

    name = "proxsuite-dense"

    def __init__(self, eps_abs: float = 1e-6, max_iter: int = 60, max_iter_in: int = 30) -> None:
        import proxsuite

        self._proxsuite = proxsuite
        self.eps_abs, self.max_iter, self.max_iter_in = eps_abs, max_iter, max_iter_in

    def solve(self, p: QpProblem, z0: np.ndarray | None = None) -> QpResult:
        """Solve ``p`` with ProxQP, warm-started at ``z0`` if given."""
        proxqp = self._proxsuite.proxqp
        qp = proxqp.dense.QP(p.n, p.b.size, p.l.size, True)
        qp.settings.eps_abs = self.eps_abs
        qp.settings.eps_rel = 0.0
        qp.settings.max_iter = self.max_iter
        qp.settings.max_iter_in = self.max_iter_in  # the defaults allow 15 million steps
        qp.settings.verbose = False
        qp.settings.initial_guess = (
            proxqp.InitialGuess.WARM_START
            if z0 is not None
            else proxqp.InitialGuess.EQUALITY_CONSTRAINED_INITIAL_GUESS
        )
        A = p.A if p.b.size else None
        C = (p.C.toarray() if sp.issparse(p.C) else p.C) if p.l.size else None
        qp.init(
            p.H,
            p.g,
            A,
            p.b if p.b.size else None,
            C,
            p.l if p.l.size else None,
            p.u if p.l.size else None,
            p.lb,
            p.ub,
        )
        if z0 is not None:
            qp.solve(z0, None, None)
        else:
            qp.solve()
        status = qp.results.info.status
        ok = status == proxqp.QPSolverOutput.PROXQP_SOLVED
        return QpResult(
            np.array(qp.results.x), ok, str(status).split(".")[-1], int(qp.results.info.iter)
        )


def _infinite(bound: np.ndarray) -> np.ndarray:
    """The problem's +-1e20 "no bound" as the infinities PIQP takes."""
    out = np.asarray(bound, dtype=float).copy()
    out[out >= 1e19] = np.inf
    out[out <= -1e19] = -np.inf
    return out


class Piqp:
    """PIQP (a proximal interior point method, sparse LDL'): its iterations barely grow with
    the problem's conditioning, where an ADMM's do (the SCO's QPs mix slack penalties up to
    2e4 with a 1e-3 proximal term)."""

    name = "piqp"

    def __init__(self, eps_abs: float = 1e-6, max_iter: int = 100) -> None:
        import piqp

        self._piqp = piqp
        self.eps_abs, self.max_iter = eps_abs, max_iter

    def solve(self, p: QpProblem, z0: np.ndarray | None = None) -> QpResult:
        """Solve ``p`` with PIQP (an interior point method: ``z0`` is not used)."""
        piqp = self._piqp
        solver = piqp.SparseSolver()
        solver.settings.verbose = False
        solver.settings.eps_abs = self.eps_abs
        solver.settings.eps_rel = 1e-9  # the absolute tolerance governs, as with ProxQP
        solver.settings.max_iter = self.max_iter
        solver.setup(
            sp.triu(sp.csc_matrix(p.H), format="csc"),
            p.g,
            sp.csc_matrix(p.A) if p.b.size else None,
            p.b if p.b.size else None,
            sp.csc_matrix(p.C) if p.l.size else None,
            _infinite(p.l) if p.l.size else None,
            _infinite(p.u) if p.l.size else None,
            _infinite(p.lb),
            _infinite(p.ub),
        )
        status = solver.solve()
        z = np.array(solver.result.x)
        ok = status == piqp.PIQP_SOLVED and bool(np.all(np.isfinite(z)))
        return QpResult(z, ok, str(status).split(".")[-1], int(solver.result.info.iter))


class Osqp:
    """OSQP (ADMM on the sparse problem) to ``eps`` absolute and relative."""

    name = "osqp"

    def __init__(self, eps: float = 1e-6, max_iter: int = 4000, inaccurate_ok: bool = True) -> None:
        """``inaccurate_ok``: whether "solved inaccurate" (the iteration cap reached with the
        residuals near ``eps``) counts as converged."""
        # an iteration cap, not a time limit: the answer must not depend on the machine's load
        import osqp

        self._osqp = osqp
        self.eps, self.max_iter, self.inaccurate_ok = eps, max_iter, inaccurate_ok
        self.name = f"osqp({eps:g})"

    def solve(self, p: QpProblem, z0: np.ndarray | None = None) -> QpResult:
        """Solve ``p`` with OSQP, the three constraint blocks stacked as one, warm-started at
        ``z0``."""
        n = p.n
        P = sp.triu(sp.csc_matrix(p.H), format="csc")
        rows = [sp.csc_matrix(p.A), sp.csc_matrix(p.C), sp.eye(n, format="csc")]
        A = sp.vstack(rows, format="csc")
        lo = np.concatenate([p.b, p.l, p.lb])
        hi = np.concatenate([p.b, p.u, p.ub])
        solver = self._osqp.OSQP()
        solver.setup(
            P=P,
            q=p.g,
            A=A,
            l=lo,
            u=hi,
            eps_abs=self.eps,
            eps_rel=self.eps,
            max_iter=self.max_iter,
            polishing=False,
            verbose=False,
        )
        if z0 is not None:
            solver.warm_start(x=z0)
        res = solver.solve(raise_error=False)
        status = str(res.info.status)
        ok = res.info.status_val in ((1, 2) if self.inaccurate_ok else (1,))  # 2: inaccurate
        z = np.array(res.x) if res.x is not None else np.zeros(n)
        return QpResult(z, ok and np.all(np.isfinite(z)), status, int(res.info.iter))


class WithFallback:
    """The first solver, and the second where the first does not converge.

    One instance serves one optimization, whose QPs are much alike: after ``give_up`` misses
    of the first solver in a row, the rest go straight to the second. (A place-can QP of 459
    variables that dense proxsuite could not converge cost it about 1 s each time, 40 times
    over.) Misses in a row, not in all: OSQP misses a QP now and then (4000 iterations spent
    on one that takes 5000-19000) and solves the next ones in 20-50 ms, where dense ProxQP
    takes 0.25-0.5 s; counting every miss sent the rest of an optimization to ProxQP after
    its second isolated one (the QPs of four places into the household's cabinet: 10.0 s as
    answered, 3.9 s by OSQP alone; 2026-12-20). In planning time the case is rare: over 16
    cabinet places and 40 household actions, interleaved with the old rule, no difference.
    """

    def __init__(self, first: QpSolver, second: QpSolver, give_up: int = 2) -> None:
        self.first, self.second = first, second
        self.name = f"{first.name}+{second.name}"
        self.give_up = give_up
        self.fallbacks = 0  # QPs the second solver answered
        self.misses_in_a_row = 0  # of the first solver, up to the last QP

    def solve(self, problem: QpProblem, z0: np.ndarray | None = None) -> QpResult:
        """The first solver's answer where it converges; the second's otherwise."""
        if self.misses_in_a_row < self.give_up:
            result = self.first.solve(problem, z0)
            if result.ok:
                self.misses_in_a_row = 0
                return result
            self.misses_in_a_row += 1
        self.fallbacks += 1
        return self.second.solve(problem, z0)


FAST_OSQP_EPS = 1e-4  # m or rad in the SCO's steps; see make_solver


def make_solver(name: str) -> QpSolver:
    """The solver named ``name``:

    - ``piqp`` (the default): PIQP to 1e-6, OSQP to 1e-4 where it does not converge (after
      two such QPs in a row, for the rest of the optimization). On the 131 QPs of three
      places into the household's cabinet (with their picks), each solver alone, 2026-12-21:
      PIQP solved all 131 in 1.11 s (p50 7.3 ms, max 21 ms, 19 iterations p50); OSQP to 1e-4
      113 in 5.99 s (p50 27 ms, max 165 ms, 1100 iterations p50), its objective within 5e-5
      (median; 3e-2 at worst) of PIQP's; dense ProxQP took 0.09-3.6 s on each of the 18 OSQP
      left, and those 18 had made one place 15 s. On 105 QPs of the household's five actions:
      0.18 s against OSQP's 0.42 s;
    - ``osqp-proxsuite`` (the default until 2026-12-21): OSQP to 1e-4 (its "inaccurate" answers
      refused), dense ProxQP to 1e-6 where it does not converge (after two such QPs in a row, for
      the rest of the optimization). The SCO's QPs are sparse (a collision row touches one or two
      waypoints' joints) and grow to 360 variables and 1300 rows where the continuous check is
      refined; there dense ProxQP took 1.0-2.4 s a QP against OSQP's 0.03-0.2 s (the 16 largest QPs
      of one kitchen drawer place: 23.2 s vs 1.8 s, OSQP's objective within 3e-4 of ProxQP's, its
      rows within 8e-5; 2026-12-20). Planning time summed over the same starts, the two back to back
      on 2026-12-20, ProxQP first -> OSQP first, all planned in both: household actions (5 x 6) 36.7
      -> 30.4 s, places into the household cabinet (12) 89.7 -> 62.0 s (p50 5.64 -> 2.74 s), the
      kitchen's places into the shelf (8) 16.5 -> 11.9 s and into the drawer (8) 33.0 -> 24.1 s, its
      picks (5 classes x 8) 105.6 -> 83.2 s;
    - ``proxsuite``: dense ProxQP to 1e-6, OSQP to 1e-6 where it does not converge (after
      two such QPs in a row, for the rest of the optimization); faster on the door's small
      QPs (111 variables: 7 vs 43 ms), the default until 2026-12-20;
    - ``proxsuite-only``, ``osqp`` (to 1e-6): each alone.
    """
    if name == "piqp":
        return WithFallback(Piqp(), Osqp(eps=FAST_OSQP_EPS))
    if name == "osqp-proxsuite":
        return WithFallback(Osqp(eps=FAST_OSQP_EPS, inaccurate_ok=False), ProxsuiteDense())
    if name == "proxsuite":
        return WithFallback(ProxsuiteDense(), Osqp())
    if name == "proxsuite-only":
        return ProxsuiteDense()
    if name == "osqp":
        return Osqp()
    raise ValueError(
        f"unknown QP solver {name!r}; choose piqp, osqp-proxsuite, proxsuite, proxsuite-only "
        "or osqp"
    )
