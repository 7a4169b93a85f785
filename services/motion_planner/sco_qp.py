"""The convex sub-problem of one SCO iteration (``sco.py``): the goal terms eliminated
into reduced coordinates delta = P + B z, the distance, step and limit rows assembled sparse,
slacks on the rows violated at z = 0, and the merit the linearized model predicts for a step.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import scipy.sparse as sp

from services.core.robot_model import ROBOT_DOF
from services.motion_planner.qp import QpProblem

if TYPE_CHECKING:
    from services.motion_planner.sco import _Problem

__all__ = ["Reduced", "build_qp", "model_merit", "null_space"]

LIMIT_MARGIN = 0.01  # rad or m inside the joint limits
MAX_SLACKS = 150  # violated rows given a slack at most; the rest wait for the next iteration


def null_space(eq_r, eq_J, eq_t, T: int, n: int) -> tuple[np.ndarray, np.ndarray]:
    """delta = P + B z: the linearized equality terms (goal, closure) hold for every z.

    Per waypoint, P is the least-norm solution of J delta_t = -r and the columns of B span
    the null space of J (from an SVD), so the QP carries no equality rows and only the
    free directions of each waypoint (4 of the 10 of a door-holding waypoint).
    """
    stacked: dict[int, tuple[list[np.ndarray], list[np.ndarray]]] = {}
    for r, J, t in zip(eq_r, eq_J, eq_t, strict=True):
        rs, Js = stacked.setdefault(t, ([], []))
        rs.append(r)
        Js.append(J)
    P = np.zeros((T - 1) * n)
    blocks = []
    for t in range(1, T):
        if t not in stacked:
            blocks.append(np.eye(n))
            continue
        r = np.concatenate(stacked[t][0])
        J = np.vstack(stacked[t][1])
        U, S, Vt = np.linalg.svd(J, full_matrices=True)
        k = int((1e-9 * max(S[0], 1e-12) < S).sum())
        P[(t - 1) * n : t * n] = -Vt[:k].T @ ((U[:, :k].T @ r) / S[:k])
        blocks.append(Vt[k:].T)
    B = np.zeros(((T - 1) * n, sum(b.shape[1] for b in blocks)))
    col = 0
    for t, b in enumerate(blocks):
        B[t * n : (t + 1) * n, col : col + b.shape[1]] = b
        col += b.shape[1]
    return P, B


@dataclass(frozen=True)
class Reduced:
    """A linearization's reduced coordinates delta = P + B z (``B_sparse``: B as CSR) and the
    cost in them: its Hessian B'HB (plus the proximal term) and gradient at z = 0 (the QPs of
    one linearization differ only in their trust radius and the rows it keeps)."""

    P: np.ndarray
    B: np.ndarray
    B_sparse: sp.csr_matrix
    hessian: np.ndarray
    gradient: np.ndarray

    @staticmethod
    def of(p: _Problem, X: np.ndarray, lin) -> Reduced:
        """The reduced coordinates of the linearization ``lin`` at ``X``."""
        _, eq_r, eq_J, eq_t = lin
        P, B = null_space(eq_r, eq_J, eq_t, p.T, p.n)
        Bs = sp.csr_matrix(B)
        # a small proximal term keeps the QP strictly convex (the door's q_O costs nothing)
        # and the solver's iterations few
        hessian = (Bs.T @ (p.H_sparse @ Bs)).toarray() + p.opts.proximal_weight * np.eye(B.shape[1])
        return Reduced(P, B, Bs, hessian, B.T @ (p.H @ P + p.cost_gradient(X)))


def build_qp(p: _Problem, X: np.ndarray, lin, mu: float, trust: float) -> tuple[QpProblem, dict]:
    """The convex sub-problem in reduced coordinates: delta = P + B z, and slacks.

    A distance row that holds at z = 0 (delta = P) is a hard row. Only rows violated there get
    a slack (l1 penalty mu), and rows that a step inside the trust region cannot reach are
    left out; this keeps the QP small and well conditioned. The rows are assembled sparse (a
    distance row touches one or two waypoints, B is block diagonal, the cost is banded): the
    dense products B'HB and GB were a third of a cabinet place's build time.
    """
    rows = lin[0]
    n, T = p.n, p.T
    N = (T - 1) * n
    if p.reduced is None or p.reduced[0] is not lin:
        p.reduced = (lin, Reduced.of(p, X, lin))
    reduced = p.reduced[1]
    P, B, Bs = reduced.P, reduced.B, reduced.B_sparse
    Z = B.shape[1]
    reach = min(trust, p.opts.row_range)
    all_ts, all_ws, gradients, gaps = rows.ts, rows.ws, rows.gradients, rows.gaps
    kept = np.flatnonzero(gaps < reach * np.maximum(np.abs(gradients).sum(axis=1), 1e-9))
    violated = kept[gaps[kept] < 0]
    if len(violated) > MAX_SLACKS:
        # the worst violations get slacks now; the rest wait for the next iteration (they
        # are left out, not made hard, which could make the QP infeasible)
        dropped = violated[np.argsort(gaps[violated], kind="stable")[MAX_SLACKS:]]
        kept = np.setdiff1d(kept, dropped)
    ts, ws = all_ts[kept], all_ws[kept]
    steps = np.diff(X, axis=0)
    near = np.argwhere(np.abs(steps) > 0.6 * p.step_limit)
    flat = X[1:].ravel()
    # robot joints stay a hair inside their limits, so that the timed spline through the
    # waypoints does too (a door may reach its stops: closing it means reaching one)
    inset = np.zeros(n)
    inset[:ROBOT_DOF] = LIMIT_MARGIN
    lower = np.tile(p.vkc.lower + inset, T - 1) - flat - P
    upper = np.tile(p.vkc.upper - inset, T - 1) - flat - P
    bounded = np.flatnonzero((lower > -2 * trust) | (upper < 2 * trust))
    # rows of the full space: distance rows, step rows, joint limits near their bound
    n_keep, n_near = len(kept), len(near)
    n_rows = n_keep + n_near + len(bounded)
    lo = np.zeros(n_rows)
    hi = np.full(n_rows, 1e20)
    lo[:n_keep] = -gaps[kept]
    # a distance row at (t, w) is (1 - w) grad . delta_t + w grad . delta_{t+1} (x_0 is fixed:
    # it has no columns); its columns (t - 1) n + k and t n + k
    k = np.arange(n)
    first, second = ts >= 1, ws > 0
    parts_i = [np.repeat(np.flatnonzero(first), n), np.repeat(np.flatnonzero(second), n)]
    parts_j = [((ts[first] - 1) * n)[:, None] + k, (ts[second] * n)[:, None] + k]
    parts_v = [
        ((1 - ws[first])[:, None] * gradients[kept[first]]),
        (ws[second][:, None] * gradients[kept[second]]),
    ]
    if n_near:
        # |step| <= limit as one row on the side the step leans to
        t_near, d_near = near[:, 0], near[:, 1]
        sign = np.where(steps[t_near, d_near] > 0, 1.0, -1.0)
        i_near = n_keep + np.arange(n_near)
        later = t_near > 0
        parts_i += [i_near, i_near[later]]
        parts_j += [t_near * n + d_near, (t_near[later] - 1) * n + d_near[later]]
        parts_v += [-sign, sign[later]]
        lo[i_near] = -p.step_limit[d_near] + sign * steps[t_near, d_near]
    i_bound = n_keep + n_near + np.arange(len(bounded))
    parts_i.append(i_bound)
    parts_j.append(bounded)
    parts_v.append(np.ones(len(bounded)))
    lo[i_bound], hi[i_bound] = lower[bounded] + P[bounded], upper[bounded] + P[bounded]
    v, i, j = (np.concatenate([a.ravel() for a in parts]) for parts in (parts_v, parts_i, parts_j))
    G = sp.csr_matrix((v, (i, j)), shape=(n_rows, N))
    GP = G @ P
    lo -= GP
    hi = np.where(hi < 1e19, hi - GP, hi)
    # z = 0 is delta = P, not 0: a row that holds now but that P (the goals' linearized
    # correction) breaks by a hair needs a slack too, or the QP is infeasible at every trust
    # radius when the row's gradient lies in the goals' span (the palm at its margin from
    # the can it grasps, at the waypoint the 6-D grasp pins)
    slack_of = np.flatnonzero((gaps[kept] < 0) | (lo[:n_keep] > 0))
    if n_near:
        over = np.abs(steps[near[:, 0], near[:, 1]]) > p.step_limit[near[:, 1]]
        slack_of = np.concatenate([slack_of, n_keep + np.flatnonzero(over)])
    m = len(slack_of)
    nz = Z + m
    H = np.zeros((nz, nz))
    H[:Z, :Z] = reduced.hessian
    H[Z:, Z:] = p.opts.slack_regularization * np.eye(m)
    g = np.concatenate([reduced.gradient, np.full(m, mu)])
    slacks = sp.csr_matrix((np.ones(m), (slack_of, np.arange(m))), shape=(n_rows, m))
    C = sp.hstack([G @ Bs, slacks], format="csc")
    lb = np.concatenate([np.full(Z, -trust), np.zeros(m)])
    ub = np.concatenate([np.full(Z, trust), np.full(m, 1e20)])
    qp = QpProblem(H, g, np.zeros((0, nz)), np.zeros(0), C, lo, hi, lb, ub)
    return qp, {"m": m, "N": N, "P": P, "B": B, "rows": n_keep}


def model_merit(p: _Problem, X: np.ndarray, lin, delta: np.ndarray, mu: float) -> float:
    """The merit the linearized model predicts for the step ``delta``."""
    rows, eq_r, eq_J, eq_t = lin
    n, T = p.n, p.T
    Xn = X.copy()
    Xn[1:] += delta.reshape(T - 1, n)
    steps = np.vstack([np.zeros(n), delta.reshape(T - 1, n)])
    ts, ws, gradients, gaps = rows.ts, rows.ws, rows.gradients, rows.gaps
    # a waypoint's row (w = 0) at the last waypoint has no next one: its weight is zero
    move = (1 - ws)[:, None] * steps[ts] + ws[:, None] * steps[np.minimum(ts + 1, T - 1)]
    viol = float(np.maximum(-gaps - np.einsum("ij,ij->i", gradients, move), 0.0).sum())
    eq = 0.0
    for r, J, t in zip(eq_r, eq_J, eq_t, strict=True):
        eq += float(np.abs(r + J @ delta[(t - 1) * n : t * n]).sum())
    return p.cost(Xn) + mu * (viol + p.step_violation(Xn) + eq)
