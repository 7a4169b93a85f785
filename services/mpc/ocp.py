"""The OCP of Eq. 3 over the horizon, in Gauss-Newton form, and its two solvers.

State xi = [z, u_prev] (the previous input rides in the state so that the input-smoothness
cost of Eq. 4 stays stage-wise), input u. Every cost is a squared residual: tracking and
smoothness (Eq. 4), and the barriers of Eqs. 5-9 as sqrt(Q f_d(d)), so J^T J is a positive
semidefinite Hessian. Dynamics: Eq. 1-2 (base-frame velocities, midpoint rule for the base).

Solvers: Ipopt on the full NLP (the converged reference), and the real-time iteration: one
Gauss-Newton SQP step per tick, the QP solved by HPIPM through casadi's ``conic`` with the
OCP structure given. The terms (tracking, pedestrians, walls, furniture, attachment) are in
``services/mpc/terms``: each owns its parameters and residuals, and the layout is their
list. The linearization (residuals, Jacobians, J^T J, dynamics) is one casadi
function over the horizon, the stage mapped, generated as C and compiled once with gcc; the
shared object is cached between runs.
"""

from __future__ import annotations

import hashlib
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

import casadi as ca
import numpy as np

from services.core.robot_model import BASE_DOF, ROBOT_DOF, RobotModel
from services.mpc import blasfeo
from services.mpc.kinematics import sphere_function
from services.mpc.options import MpcOptions
from services.mpc.terms import OcpTerm, StageSymbols, terms_for
from services.settings import ServiceSettings

__all__ = ["Ocp", "OcpLayout", "compiled_cache"]


def compiled_cache() -> Path:
    """The folder of compiled linearizations: ``$SMMP_CACHE_DIR/mpc``."""
    return ServiceSettings().cache_dir / "mpc"


@dataclass(frozen=True)
class OcpLayout:
    """Sizes of the OCP: state dimension ``nz`` (9 whole-body, 3 base-only), stages ``N``, and
    each term's stage parameter width, in the order of the stage parameter vector."""

    nz: int
    N: int
    widths: tuple[tuple[str, int], ...]  # (term name, width) per term

    @property
    def nx(self) -> int:
        """The stage state's size: z and the previous input."""
        return 2 * self.nz

    @property
    def nu(self) -> int:
        """The input's size: one velocity per coordinate of z."""
        return self.nz

    @property
    def np(self) -> int:
        """Stage parameters: every term's, one after the other."""
        return sum(width for _, width in self.widths)

    def slice(self, name: str) -> slice:
        """Where term ``name``'s parameters sit in the stage parameter vector."""
        start = 0
        for term, width in self.widths:
            if term == name:
                return slice(start, start + width)
            start += width
        raise KeyError(f"no term {name!r}; the terms are {[t for t, _ in self.widths]}")

    @property
    def nw(self) -> int:
        """Decision variables over the horizon: N + 1 states and N inputs."""
        return (self.N + 1) * self.nx + self.N * self.nu


class Ocp:
    """The symbolic problem, its compiled linearization and its solvers."""

    def __init__(self, robot: RobotModel, options: MpcOptions, base_only: bool = False) -> None:
        self.robot, self.opts, self.base_only = robot, options, base_only
        nz = BASE_DOF if base_only else ROBOT_DOF
        self.terms = terms_for(options, base_only)
        self.layout = OcpLayout(nz, options.steps, tuple((t.name, t.width) for t in self.terms))
        base_idx = [i for i, s in enumerate(robot.spheres) if s.link == "base_link"]
        self.base_spheres = base_idx
        self.all_spheres = base_idx if base_only else list(range(len(robot.spheres)))
        self.radii = np.array([robot.spheres[i].radius for i in self.all_spheres])
        self._build()

    # --- symbolic pieces -----------------------------------------------------------------
    def _centres(self, z: ca.SX) -> ca.SX:
        """(3 x n) sphere centres at z."""
        if not self.base_only:
            return sphere_function(self.robot, self.all_spheres)(z)
        c, s = ca.cos(z[2]), ca.sin(z[2])
        cols = []
        for i in self.all_spheres:
            lx, ly, lz = self.robot.spheres[i].center
            cols.append(ca.vertcat(z[0] + c * lx - s * ly, z[1] + s * lx + c * ly, lz))
        return ca.horzcat(*cols)

    def _build(self) -> None:
        L, o = self.layout, self.opts
        xi = ca.SX.sym("xi", L.nx)
        u = ca.SX.sym("u", L.nu)
        p = ca.SX.sym("p", L.np)
        z, u_prev = xi[: L.nz], xi[L.nz :]
        centres = self._centres(z)
        base_cols = [self.all_spheres.index(i) for i in self.base_spheres]

        def symbols(term: OcpTerm, u_now: ca.SX | None, u_before: ca.SX | None) -> StageSymbols:
            params = p[L.slice(term.name)]
            return StageSymbols(z, u_now, u_before, centres, self.radii, base_cols, params)

        stage_parts = [t.stage(symbols(t, u, u_prev)) for t in self.terms]
        # (term name, residual rows) in the stage residual's order: what term_costs reads
        pairs = zip(self.terms, stage_parts, strict=True)
        self.stage_rows = tuple((t.name, sum(int(r.numel()) for r in part)) for t, part in pairs)
        stage_r = ca.vertcat(*[r for part in stage_parts for r in part])
        term_r = ca.vertcat(*[r for t in self.terms for r in t.terminal(symbols(t, None, None))])
        theta_mid = z[2] + 0.5 * o.dt * u[2]
        c, s = ca.cos(theta_mid), ca.sin(theta_mid)
        zdot = ca.vertcat(c * u[0] - s * u[1], s * u[0] + c * u[1], u[2:])
        xi_next = ca.vertcat(z + o.dt * zdot, u)
        self.stage = ca.Function("stage", [xi, u, p], [stage_r])
        self.term = ca.Function("term", [xi, p], [term_r])
        self.dyn = ca.Function("dyn", [xi, u], [xi_next])
        self.nr = stage_r.numel()
        assert sum(rows for _, rows in self.stage_rows) == self.nr
        # the Gauss-Newton blocks, a stage at a time in SX: a stage's residuals depend on its
        # own state and input only, so H = J'J is block-diagonal and each block J_k'J_k is
        # formed from the stage's small dense Jacobian (twice as fast as J'J over the horizon)
        w_k = ca.vertcat(xi, u)
        J_k = ca.jacobian(stage_r, w_k)
        stage_gn = ca.Function(
            "stage_gn", [xi, u, p], [J_k.T @ J_k, J_k.T @ stage_r, 0.5 * ca.sumsqr(stage_r)]
        )
        J_N = ca.jacobian(term_r, xi)
        term_gn = ca.Function(
            "term_gn", [xi, p], [J_N.T @ J_N, J_N.T @ term_r, 0.5 * ca.sumsqr(term_r)]
        )
        # the whole horizon, in MX, with the stage mapped
        W = ca.MX.sym("W", L.nw)
        P = ca.MX.sym("P", L.np * (L.N + 1))
        stride = L.nx + L.nu
        body = ca.reshape(W[: L.N * stride], stride, L.N)
        Xi, U = body[: L.nx, :], body[L.nx :, :]
        xi_N = W[L.N * stride :]
        Pm = ca.reshape(P, L.np, L.N + 1)
        H_stages, g_stages, cost_stages = stage_gn.map(L.N, "serial")(Xi, U, Pm[:, : L.N])
        H_N, g_N, cost_N = term_gn(xi_N, Pm[:, L.N])
        H = ca.diagcat(*ca.horzsplit(H_stages, stride), H_N)
        g = ca.vertcat(ca.vec(g_stages), g_N)
        Xi_next = ca.horzcat(Xi[:, 1:], xi_N)
        gaps = ca.vec(self.dyn.map(L.N, "serial")(Xi, U) - Xi_next)
        A = ca.jacobian(gaps, W)
        self.qp_data = ca.Function(
            "qp_data",
            [W, P],
            [H, g, A, gaps, ca.sum2(cost_stages) + cost_N],
            ["W", "P"],
            ["H", "g", "A", "gaps", "cost"],
        )
        # the residuals over the horizon: Ipopt's objective
        R = ca.vertcat(
            ca.vec(self.stage.map(L.N, "serial")(Xi, U, Pm[:, : L.N])), self.term(xi_N, Pm[:, L.N])
        )
        self.W_sym, self.P_sym, self.R_sym, self.gaps_sym = W, P, R, gaps

    def term_costs(self, xi: np.ndarray, u: np.ndarray, p: np.ndarray) -> dict[str, float]:
        """Each term's stage cost 1/2 |r|^2 at state ``xi``, input ``u`` and stage parameters
        ``p``: which of them a robot held off its goal is held by."""
        r = np.asarray(self.stage(xi, u, p)).ravel()
        out, start = {}, 0
        for name, rows in self.stage_rows:
            part = r[start : start + rows]
            out[name] = out.get(name, 0.0) + 0.5 * float(part @ part)
            start += rows
        return out

    # --- compiled linearization, QP solver, NLP solver ------------------------------------
    def _hash(self) -> str:
        h = hashlib.sha256()
        h.update(self.opts.key().encode())
        h.update(str(self.base_only).encode())
        h.update(self.robot.urdf.read_bytes())
        h.update(repr(self.robot.spheres).encode())
        h.update(ca.__version__.encode())
        # the function itself: a change to the formulation must not load a stale build
        h.update(self.qp_data.serialize().encode())
        return h.hexdigest()[:16]

    def compiled(self) -> ca.Function:
        """The linearization as compiled C (gcc -O2), built once and cached on disk."""
        name = f"mpc_{'base' if self.base_only else 'whole'}_{self._hash()}"
        cache = compiled_cache()
        so = cache / f"{name}.so"
        if not so.exists() and shutil.which("gcc"):
            cache.mkdir(parents=True, exist_ok=True)
            c_file = cache / f"{name}.c"
            gen = ca.CodeGenerator(c_file.name, {"with_header": False})
            gen.add(self.qp_data)
            gen.generate(str(cache) + "/")
            tmp = so.with_suffix(".so.tmp")
            subprocess.run(
                ["gcc", "-O2", "-fPIC", "-shared", str(c_file), "-o", str(tmp)],
                check=True,
                capture_output=True,
            )
            tmp.replace(so)  # atomic: two processes compiling at once both end well
        if so.exists():
            return ca.external("qp_data", str(so))
        return self.qp_data  # no compiler: the same function, interpreted

    def qp_solver(self, data: ca.Function) -> ca.Function:
        """HPIPM, through casadi's ``conic``, with the OCP's stage structure (on the AVX2
        BLASFEO where it is installed: :mod:`services.mpc.blasfeo`)."""
        blasfeo.load()
        L = self.layout
        H = data.sparsity_out(0)
        A = data.sparsity_out(2)
        opts = {
            "N": L.N,
            "nx": [L.nx] * (L.N + 1),
            "nu": [L.nu] * L.N + [0],
            "ng": [0] * (L.N + 1),
            # residuals of 1e-6 are enough for a step of the RTI (1e-8 before): Fig. 5a's
            # pick from 7 to 6 interior-point iterations (median), the crowd of eight's from 9
            # to 8. Starting the barrier at 0.1 instead of HPIPM's default took them to 5 and 6,
            # but drove household encounter 8 into the wall (a knife-edge case: 1 cm clear)
            "hpipm": {
                "mode": "speed_abs",
                "iter_max": 50,
                "res_g_max": 1e-6,
                "res_b_max": 1e-6,
                "res_d_max": 1e-6,
                "res_m_max": 1e-6,
            },
            "error_on_fail": False,
        }
        return ca.conic("rti_qp", "hpipm", {"h": H, "a": A}, opts)

    def nlp_solver(self) -> ca.Function:
        """Ipopt on the full NLP: the converged reference the RTI is compared against."""
        nlp = {
            "x": self.W_sym,
            "p": self.P_sym,
            "f": 0.5 * ca.sumsqr(self.R_sym),
            "g": self.gaps_sym,
        }
        opts = {
            "ipopt.max_iter": self.opts.max_iterations,
            "ipopt.print_level": 0,
            "print_time": False,
            "ipopt.tol": 1e-8,
            "ipopt.warm_start_init_point": "yes",
            "ipopt.mu_init": 1e-4,
            "ipopt.hessian_approximation": "exact",
            "error_on_fail": False,
        }
        return ca.nlpsol("reference", "ipopt", nlp, opts)
