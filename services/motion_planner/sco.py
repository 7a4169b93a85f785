"""Sequential convex optimization of a VKC trajectory, as TrajOpt does it.

T waypoints x_0..x_{T-1} (x_0 fixed at the start). Cost: squared velocities and
accelerations (weighted per joint). Constraints: joint limits, step limits, the goal terms at
the last and the pre-goal waypoint, the closure at every waypoint (articulated objects),
and signed distances >= margin, linearized from coal (l1 exact penalty with slacks). Each
iteration convexifies at the current trajectory and solves a QP inside a trust region; a
step is kept when the true merit improves by a fair share of what the model promised.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from enum import StrEnum

import numpy as np
import scipy.sparse as sp

from services.core.robot_model import ROBOT_DOF
from services.motion_planner.collisions import CollisionModel
from services.motion_planner.distance_rows import DistanceRows, TrajectoryRows
from services.motion_planner.goals import (
    FrameGoal,
    GoalSet,
    JointGoal,
    residual,
    residual_and_jacobian,
)
from services.motion_planner.qp import make_solver
from services.motion_planner.sco_qp import Reduced, build_qp, model_merit
from services.motion_planner.vkc import Vkc

__all__ = [
    "ScoOptions",
    "ScoResult",
    "ScoStatus",
    "optimize",
]

NEAR_RANGE = 0.08  # m: rows this close to their margin at interior samples enter the QP


@dataclass(frozen=True)
class ScoOptions:
    """Settings of the sequential convex optimization: cost weights per coordinate (per m^2 or rad^2
    of step), step limits per waypoint (m, rad), the trust region (in units of x), the penalty's
    schedule, tolerances (m, and relative for the merit), the QP solver, and the continuous
    check's sampling (m between samples, samples per segment)."""

    base_weight: float = 1.0  # per m^2 of base step
    heading_weight: float = 0.3  # per rad^2
    arm_weight: float = 0.1  # per rad^2
    object_weight: float = 0.0
    acceleration_weight: float = 0.5
    step_limit_base: float = 0.25  # m per waypoint
    step_limit_joint: float = 0.35  # rad per waypoint
    trust_init: float = 0.3
    trust_min: float = 2e-4
    trust_max: float = 1.0
    improve_ratio: float = 0.15
    mu_init: float = 20.0
    mu_factor: float = 10.0
    mu_max: float = 2e4
    max_iterations: int = 40
    relative_tolerance: float = 1e-2  # an accepted step gaining less ends the penalty stage
    equality_tolerance: float = 2e-4
    collision_tolerance: float = 1e-3
    slack_regularization: float = 1e-3
    proximal_weight: float = 1e-3
    row_range: float = 0.06  # a distance row enters the QP when a step this long can reach it
    solver: str = "piqp"  # see qp.make_solver
    sweep_step: float = 0.03  # m a point may move between continuous-collision samples
    max_interior: int = 4  # samples inside one segment at most
    # QP solves after which the optimization gives up (None: no cap); a count, not seconds,
    # so that the plan does not depend on the machine's speed or load
    max_qp_solves: int | None = None


class ScoStatus(StrEnum):
    """How an optimization ended (the details of an unmet one are in ``ScoResult.detail``)."""

    converged = "converged"  # every constraint within its tolerance
    unmet = "constraints unmet"  # the penalty reached its limit with constraints violated
    timed_out = "timed out"  # the deadline passed first
    over_budget = "over budget"  # ScoOptions.max_qp_solves spent first
    iteration_limit = "iteration limit"


@dataclass
class ScoResult:
    """What the SCO ended with: the waypoints ``X`` (T x nq), success and status, iterations and QP
    solves, the final merit, constraint violation (m) and equality residual (m, rad), and the
    time (s) spent in QPs and in linearization."""

    X: np.ndarray
    success: bool
    status: ScoStatus
    iterations: int
    qp_solves: int
    merit: float
    violation: float
    equality_residual: float
    qp_time: float = 0.0
    linearize_time: float = 0.0
    detail: str = ""  # what an unmet optimization left violated

    def describe(self) -> str:
        """The status, with what was left violated if constraints were unmet."""
        return f"{self.status.value} ({self.detail})" if self.detail else self.status.value


class _Problem:
    def __init__(
        self, vkc: Vkc, collisions: CollisionModel, goals: GoalSet, T: int, opts: ScoOptions
    ) -> None:
        self.vkc, self.collisions, self.goals, self.T, self.opts = vkc, collisions, goals, T, opts
        n = vkc.nq
        self.n = n
        w = np.full(n, opts.arm_weight)
        w[:2], w[2] = opts.base_weight, opts.heading_weight
        if n > ROBOT_DOF:
            w[ROBOT_DOF:] = opts.object_weight
        self.step_limit = np.full(n, opts.step_limit_joint)
        self.step_limit[:2] = opts.step_limit_base
        if n > ROBOT_DOF:
            self.step_limit[ROBOT_DOF:] = np.inf
        # cost = X_full' Q X_full with X_full = [x_0; ...; x_{T-1}] flattened
        D1 = np.diff(np.eye(T), axis=0)
        D2 = np.diff(np.eye(T), n=2, axis=0)
        Q = np.kron(D1.T @ D1, np.diag(w)) + opts.acceleration_weight * np.kron(
            D2.T @ D2, np.diag(w)
        )
        self.Q_ff = Q[n:, n:]
        self.Q_f0 = Q[n:, :n]
        self.Q_00 = Q[:n, :n]
        self.H = 2 * self.Q_ff
        self.H_sparse = sp.csr_matrix(self.H)  # banded: the products with B are sparse
        # interior samples (t, s) of segments near obstacles, as last linearized
        self._interior: list[tuple[int, float]] = [(t, 0.5) for t in range(T - 1)]
        self._first_margins: np.ndarray | None = None  # see first_margins
        # the last linearization's reduced coordinates, shared by the QPs of its trust radii
        self.reduced: tuple[object, Reduced] | None = None
        self.terms: list[tuple[int, FrameGoal | JointGoal]] = []
        for term in goals.final:
            self.terms.append((T - 1, term))
        for term in goals.pre:
            self.terms.append((T - 1 - goals.pre_index, term))
        if goals.closure is not None:
            for t in range(1, T):
                self.terms.append((t, goals.closure))

    def cost(self, X: np.ndarray) -> float:
        x0, rest = X[0], X[1:].ravel()
        return float(rest @ self.Q_ff @ rest + 2 * x0 @ self.Q_f0.T @ rest + x0 @ self.Q_00 @ x0)

    def cost_gradient(self, X: np.ndarray) -> np.ndarray:
        return 2 * self.Q_ff @ X[1:].ravel() + 2 * self.Q_f0 @ X[0]

    def interior_samples(
        self, X: np.ndarray, near: dict[int, dict[int, float]]
    ) -> list[tuple[int, float, np.ndarray]]:
        """Points inside the segments where conservative advancement cannot prove the
        segment clear, (t, w, the pairs it cannot prove clear): continuous collision checking
        by sampling, so that a thin panel cannot slip between two waypoints.

        ``near[t]`` maps the pairs found near waypoint t to their distance. Along a segment
        a pair's distance changes by at most w . |dx| (its sweep bound); when the ends do not
        clear the margin by that much, the segment gets samples every ``sweep_step``. The
        other pairs stay outside their margins along the whole segment: the samples
        linearize only the unproven ones (the merit still checks every pair there).
        """
        weights = self.collisions.sweep_weights
        margins = self.collisions.margins
        out = []
        far = self.collisions.opts.check_range
        for t in range(self.T - 1):
            pairs = set(near.get(t, {})) | set(near.get(t + 1, {}))
            if not pairs:
                continue
            idx = np.fromiter(pairs, int)
            da = np.array([near.get(t, {}).get(i, margins[i] + far) for i in idx])
            db = np.array([near.get(t + 1, {}).get(i, margins[i] + far) for i in idx])
            sweep = weights[idx] @ np.abs(X[t + 1] - X[t])
            risky = da + db - 2 * margins[idx] <= sweep
            if not risky.any():
                continue
            k = int(
                np.clip(
                    np.ceil(sweep[risky].max() / self.opts.sweep_step) - 1,
                    1,
                    self.opts.max_interior,
                )
            )
            out += [(t, j / (k + 1), idx[risky]) for j in range(1, k + 1)]
        return out

    def linearize(self, X: np.ndarray):
        """The distance rows at the waypoints and at the interior samples that the waypoints'
        distances call for (:class:`TrajectoryRows`), and the equality terms' residuals,
        Jacobians and waypoints."""
        parts: list[tuple[int, float, DistanceRows]] = []
        eq_r, eq_J, eq_t = [], [], []
        by_t: dict[int, list[FrameGoal | JointGoal]] = {}
        for t, term in self.terms:
            by_t.setdefault(t, []).append(term)
        near: dict[int, dict[int, float]] = {}
        check_range = self.collisions.opts.check_range
        candidates = self.collisions.candidates_along(X, check_range)
        if self.T > 1:
            near[0] = self.collisions.rows(X[0], candidates[0]).near()
        for t in range(1, self.T):
            kinematics = self.vkc.kinematics(X[t], jacobians=True)
            found = self.collisions.rows(kinematics, candidates[t])
            parts.append((t, 0.0, found))
            near[t] = found.near()
            for term in by_t.get(t, []):
                r, J = residual_and_jacobian(term, kinematics)
                eq_r.append(r)
                eq_J.append(J)
                eq_t.append(t)
        samples = self.interior_samples(X, near)
        self._interior = [(t, w) for t, w, _ in samples]
        for t, w, unproven in samples:
            found = self.collisions.rows((1 - w) * X[t] + w * X[t + 1], unproven)
            if t == 0:
                found = found.with_margins(self.first_margins(X))
            parts.append((t, w, found.select(found.distances < found.margins + NEAR_RANGE)))
        return TrajectoryRows.stack(parts, self.n), eq_r, eq_J, eq_t

    def first_margins(self, X: np.ndarray) -> np.ndarray:
        """Per pair, the margin (m) inside the first segment: a pair already inside its
        margin at the fixed start (the object resting on the support it is lifted from) is
        held there to the distance it starts at, no deeper, and to its margin from the first
        free waypoint on. Its full margin so near the start is a penalty no step can remove
        (the box 4.6 mm above the table an eighth of the way up its lift)."""
        if self._first_margins is None:
            margins = self.collisions.margins
            start = self.collisions.pair_distances(X[0], float(margins.max()))
            self._first_margins = np.minimum(margins, np.maximum(start, 0.0))
        return self._first_margins

    def correct(self, X: np.ndarray, iterations: int = 2) -> np.ndarray:
        """Second-order correction: pull each constrained waypoint back onto its equality
        terms (goal, closure) by Gauss-Newton, so that a long step is judged by where it
        really leads and not rejected for its linearization error (the Maratos effect)."""
        X = X.copy()
        by_t: dict[int, list[FrameGoal | JointGoal]] = {}
        for t, term in self.terms:
            by_t.setdefault(t, []).append(term)
        lo, hi = self.vkc.lower, self.vkc.upper
        for t, terms in by_t.items():
            for _ in range(iterations):
                kinematics = self.vkc.kinematics(X[t], jacobians=True)
                parts = [residual_and_jacobian(term, kinematics) for term in terms]
                r = np.concatenate([a for a, _ in parts])
                if np.abs(r).max() < 1e-7:
                    break
                J = np.vstack([b for _, b in parts])
                step = J.T @ np.linalg.solve(J @ J.T + 1e-9 * np.eye(J.shape[0]), r)
                X[t] = np.clip(X[t] - step, lo, hi)
        return X

    def equality_residual(self, X: np.ndarray) -> np.ndarray:
        out = [residual(term, self.vkc.kinematics(X[t])) for t, term in self.terms]
        return np.concatenate(out) if out else np.zeros(0)

    def violation(self, X: np.ndarray) -> float:
        points = [X[t] for t in range(1, self.T)]
        points += [(1 - w) * X[t] + w * X[t + 1] for t, w in self._interior if t > 0]
        first = [(1 - w) * X[0] + w * X[1] for t, w in self._interior if t == 0]
        total = self.collisions.violations(points).sum()
        if first:
            total += self.collisions.violations(first, self.first_margins(X)).sum()
        return float(total)

    def step_violation(self, X: np.ndarray) -> float:
        steps = np.abs(np.diff(X, axis=0)) - self.step_limit
        return float(np.maximum(steps, 0).sum())

    def merit(self, X: np.ndarray, mu: float) -> tuple[float, float, float]:
        viol = self.violation(X) + self.step_violation(X)
        eq = self.equality_residual(X)
        return (
            self.cost(X) + mu * (viol + float(np.abs(eq).sum())),
            viol,
            float(np.abs(eq).max() if eq.size else 0.0),
        )


def optimize(
    vkc: Vkc,
    collisions: CollisionModel,
    goals: GoalSet,
    seed: np.ndarray,
    options: ScoOptions | None = None,
    deadline: float | None = None,
) -> ScoResult:
    """Optimize the trajectory ``seed`` (T x nq; row 0 is the fixed start)."""
    opts = options or ScoOptions()
    solver = make_solver(opts.solver)
    p = _Problem(vkc, collisions, goals, seed.shape[0], opts)
    X = seed.copy()
    mu, trust = opts.mu_init, opts.trust_init
    merit, viol, eq = p.merit(X, mu)
    result = ScoResult(X, False, ScoStatus.iteration_limit, 0, 0, merit, viol, eq)
    qp_time = lin_time = 0.0
    while True:
        for _ in range(opts.max_iterations):
            if deadline is not None and time.monotonic() > deadline:
                result.status = ScoStatus.timed_out
                break
            if opts.max_qp_solves is not None and result.qp_solves >= opts.max_qp_solves:
                result.status = ScoStatus.over_budget
                break
            result.iterations += 1
            t0 = time.perf_counter()
            lin = p.linearize(X)
            lin_time += time.perf_counter() - t0
            improved = False
            while trust >= opts.trust_min:
                qp, info = build_qp(p, X, lin, mu, trust)
                t0 = time.perf_counter()
                warm = None  # each QP lives in its own reduced coordinates
                sol = solver.solve(qp, warm)
                qp_time += time.perf_counter() - t0
                result.qp_solves += 1
                if not sol.ok:
                    trust *= 0.5
                    continue
                delta = info["P"] + info["B"] @ sol.z[: info["B"].shape[1]]
                predicted = merit - model_merit(p, X, lin, delta, mu)
                Xn = X.copy()
                Xn[1:] += delta.reshape(p.T - 1, p.n)
                Xn = p.correct(Xn)
                new_merit, new_viol, new_eq = p.merit(Xn, mu)
                actual = merit - new_merit
                if predicted <= 1e-12:
                    trust = opts.trust_min / 2  # the model sees no progress: converged
                    break
                if actual / predicted > opts.improve_ratio:
                    X, merit, viol, eq = Xn, new_merit, new_viol, new_eq
                    trust = min(trust * 1.5, opts.trust_max)
                    improved = True
                    if actual < opts.relative_tolerance * abs(merit):
                        trust = opts.trust_min / 2  # small gain: converged at this mu
                    elif mu > opts.mu_init and _satisfied(viol, eq, opts):
                        # a raised penalty is there to meet the constraints, not to lower
                        # the cost: it has done its work
                        trust = opts.trust_min / 2
                    break
                trust *= 0.4
            if not improved or trust < opts.trust_min:
                break
        satisfied = _satisfied(viol, eq, opts)
        stopped = result.status in (ScoStatus.timed_out, ScoStatus.over_budget)
        if satisfied or mu >= opts.mu_max or stopped:
            break
        mu *= opts.mu_factor
        trust = max(trust, opts.trust_init / 2)
        merit, viol, eq = p.merit(X, mu)
    result.X, result.merit, result.violation, result.equality_residual = X, merit, viol, eq
    result.success = _satisfied(viol, eq, opts)
    if result.success:
        result.status = ScoStatus.converged
    elif result.status not in (ScoStatus.timed_out, ScoStatus.over_budget):
        result.status = ScoStatus.unmet
        result.detail = f"collision {viol:.4f} m, goal {eq:.2e}"
    result.qp_time, result.linearize_time = qp_time, lin_time
    return result


def _satisfied(violation: float, equality: float, opts: ScoOptions) -> bool:
    """Whether a trajectory of summed ``violation`` (m) and largest ``equality`` residual
    meets every constraint within its tolerance."""
    return violation <= opts.collision_tolerance and equality <= opts.equality_tolerance
