"""Solving the horizon each tick: the real-time iteration (HPIPM) or Ipopt (the reference).

Both keep the previous solution and shift it one stage to warm-start the next tick. The RTI's
first solve iterates to convergence, since a single Gauss-Newton step from a cold start is
not a plan.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from services.mpc.ocp import Ocp

__all__ = ["BaseGuide", "HorizonSolver", "SolveResult"]


@dataclass
class SolveResult:
    """One horizon solve: the first input, whether it succeeded, status, iterations, cost, time (s),
    predicted states (N + 1, nz) and inputs (N, nu)."""

    u0: np.ndarray
    ok: bool
    status: str
    iterations: int
    cost: float
    solve_time: float  # s
    states: np.ndarray  # (N+1, nz) predicted
    inputs: np.ndarray  # (N, nu)


@dataclass(frozen=True)
class BaseGuide:
    """A base path (N + 1, 2: x, y in m) for the solve to start from where the warm start
    strays more than ``tolerance`` (m) from it at any stage (the controller gives one only
    while the warm start walks into a person).

    The real-time iteration takes one Gauss-Newton step from the last solution. When the
    detour (detour.py) chooses a side that solution does not take, one step does not cross
    over: inside a person's margin Eq. 5's barrier pulls towards the near side, and the
    encounters bench traced a prediction that stayed in three people for 1.5 s (barrier
    cost 150 at 3 s) while the detour it was to track led clear of them. Given at every
    detour instead, it moved Fig. 5a's pick off a solution that was clear anyway: the RTI's
    worst cost gap to converged Ipopt there went from 0.001 to 2.7."""

    path: np.ndarray
    tolerance: float


class HorizonSolver:
    """Solves the OCP each tick, warm-started from the last solution shifted by a stage: by one RTI
    step with HPIPM (a cold start iterates to convergence), or by Ipopt."""

    def __init__(
        self,
        ocp: Ocp,
        method: str = "rti",
        converge_tol: float = 1e-6,
        first_iterations: int = 30,
        iterations: int = 1,
        step_fraction: float = 1.0,
    ) -> None:
        self.ocp, self.method = ocp, method
        L = ocp.layout
        self.L = L
        self.data = ocp.compiled()
        self.qp = ocp.qp_solver(self.data) if method == "rti" else None
        self.nlp = ocp.nlp_solver() if method == "ipopt" else None
        self.converge_tol, self.first_iterations = converge_tol, first_iterations
        self.iterations = iterations  # Gauss-Newton steps per warm-started solve
        self.step_fraction = step_fraction  # of each warm-started step taken (1: full steps)
        stride = L.nx + L.nu
        self.x_idx = np.array([k * stride + i for k in range(L.N + 1) for i in range(L.nx)])
        self.u_idx = np.array([k * stride + L.nx + i for k in range(L.N) for i in range(L.nu)])
        self.z_idx = np.array([k * stride + i for k in range(L.N + 1) for i in range(L.nz)])
        self.W: np.ndarray | None = None
        self.lam_x = self.lam_g = None
        self.u_lo = -np.ones(L.nu)
        self.u_hi = np.ones(L.nu)
        self.z_lo = np.full(L.nz, -np.inf)
        self.z_hi = np.full(L.nz, np.inf)

    def reset(self) -> None:
        """Forget the last solution: the next solve starts cold."""
        self.W = None
        self.lam_x = self.lam_g = None

    def set_limits(self, u_limit: np.ndarray, z_lower: np.ndarray, z_upper: np.ndarray) -> None:
        """Input bounds (+- ``u_limit``) and state bounds for the next solves."""
        self.u_lo, self.u_hi = -np.asarray(u_limit), np.asarray(u_limit)
        self.z_lo, self.z_hi = np.asarray(z_lower), np.asarray(z_upper)

    def _shift(self, W: np.ndarray) -> np.ndarray:
        L = self.L
        stride = L.nx + L.nu
        out = W.copy()
        # stage k takes stage k+1's values; the last input and the last state stay
        out[: W.size - stride] = W[stride:]
        return out

    def _bounds(self, xi0: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        L = self.L
        lo = np.full(L.nw, -np.inf)
        hi = np.full(L.nw, np.inf)
        lo[self.u_idx] = np.tile(self.u_lo, L.N)
        hi[self.u_idx] = np.tile(self.u_hi, L.N)
        lo[self.z_idx] = np.tile(self.z_lo, L.N + 1)
        hi[self.z_idx] = np.tile(self.z_hi, L.N + 1)
        lo[: L.nx] = hi[: L.nx] = xi0
        return lo, hi

    def _rti_step(
        self, W: np.ndarray, P: np.ndarray, lo: np.ndarray, hi: np.ndarray
    ) -> tuple[np.ndarray, bool, str, float]:
        H, g, A, gaps, cost = self.data(W, P)
        lbx = np.maximum(lo - W, -1e6)
        ubx = np.minimum(hi - W, 1e6)
        sol = self.qp(h=H, g=g, a=A, lba=-gaps, uba=-gaps, lbx=lbx, ubx=ubx)
        stats = self.qp.stats()
        ok = bool(stats.get("success", True))
        step = np.array(sol["x"]).ravel()
        if not np.all(np.isfinite(step)):
            return W, False, "non-finite step", float(cost)
        return W + step, ok, str(stats.get("return_status", "ok")), float(cost)

    def solve(
        self, xi0: np.ndarray, P: np.ndarray, base_guide: BaseGuide | None = None
    ) -> SolveResult:
        """Solve from the initial stage state ``xi0`` with the stage parameters ``P``;
        ``base_guide``: a base path the warm start is moved onto where it strays from it."""
        L = self.L
        t0 = time.perf_counter()
        cold = self.W is None
        if cold:
            W = np.zeros(L.nw)
            W[self.x_idx] = np.tile(xi0, L.N + 1)
        else:
            W = self._shift(self.W)
        if base_guide is not None:
            W = self._guided(W, base_guide)
        lo, hi = self._bounds(xi0)
        W = np.clip(W, lo, hi)
        if self.method == "ipopt":
            args = {"x0": W, "p": P, "lbx": lo, "ubx": hi, "lbg": 0.0, "ubg": 0.0}
            if self.lam_x is not None:
                args.update(lam_x0=self.lam_x, lam_g0=self.lam_g)
            sol = self.nlp(**args)
            stats = self.nlp.stats()
            W = np.array(sol["x"]).ravel()
            self.lam_x, self.lam_g = sol["lam_x"], sol["lam_g"]
            ok = bool(stats["success"]) or stats["return_status"] == "Maximum_Iterations_Exceeded"
            status, iterations, cost = (
                stats["return_status"],
                int(stats["iter_count"]),
                float(sol["f"]),
            )
        else:
            iterations, status, ok, cost = 0, "ok", True, float("nan")
            for _ in range(self.first_iterations if cold else self.iterations):
                W_new, ok, status, cost = self._rti_step(W, P, lo, hi)
                if not cold:
                    W_new = W + self.step_fraction * (W_new - W)
                iterations += 1
                step = np.abs(W_new - W).max()
                W = W_new
                if not ok or step < self.converge_tol:
                    break
        self.W = W if ok else None
        states = W[self.z_idx].reshape(L.N + 1, L.nz)
        inputs = W[self.u_idx].reshape(L.N, L.nu)
        u0 = np.clip(inputs[0], self.u_lo, self.u_hi)
        return SolveResult(
            u0, ok, status, iterations, cost, time.perf_counter() - t0, states, inputs
        )

    def warm_start(self) -> np.ndarray | None:
        """The states (N + 1, nz) the next solve starts from (the last solution shifted a
        stage); None before a first solve."""
        if self.W is None:
            return None
        return self._shift(self.W)[self.z_idx].reshape(self.L.N + 1, self.L.nz)

    def _guided(self, W: np.ndarray, guide: BaseGuide) -> np.ndarray:
        """``W`` with its base positions on ``guide.path`` and its base inputs those that
        drive it there (at W's headings), if its base path strays further than
        ``guide.tolerance`` from it; else ``W``."""
        L, dt = self.L, self.ocp.opts.dt
        xs = W[self.x_idx].reshape(L.N + 1, L.nx).copy()
        path = np.asarray(guide.path, float)
        if np.linalg.norm(xs[:, :2] - path, axis=1).max() <= guide.tolerance:
            return W
        us = W[self.u_idx].reshape(L.N, L.nu).copy()
        xs[:, :2] = path
        velocity = np.diff(path, axis=0) / dt  # world frame
        theta = xs[:-1, 2] + 0.5 * dt * us[:, 2]  # the dynamics' midpoint heading
        c, s = np.cos(theta), np.sin(theta)
        us[:, 0] = c * velocity[:, 0] + s * velocity[:, 1]
        us[:, 1] = -s * velocity[:, 0] + c * velocity[:, 1]
        xs[1:, L.nz : L.nz + 2] = us[:, :2]  # a state carries the input before it
        out = W.copy()
        out[self.x_idx], out[self.u_idx] = xs.ravel(), us.ravel()
        return out

    def cost(self, W: np.ndarray, P: np.ndarray) -> float:
        """The OCP's cost at decision vector ``W`` with parameters ``P``."""
        return float(self.data(W, P)[4])
