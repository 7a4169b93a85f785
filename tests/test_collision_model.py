"""The motion planner's collision model against brute force: every pair's signed distance from
coal, the gradient from finite differences, the penalty and the rows at the configurations a
plan passes through (the robot alone, holding a door, carrying a can)."""

from __future__ import annotations

import numpy as np
import pytest

from services.core.collision import coal_distance, to_coal
from services.core.scene import load_scene
from services.motion_planner import MotionPlanner
from services.motion_planner.collisions import CollisionModel
from tests.harness.action_cases import make_case, make_pick_from
from tests.harness.levers import fastest_over_lever


@pytest.fixture(scope="module")
def household():
    return load_scene("household")


def _brute_force(model: CollisionModel, x: np.ndarray, pairs=None) -> np.ndarray:
    """The signed distance at ``x`` of every pair (or of ``pairs``) from coal, no broadphase."""
    vkc = model.vkc
    vkc.kinematics(x)
    tf = [to_coal(m) for m in vkc.geom_data.oMg]
    pairs = range(len(model.pairs)) if pairs is None else pairs
    out = np.full(len(model.pairs), np.nan)
    for i in pairs:
        pair = model.pairs[i]
        a = vkc.geom.geometryObjects[pair.a].geometry
        if pair.b < 0:
            shape = model.scene[-1 - pair.b]
            b, tf_b = shape.shape, to_coal(shape.placement)
        else:
            b, tf_b = vkc.geom.geometryObjects[pair.b].geometry, tf[pair.b]
        out[i] = coal_distance(a, tf[pair.a], b, tf_b).distance
    return out


def _configurations(household, action: str, count: int):
    """The collision model of ``action``'s problem and configurations between its start and
    its first candidate's goal region, jittered, many of them near or in contact."""
    case = make_case(household, action, 3)
    planner = MotionPlanner(household)
    problem = planner.problem(case.action, case.object, case.target, case.world)
    model, vkc = problem.collisions, problem.vkc
    rng = np.random.default_rng(11)
    span = vkc.upper - vkc.lower
    span[~np.isfinite(span)] = 2.0
    configurations = []
    for _ in range(count):
        x = problem.x0 + rng.normal(scale=0.15, size=vkc.nq) * np.minimum(span, 2.0)
        configurations.append(np.clip(x, vkc.lower, vkc.upper))
    return model, configurations


@pytest.mark.parametrize("action", ["pick-can", "open-door", "place-can-on-table"])
def test_distances_rows_and_penalty_are_coals_on_every_pair_within_range(household, action):
    model, configurations = _configurations(household, action, 60)
    reach = model.opts.check_range
    checked_rows = in_contact = 0
    for x in configurations:
        exact = _brute_force(model, x)
        in_contact += int((exact < model.margins).any())
        # the penalty: every pair inside its margin, and no other (to 1e-5 m: coal answers to
        # 1e-6 relative, and here through pinocchio, by another code path)
        expected = np.maximum(model.margins - exact, 0.0).sum()
        assert model.violation(x) == pytest.approx(expected, abs=1e-5)
        # pair distances up to a horizon
        horizon = 0.05
        np.testing.assert_allclose(
            model.pair_distances(x, horizon), np.minimum(exact, horizon), atol=1e-5
        )
        # the base placements' test: the base spheres against the scene, up to the range
        spheres = set(model.vkc.base_sphere_geoms)
        base = [i for i, pair in enumerate(model.pairs) if pair.a in spheres and pair.b < 0]
        expected_base = min(reach, float(np.min(exact[base] - model.margins[base])))
        assert model.base_clearance(x) == pytest.approx(expected_base, abs=1e-5)
        # rows: exactly the pairs within margin + range, their distances and gradients
        rows = model.rows(x)
        within = set(np.flatnonzero(exact <= model.margins + reach).tolist())
        assert {r.pair for r in rows} == within
        for r in rows:
            assert r.distance == pytest.approx(exact[r.pair], abs=1e-5)
            assert r.margin == model.margins[r.pair]
        rows = list(rows)
        # the gradient against central differences (off contact): a few rows, and every row
        # of a pair of two chain shapes (both ends move)
        checked = rows[:4] + [r for r in rows[4:] if model.pairs[r.pair].b >= 0]
        for r in checked:
            if abs(r.distance) < 2e-3:
                continue
            h = 1e-3  # coal's GJK answers to about 1e-6 m: a smaller step is noise
            numeric = np.array(
                [
                    (
                        _brute_force(model, x + h * e, [r.pair])[r.pair]
                        - _brute_force(model, x - h * e, [r.pair])[r.pair]
                    )
                    / (2 * h)
                    for e in np.eye(len(x))
                ]
            )
            np.testing.assert_allclose(r.gradient, numeric, rtol=2e-2, atol=5e-3, err_msg=r.label)
            checked_rows += 1
    assert checked_rows > 10 and in_contact > 5  # the sample reaches contact and range
    # the base placements' batch: the bounds of all, coal only where they cannot decide
    clear = [model.base_clearance(x) >= 0.0 for x in configurations]
    assert 0 < sum(clear) < len(clear)  # clear and blocked placements both
    asked: list[int] = []
    exact, by_box = model.base_clearance, model._base_exact
    model.base_clearance = lambda x: asked.append(1) or exact(x)
    try:
        batch = np.array(configurations)
        np.testing.assert_array_equal(model.base_clear(batch), clear)
        boxes_decided = len(asked)  # these blocked placements: all by a box's bound alone
        # every bound taken for a lower bound only (as a cylinder's or a mesh's is): the
        # placements a bound cannot clear go to coal, with the same answers
        model._base_exact = np.zeros_like(model._base_exact)
        np.testing.assert_array_equal(model.base_clear(batch), clear)
    finally:
        del model.base_clearance
        model._base_exact = by_box
    assert boxes_decided == 0 and len(asked) >= len(clear) - sum(clear)
    # the batch gives what one configuration at a time gives (to GJK's tolerance: its guesses
    # are warm-started from the pair's last query)
    np.testing.assert_allclose(
        model.violations(configurations), [model.violation(x) for x in configurations], atol=1e-6
    )


@pytest.mark.parametrize("action", ["open-door", "pick-can", "place-can-on-table"])
def test_no_point_of_a_shape_moves_faster_than_its_lever_arm(household, action):
    """The sweep bounds' lever arms (``lever_arms.py``): at random configurations, every point
    on each shape's bounding sphere moves, per unit of one coordinate, no faster than L(g, k)
    (central differences); and they are not the old 1.6 m for every joint: the fingers' lever
    about the last wrist joint is under 0.3 m, a held door's about the base's heading over 1.6 m
    (where the constant understated it)."""
    from services.motion_planner.lever_arms import lever_arms

    model, configurations = _configurations(household, action, 12)
    vkc = model.vkc
    shapes = list(vkc.geom.geometryObjects)
    levers = lever_arms(vkc.model, shapes)
    assert fastest_over_lever(vkc, levers, configurations) > 0.3  # the bound is not vacuous
    fingers = [g for g, obj in enumerate(shapes) if vkc.link_name(g) == "finger_left"]
    wrist_3 = vkc.model.joints[vkc.model.getJointId("wrist_3_joint")].idx_v
    assert max(levers[g, wrist_3] for g in fingers) < 0.3
    if vkc.object_geoms and action == "open-door":
        door = [g for g, link in vkc.object_geoms.items() if link == "door"]
        assert max(levers[g, 2] for g in door) > 1.6


def test_a_vanishing_normal_falls_back_to_the_witnesses_then_to_up():
    from services.core.collision import unit_normals

    normals = np.array([[0.0, 3.0, 4.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]])
    gaps = np.array([[1.0, 0.0, 0.0], [0.0, -2.0, 0.0], [0.0, 0.0, 0.0]])
    np.testing.assert_allclose(
        unit_normals(normals, gaps), [[0.0, 0.6, 0.8], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    )


def test_the_broadphase_bounds_every_pair_from_below_in_a_room_turned_a_quarter():
    """Each pair's broadphase bound, for a whole trajectory in one evaluation, is at most
    coal's distance, and it is the formula of ``broadphase.py`` evaluated pair by pair: the
    chain shape's sphere against the scene box's own frame. The studio's cabinet and desk are
    turned a quarter turn, so a frame mixed up between the boxes' axes would show."""
    studio = load_scene("studio")
    case = make_pick_from(studio, "tea_can", "cabinet", "shelf", 2)
    problem = MotionPlanner(studio).problem(case.action, case.object, case.target, case.world)
    model, vkc = problem.collisions, problem.vkc
    rng = np.random.default_rng(5)
    configurations = np.clip(
        problem.x0 + rng.normal(scale=0.2, size=(40, vkc.nq)), vkc.lower, vkc.upper
    )
    bounds = model.bounds.lower_bounds(model._origins(configurations))
    assert bounds.shape == (len(configurations), len(model.pairs))
    radius = model.bounds.radius
    near = 0
    for x, bound in zip(configurations, bounds, strict=True):
        exact = _brute_force(model, x)
        assert np.all(bound <= exact + 1e-9)
        near += int((exact < 0.1).sum())
        centres = np.array([m.translation for m in vkc.geom_data.oMg])
        for i, pair in enumerate(model.pairs):
            if pair.b < 0:
                shape = model.scene[-1 - pair.b]
                shape.shape.computeLocalAABB()
                lo, hi = (
                    np.array(shape.shape.aabb_local.min_),
                    np.array(shape.shape.aabb_local.max_),
                )
                local = shape.placement.actInv(centres[pair.a])
                outside = np.maximum(np.abs(local - (lo + hi) / 2) - (hi - lo) / 2, 0.0)
                expected = np.linalg.norm(outside) - radius[pair.a]
            else:
                gap = np.linalg.norm(centres[pair.a] - centres[pair.b])
                expected = gap - radius[pair.a] - radius[pair.b]
            assert bound[i] == pytest.approx(expected, abs=1e-9)
    assert near > 0  # some of these configurations come close to something
