"""The OCP's residuals term by term against a hand computation (Eq. 4-9): tracking and
smoothness, pedestrians, walls, furniture, and the attachment term of the base-only OCP."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from services.core.robot_model import load_robot
from services.mpc.ocp import Ocp
from services.mpc.options import MpcOptions

OPTS = MpcOptions(horizon=0.2)  # four stages: the terms are stage-wise, the horizon is moot


@pytest.fixture(scope="module")
def robot():
    return load_robot()


def _f(barrier, x) -> np.ndarray:
    """sqrt(f_d(x)) of Eq. 5, as printed in the barrier's docstring."""
    return np.sqrt(
        1.0 / (barrier.alpha1 + np.exp(barrier.alpha2 * (np.asarray(x) - barrier.alpha3)))
    )


def _box_distance(point, cx, cy, yaw, hx, hy) -> float:
    """Signed distance to the footprint rectangle, smoothed by 1e-6 m^2 as the OCP's is (so
    that its derivative exists on the rectangle's boundary), less the depth inside."""
    c, s = np.cos(yaw), np.sin(yaw)
    dx, dy = point[0] - cx, point[1] - cy
    lx, ly = c * dx + s * dy, -s * dx + c * dy
    ex, ey = abs(lx) - hx, abs(ly) - hy
    ox, oy = max(ex, 0.0), max(ey, 0.0)
    return float(np.sqrt(ox**2 + oy**2 + 1e-6) + min(max(ex, ey), 0.0))


def test_whole_body_residuals_match_the_hand_computation(robot):
    o = replace(OPTS, q_penetration=1e4)  # with the penetration terms (the default since 12-21)
    ocp = Ocp(robot, o)
    L = ocp.layout
    rng = np.random.default_rng(4)
    z = np.concatenate([[1.0, 2.0, 0.4], rng.uniform(-1, 1, 6)])
    u_prev, u = rng.uniform(-0.3, 0.3, 9), rng.uniform(-0.3, 0.3, 9)
    z_ref = z + rng.normal(scale=0.05, size=9)
    # one pedestrian near the robot, the rest of the slots farther off
    peds = np.array([[1.6, 2.3, 0.25]] + [[5.0 + k, 5.0, 0.25] for k in range(o.max_pedestrians)])
    peds = peds[: o.max_pedestrians]
    walls = np.array(  # (cx, cy, yaw, half length, half thickness, sqrt w, the plan's overlap)
        [  # the sides, a partition the robot is in (the penetration terms act)
            [-0.05, 2.0, np.pi / 2, 2.0, 0.05, 1.0, 0.0],
            [2.0, -0.05, 0.0, 2.0, 0.05, 0.6, 0.0],
            [1.0, 2.3, np.pi / 2, 0.5, 0.05, 1.0, 0.02],
            [4.05, 2.0, np.pi / 2, 2.0, 0.05, 0.0, 0.0],
        ]
    )
    furniture = np.array(  # (cx, cy, yaw, half x, half y, allowance): the plan's own nearness
        [  # the first overlaps the base (the penetration term acts)
            [1.3, 2.1, 0.3, 0.4, 0.2, 0.1],
            [0.0, 0.0, 0.0, 0.3, 0.3, 0.0],
            [3.0, 1.0, -0.2, 0.5, 0.25, 0.2],
        ]
    )[: o.max_furniture]
    p = np.concatenate([z_ref, peds.ravel(), walls[: o.max_walls].ravel(), furniture.ravel()])
    assert p.size == L.np and [name for name, _ in L.widths] == [
        "tracking",
        "pedestrians",
        "walls",
        "furniture",
    ]
    r = np.array(ocp.stage(np.concatenate([z, u_prev]), u, p)).ravel()

    qz = np.array([o.q_position] * 2 + [o.q_heading] + [o.q_arm] * 6)
    qdu = np.array([o.q_du_linear] * 2 + [o.q_du_angular] * 7)
    expected = [np.sqrt(qz) * (z - z_ref), np.sqrt(qdu) * (u - u_prev)]
    centres, radii = robot.sphere_centers(z), robot.sphere_radii
    for px, py, pr in peds:  # Eq. 5-7: every sphere against each pedestrian's cylinder
        d = np.sqrt((centres[:, 0] - px) ** 2 + (centres[:, 1] - py) ** 2 + 1e-9) - radii - pr
        expected.append(np.sqrt(o.q_pedestrian) * _f(o.pedestrian_barrier, d))
    base = [i for i, s in enumerate(robot.spheres) if s.link == "base_link"]
    pen = np.sqrt(o.q_penetration)
    penetrations = 0
    for cx, cy, yaw, hx, hy, root_w, overlap in walls[: o.max_walls]:  # Eq. 8: every sphere
        for i, c in enumerate(centres):
            d = _box_distance(c, cx, cy, yaw, hx, hy) - radii[i]
            expected.append([np.sqrt(o.q_planar) * root_w * _f(o.wall_barrier, d)])
            if i in base:  # and the base's past contact, beyond the plan's overlap
                expected.append([pen * max(0.0, -(d + overlap))])
                penetrations += d + overlap < 0
    for cx, cy, yaw, hx, hy, allowance in furniture:  # the base's spheres, each footprint
        for i in base:
            d = _box_distance(centres[i], cx, cy, yaw, hx, hy) - radii[i]
            expected.append([np.sqrt(o.q_planar) * _f(o.furniture_barrier, d + allowance)])
            overlap = max(0.0, allowance - o.furniture_plan_margin)
            expected.append([pen * max(0.0, -(d + overlap))])
            penetrations += d + overlap < 0
    assert penetrations >= 2  # the case exercises the penetration terms
    np.testing.assert_allclose(r, np.concatenate(expected), rtol=1e-9, atol=1e-9)


def test_the_attachment_term_keeps_the_base_within_its_band(robot):
    ocp = Ocp(robot, OPTS, base_only=True)
    o = OPTS
    assert ocp.layout.slice("attachment") == slice(ocp.layout.np - 4, ocp.layout.np)
    z, u_prev, u = np.array([1.0, 2.0, 0.4]), np.zeros(3), np.array([0.1, 0.0, 0.05])
    far = np.tile([50.0, 50.0, 0.25], o.max_pedestrians)  # no pedestrian, wall or piece in reach
    walls = np.tile([70.0, 70.0, 0.0, 0.1, 0.1, 1.0, 0.0], o.max_walls)
    furniture = np.tile([60.0, 60.0, 0.0, 0.1, 0.1, 0.0], o.max_furniture)
    handle = np.array([1.6, 2.4])
    for d_low, d_up in ((0.60, 0.80), (0.80, 0.90), (0.30, 0.50)):  # inside, too near, too far
        p = np.concatenate([z, far, walls, furniture, [*handle, d_low, d_up]])
        r = np.array(ocp.stage(np.concatenate([z, u_prev]), u, p)).ravel()
        da = np.sqrt(np.sum((z[:2] - handle) ** 2) + 1e-9)
        by_hand = np.sqrt(o.q_attachment) * _f(o.attachment_barrier, [d_up - da, da - d_low])
        np.testing.assert_allclose(r[-2:], by_hand, rtol=1e-9)
    # the band's cost grows as the base leaves it
    inside = np.sqrt(o.q_attachment) * _f(o.attachment_barrier, [0.8 - da, da - 0.6])
    outside = np.sqrt(o.q_attachment) * _f(o.attachment_barrier, [0.5 - da, da - 0.3])
    assert np.sum(outside**2) > 10 * np.sum(inside**2)


@pytest.mark.parametrize("base_only", [False, True])
def test_the_linearization_is_the_gauss_newton_model_of_the_horizon(robot, base_only):
    """H = J'J, g = J'R and the cost 1/2 |R|^2 of the residuals over the whole horizon, and A
    the dynamics' Jacobian, as the stage-wise blocks assemble them."""
    import casadi as ca

    ocp = Ocp(robot, OPTS, base_only=base_only)
    L = ocp.layout
    rng = np.random.default_rng(7)
    W = rng.uniform(-0.5, 0.5, L.nw)
    P = rng.uniform(0.0, 2.0, L.np * (L.N + 1))  # pedestrians, walls and furniture nearby
    R = ca.Function("R", [ocp.W_sym, ocp.P_sym], [ocp.R_sym, ca.jacobian(ocp.R_sym, ocp.W_sym)])
    gaps = ca.Function("gaps", [ocp.W_sym], [ocp.gaps_sym, ca.jacobian(ocp.gaps_sym, ocp.W_sym)])
    r, J = (np.array(x) for x in R(W, P))
    c, A_ref = (np.array(x) for x in gaps(W))
    H, g, A, gap, cost = (np.array(ca.densify(x)) for x in ocp.qp_data(W, P))
    assert np.abs(J).max() > 0.1  # the point is one where the barriers are active
    np.testing.assert_allclose(H, J.T @ J, atol=1e-9 * max(1.0, np.abs(H).max()))
    np.testing.assert_allclose(g.ravel(), J.T @ r.ravel(), atol=1e-9)
    np.testing.assert_allclose(cost.item(), 0.5 * float(r.ravel() @ r.ravel()), rtol=1e-12)
    np.testing.assert_allclose(A, A_ref, atol=1e-12)
    np.testing.assert_allclose(gap.ravel(), c.ravel(), atol=1e-12)


def test_a_base_guide_moves_a_straying_warm_start_onto_it_and_leaves_a_near_one(robot):
    """The detour's path as the solve's starting point (solver.BaseGuide): a warm start whose
    base stays put, 1.5 m off a path to the side, gets that path's positions and the inputs
    that drive along it (the dynamics' gaps closed); one within the tolerance is kept."""
    from services.mpc.solver import BaseGuide, HorizonSolver

    solver = HorizonSolver(Ocp(robot, MpcOptions()))
    L, dt = solver.L, solver.ocp.opts.dt
    xi = np.zeros(L.nx)
    xi[:3] = [1.0, 0.0, 0.7]
    W = np.zeros(L.nw)
    W[solver.x_idx] = np.tile(xi, L.N + 1)
    t = dt * np.arange(L.N + 1)
    path = np.column_stack([1.0 + 0.1 * t, 0.3 * t])
    guided = solver._guided(W, BaseGuide(path, tolerance=0.25))
    xs = guided[solver.x_idx].reshape(L.N + 1, L.nx)
    us = guided[solver.u_idx].reshape(L.N, L.nu)
    np.testing.assert_allclose(xs[:, :2], path)
    following = np.array([np.array(solver.ocp.dyn(xs[k], us[k])).ravel() for k in range(L.N)])
    np.testing.assert_allclose(following[:, :2], xs[1:, :2], atol=1e-9)
    np.testing.assert_allclose(following[:, L.nz :], xs[1:, L.nz :], atol=1e-12)
    near = np.column_stack([np.full(L.N + 1, 1.2), np.zeros(L.N + 1)])
    assert solver._guided(W, BaseGuide(near, tolerance=0.25)) is W


def test_the_references_clearances_are_the_nearest_sphere_to_each_rectangle(robot):
    """The parameters' distances, all rectangles and stages in one broadcast, against the
    point-by-point distance (0 inside): every box at every stage, and a held door's box at
    its own stage only."""
    from services.mpc.detour import base_body
    from services.mpc.terms.rectangles import box_distance, reference_clearance, stage_clearance

    rng = np.random.default_rng(11)
    boxes = np.column_stack(
        [rng.uniform(-2, 2, (5, 2)), rng.uniform(-np.pi, np.pi, 5), rng.uniform(0.05, 0.8, (5, 2))]
    )
    points = rng.uniform(-3, 3, (7, 4, 2))

    def outside(p, cx, cy, yaw, hx, hy) -> float:
        c, s = np.cos(yaw), np.sin(yaw)
        lx, ly = c * (p[0] - cx) + s * (p[1] - cy), -s * (p[0] - cx) + c * (p[1] - cy)
        return float(np.hypot(max(abs(lx) - hx, 0.0), max(abs(ly) - hy, 0.0)))

    expected = [[min(outside(p, *box) for p in stage) for box in boxes] for stage in points]
    got = box_distance(boxes, points)
    assert got.shape == (7, 5)
    np.testing.assert_allclose(got, expected, atol=1e-12)
    assert (got == 0.0).any() and (got > 0.0).any()  # points inside some and outside others
    base = base_body(robot)
    refs = np.column_stack([rng.uniform(-2, 2, (6, 2)), rng.uniform(-np.pi, np.pi, 6)])
    per_stage = rng.uniform(-1, 1, (6, 5)) * [2, 2, np.pi, 0, 0] + [0, 0, 0, 0.4, 0.2]
    every = reference_clearance(per_stage, refs, base)  # (stages, boxes)
    np.testing.assert_allclose(stage_clearance(per_stage, refs, base), np.diagonal(every))
