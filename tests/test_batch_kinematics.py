"""The broadphase's batch forward pass puts every chain geometry where pinocchio does, on the
chains the planner builds (the robot alone, holding a door on its inverted hinge, holding a
drawer on its inverted rail), and refuses a joint it does not model."""

from __future__ import annotations

from itertools import islice

import numpy as np
import pinocchio as pin
import pytest

from services.core.robot_model import load_robot
from services.core.scene import load_scene
from services.motion_planner.actions.pick import bar_axis
from services.motion_planner.batch_kinematics import GeometryOrigins, UnsupportedJoint
from services.motion_planner.grasps import handle_grasps
from services.motion_planner.vkc import build_vkc
from tests.test_collision_model import _configurations


@pytest.fixture(scope="module")
def robot():
    return load_robot()


def _chains(robot):
    household, kitchen = load_scene("household"), load_scene("kitchen")
    yield "robot", robot.model, robot.geom
    for scene, name in ((household, "cabinet"), (kitchen, "drawer_unit")):
        thing = scene.object(name)
        spec = thing.articulated
        grasp = handle_grasps(bar_axis(thing, spec.handle))[0].inverse()
        vkc = build_vkc(robot, thing, grasp, thing.pose)
        yield name, vkc.model, vkc.geom


def test_every_geometry_origin_is_pinocchios_at_random_configurations(robot):
    kinds = set()
    for name, model, geometry in _chains(robot):
        kinds |= {j.shortname() for j in model.joints}
        origins = GeometryOrigins(model, list(geometry.geometryObjects))
        rng = np.random.default_rng(5)
        lo = np.where(np.isfinite(model.lowerPositionLimit), model.lowerPositionLimit, -3.0)
        hi = np.where(np.isfinite(model.upperPositionLimit), model.upperPositionLimit, 3.0)
        X = rng.uniform(np.maximum(lo, -3.0), np.minimum(hi, 3.0), (40, model.nq))
        batch = origins(X)
        data, placed = model.createData(), pin.GeometryData(geometry)
        assert batch.shape == (40, len(geometry.geometryObjects), 3)
        for x, got in zip(X, batch, strict=True):
            pin.forwardKinematics(model, data, x)
            pin.updateGeometryPlacements(model, data, geometry, placed)
            expected = np.array([m.translation for m in islice(placed.oMg, len(got))])
            np.testing.assert_allclose(got, expected, atol=1e-12, err_msg=name)
    # the chains exercise each kind of joint the pass models
    modelled = {"JointModelPX", "JointModelRZ", "JointModelRevoluteUnaligned"}
    assert modelled | {"JointModelPrismaticUnaligned"} <= kinds


def test_a_joint_it_does_not_model_is_refused_by_name():
    model = pin.Model()
    model.addJoint(0, pin.JointModelPlanar(), pin.SE3.Identity(), "planar")
    with pytest.raises(UnsupportedJoint, match="JointModelPlanar"):
        GeometryOrigins(model, [])


def test_the_collision_models_candidates_are_those_of_the_pinocchio_pass(robot):
    """``candidates_along`` with the batch pass and with the per-configuration pinocchio pass
    it falls back to for another joint type: the same pairs at every configuration."""
    for action in ("open-door", "place-can-on-table"):
        model, configurations = _configurations(load_scene("household"), action, 40)
        assert model._origins is not None
        batch = model.candidates_along(configurations, model.opts.check_range)
        model._origins = None  # what a chain with an unsupported joint does
        loop = model.candidates_along(configurations, model.opts.check_range)
        assert sum(len(c) for c in batch) > 0
        for a, b in zip(batch, loop, strict=True):
            np.testing.assert_array_equal(a, b)
