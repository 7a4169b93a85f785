"""The SCO's pieces on their own: the null-space elimination of the equality terms, the
second-order correction, and the interior samples of the continuous collision check."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from services.core.robot_model import load_robot
from services.motion_planner.goals import FrameGoal, GoalSet, residual, residual_and_jacobian
from services.motion_planner.sco import ScoOptions, _Problem
from services.motion_planner.sco_qp import null_space
from services.motion_planner.vkc import build_vkc


def _trajectory_rows(rows, nv: int):
    """Single rows (t, w, DistanceRow) as the QP takes them."""
    from services.motion_planner.distance_rows import TrajectoryRows

    if not rows:
        return TrajectoryRows.stack([], nv)
    return TrajectoryRows(
        np.array([t for t, _, _ in rows], int),
        np.array([w for _, w, _ in rows], float),
        np.array([r.gradient for _, _, r in rows]),
        np.array([r.distance - r.margin for _, _, r in rows]),
    )


def test_the_null_space_parametrization_satisfies_the_linearized_terms_for_any_z():
    rng = np.random.default_rng(3)
    T, n = 5, 10
    eq_r, eq_J, eq_t = [], [], []
    for t, rows in ((2, 6), (4, 6), (4, 2)):  # two terms stacked at waypoint 4
        eq_r.append(rng.normal(size=rows))
        eq_J.append(rng.normal(size=(rows, n)))
        eq_t.append(t)
    P, B = null_space(eq_r, eq_J, eq_t, T, n)
    assert B.shape == ((T - 1) * n, 2 * n + (n - 6) + (n - 8))  # free directions only
    for _ in range(5):
        delta = P + B @ rng.normal(size=B.shape[1])
        for r, J, t in zip(eq_r, eq_J, eq_t, strict=True):
            np.testing.assert_allclose(J @ delta[(t - 1) * n : t * n], -r, atol=1e-9)
    # waypoint 2's block: orthonormal columns that J maps to zero, and P its least-norm solution
    block = B[n : 2 * n][:, np.abs(B[n : 2 * n]).sum(axis=0) > 0]
    np.testing.assert_allclose(block.T @ block, np.eye(n - 6), atol=1e-12)
    np.testing.assert_allclose(eq_J[0] @ block, 0.0, atol=1e-12)
    np.testing.assert_allclose(P[n : 2 * n], -np.linalg.pinv(eq_J[0]) @ eq_r[0], atol=1e-10)
    # a waypoint without terms is free in every direction and has no offset
    np.testing.assert_array_equal(P[:n], 0.0)


def _pick_problem(T: int = 6):
    robot = load_robot()
    vkc = build_vkc(robot)
    x_goal = np.array([1.0, 0.5, 0.3, 0.2, -1.3, 1.9, -0.6, 1.5, 0.1])
    target = vkc.frame_pose(x_goal, vkc.tcp_frame)
    goals = GoalSet(final=[FrameGoal(vkc.tcp_frame, target)], pre=[], pre_index=2)
    collisions = SimpleNamespace(sweep_weights=None, margins=None)
    return _Problem(vkc, collisions, goals, T, ScoOptions()), vkc, x_goal, target


def test_the_second_order_correction_pulls_a_waypoint_back_onto_its_goal():
    problem, vkc, x_goal, _ = _pick_problem()
    term = problem.terms[0][1]
    X = np.tile(x_goal, (problem.T, 1))
    X[-1] = x_goal + np.array([0.02, -0.03, 0.05, 0.04, -0.03, 0.05, 0.02, -0.04, 0.03])
    before = np.abs(residual(term, vkc.kinematics(X[-1]))).max()
    corrected = problem.correct(X, iterations=3)
    after = np.abs(residual(term, vkc.kinematics(corrected[-1]))).max()
    assert before > 1e-2 and after < 1e-6 * before  # Gauss-Newton: quadratic once close
    np.testing.assert_array_equal(corrected[:-1], X[:-1])  # unconstrained waypoints untouched


def test_interior_samples_go_where_a_segment_might_cut_through_a_margin():
    problem, _, x_goal, _ = _pick_problem()
    n = problem.n
    weights = np.zeros((3, n))
    weights[:, :2] = 1.0  # each pair's distance changes at most by the base's travel
    problem.collisions = SimpleNamespace(
        sweep_weights=weights, margins=np.full(3, 0.02), opts=SimpleNamespace(check_range=0.1)
    )
    X = np.tile(x_goal, (problem.T, 1))
    X[2:, 0] += 0.2  # a 20 cm base move between waypoints 1 and 2
    step = problem.opts.sweep_step
    # pair 0 is 1 cm past its margin at both ends of that segment: the sweep may dip into it
    near = {1: {0: 0.03}, 2: {0: 0.03}}
    near[1][2] = near[2][2] = 0.5  # pair 2 clears its margin by more than the sweep there
    samples = problem.interior_samples(X, near)
    k = min(int(np.ceil(0.2 / step)) - 1, problem.opts.max_interior)
    assert [(t, w) for t, w, _ in samples] == [(1, j / (k + 1)) for j in range(1, k + 1)]
    # the samples are there for pair 0 only: pair 2 is proven clear along the segment
    assert all(pairs.tolist() == [0] for _, _, pairs in samples)
    # clear by more than the sweep: no samples; and none where nothing was near
    assert problem.interior_samples(X, {1: {1: 0.5}, 2: {1: 0.5}}) == []
    assert problem.interior_samples(X, {}) == []


def test_the_cost_is_the_weighted_velocity_and_acceleration_sum():
    problem, _, x_goal, _ = _pick_problem(T=4)
    rng = np.random.default_rng(1)
    X = x_goal + rng.normal(scale=0.1, size=(4, problem.n))
    o = problem.opts
    w = np.full(problem.n, o.arm_weight)
    w[:2], w[2] = o.base_weight, o.heading_weight
    by_hand = sum(w @ d**2 for d in np.diff(X, axis=0)) + o.acceleration_weight * sum(
        w @ a**2 for a in np.diff(X, n=2, axis=0)
    )
    assert np.isclose(problem.cost(X), by_hand, rtol=1e-12)


def test_a_row_at_its_margin_that_the_goals_correction_breaks_gets_a_slack():
    """The palm 1 um outside its margin from the can it grasps, at the waypoint the 6-D grasp
    pins: the distance moves only with the goal's own directions, and the goal's linearized
    correction (delta = P at z = 0) takes it 0.1 mm inside. As a hard row it made every QP
    infeasible whatever the trust radius, and the SCO ended where it started."""
    from services.motion_planner.distance_rows import DistanceRow
    from services.motion_planner.goals import residual_and_jacobian
    from services.motion_planner.qp import make_solver
    from services.motion_planner.sco_qp import build_qp

    problem, vkc, x_goal, _ = _pick_problem()
    T = problem.T
    X = np.tile(x_goal, (T, 1))
    term = problem.terms[0][1]
    J_probe = residual_and_jacobian(term, vkc.kinematics(x_goal, jacobians=True))[1]
    # move the last waypoint 0.1 mm along the TCP's x: the goal's residual r[0] = +1e-4
    X[-1] = x_goal + np.linalg.pinv(J_probe)[:, 0] * 1e-4
    r, J = residual_and_jacobian(term, vkc.kinematics(X[-1], jacobians=True))
    assert r[0] > 5e-5
    margin = 0.01
    # d grows with the TCP's x: P (which brings x back by r[0]) takes the row inside
    row = DistanceRow(margin + 1e-6, J[0].copy(), margin, "gripper_link|tea_can/tea_can", 0)
    lin = (_trajectory_rows([(T - 1, 0.0, row)], problem.n), [r], [J], [T - 1])
    qp, info = build_qp(problem, X, lin, mu=20.0, trust=0.3)
    assert info["m"] == 1  # the row has its slack
    for solver in ("proxsuite", "osqp"):
        assert make_solver(solver).solve(qp, None).ok, solver


def test_the_qps_rows_are_the_linearized_distances_steps_and_limits_for_any_z():
    """``build_qp`` assembles its rows sparse: for random z, each distance row of the QP is
    (1 - w) grad . delta_t + w grad . delta_{t+1} with delta = P + B z (x_0 fixed), its
    bound margin - distance less that at delta = 0, and each slack enters only its own row;
    ``model_merit`` (vectorized) is the same model's merit, row by row."""
    from services.motion_planner.distance_rows import DistanceRow
    from services.motion_planner.sco_qp import build_qp, model_merit

    problem, vkc, x_goal, _ = _pick_problem(T=6)
    T, n = problem.T, problem.n
    rng = np.random.default_rng(3)
    X = np.tile(x_goal, (T, 1)) + rng.normal(scale=0.05, size=(T, n))
    X[-1] = x_goal
    term = problem.terms[0][1]
    r, J = residual_and_jacobian(term, vkc.kinematics(X[-1], jacobians=True))
    # waypoint rows (w = 0), interior rows (0 < w < 1, one at t = 0), violated and not
    spec = [(1, 0.0, 0.005), (2, 0.0, 0.05), (0, 0.5, -0.01), (3, 0.25, 0.02), (4, 0.75, -0.03)]
    rows = [
        (t, w, DistanceRow(d, rng.normal(size=n), 0.01, f"pair {k}", k))
        for k, (t, w, d) in enumerate(spec)
    ]
    lin = (_trajectory_rows(rows, n), [r], [J], [T - 1])
    qp, info = build_qp(problem, X, lin, mu=20.0, trust=0.3)
    P, B, Z = info["P"], info["B"], info["B"].shape[1]
    assert info["rows"] == len(rows) and info["m"] >= 2  # the two violated rows have slacks
    C = qp.C.toarray()

    def linearized(full: np.ndarray, t: int, w: float, gradient: np.ndarray) -> float:
        """The row's change for the step ``full`` (T x n, row 0 the fixed start's zeros)."""
        return float(gradient @ ((1 - w) * full[t] + (w * full[t + 1] if w else 0.0)))

    at_p = np.vstack([np.zeros(n), P.reshape(T - 1, n)])
    for _ in range(5):
        z = rng.normal(scale=0.1, size=Z)
        step = np.vstack([np.zeros(n), (P + B @ z).reshape(T - 1, n)])
        values = C[:, :Z] @ z
        for i, (t, w, row) in enumerate(rows):
            moved_by_p = linearized(at_p, t, w, row.gradient)
            # C z >= l is grad . delta >= margin - distance, less the part P already takes
            assert values[i] == pytest.approx(linearized(step, t, w, row.gradient) - moved_by_p)
            assert qp.l[i] == pytest.approx(row.margin - row.distance - moved_by_p)
        # the merit the model predicts for that step: every row's shortfall, one by one
        shortfall = sum(
            max(0.0, row.margin - row.distance - linearized(step, t, w, row.gradient))
            for t, w, row in rows
        )
        Xn = X + step
        goal = float(np.abs(r + J @ step[-1]).sum())
        expected = problem.cost(Xn) + 20.0 * (shortfall + problem.step_violation(Xn) + goal)
        assert model_merit(problem, X, lin, step[1:].ravel(), 20.0) == pytest.approx(expected)
    slacks = C[:, Z:]
    assert np.all(slacks.sum(axis=0) == 1) and set(np.flatnonzero(slacks.sum(axis=1))) >= {2, 4}


def test_a_raised_penalty_stops_once_the_constraints_are_met():
    """Past the first stage the penalty is raised to meet the constraints, and the stage ends
    at its first iterate that meets them: no QP is built at a raised penalty from a trajectory
    within every tolerance. Before, the last stage went on lowering the cost against a
    penalty ten or a hundred times the first (the household's cabinet place and the kitchen's
    drawer place: 186 and 150 iterations over 20 starts each, 161 and 147 since)."""
    import services.motion_planner.sco as sco
    from services.core.scene import load_scene
    from services.motion_planner import MotionPlanner
    from tests.harness.action_cases import make_case

    household = load_scene("household")
    planner = MotionPlanner(household)
    built: list[tuple[float, bool]] = []
    real_build = sco.build_qp

    def build(p, X, lin, mu, trust):
        eq = p.equality_residual(X)
        viol = p.violation(X) + p.step_violation(X)
        residual = float(np.abs(eq).max()) if eq.size else 0.0
        met = viol <= p.opts.collision_tolerance and residual <= p.opts.equality_tolerance
        built.append((mu, met))
        return real_build(p, X, lin, mu, trust)

    mu_init = ScoOptions().mu_init
    for seed in (5, 6):  # picks of the can whose first stage ends short of the constraints
        case = make_case(household, "pick-can", seed)
        sco.build_qp = build
        try:
            planner.plan(case.action, case.object, case.target, case.world)
        finally:
            sco.build_qp = real_build
        assert any(mu > mu_init for mu, _ in built)
        assert not [mu for mu, met in built if mu > mu_init and met]
        built.clear()
