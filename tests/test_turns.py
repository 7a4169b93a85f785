"""Whole turns of the arm's joints (``services/motion_planner/turns.py``): the goal IK ends,
and the tucked seed passes, at the turns nearest where the arm comes from. Before, the goal IK
started from postures at q = 0 and ended wherever its iterations took it: after a pick that
left the shoulder at 5.4 rad, the place into the kitchen's drawer unwound it by 5 rad, the
tuck went through q = 0 both ways, and the seeds broke the step limits by 10 rad in all."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from services.core.robot_model import BASE_DOF, ROBOT_DOF
from services.core.scene import load_scene
from services.motion_planner import MotionPlanner
from services.motion_planner.turns import nearest_turns
from tests.harness.action_cases import make_case

ARM = slice(BASE_DOF, ROBOT_DOF)


@pytest.fixture(scope="module")
def household():
    return load_scene("household")


def _nearest_possible(q: float, reference: float, lower: float, upper: float) -> float:
    """The smallest |q + 2 pi k - reference| over the k that keep q + 2 pi k in the limits."""
    moved = q + 2 * np.pi * np.arange(-3, 4)
    moved = moved[(moved >= lower) & (moved <= upper)]
    return float(np.min(np.abs(moved - reference)))


def test_nearest_turns_keeps_every_link_where_it_was_and_each_joint_nearest(household):
    planner = MotionPlanner(household)
    case = make_case(household, "pick-can", 0)
    vkc = planner.problem(case.action, case.object, case.target, case.world).vkc
    rng = np.random.default_rng(3)
    for _ in range(50):
        x = rng.uniform(vkc.lower, vkc.upper)
        reference = rng.uniform(vkc.lower, vkc.upper)
        moved = nearest_turns(x, reference, vkc.lower, vkc.upper)
        assert np.all(moved >= vkc.lower) and np.all(moved <= vkc.upper)
        np.testing.assert_array_equal(moved[:BASE_DOF], x[:BASE_DOF])
        turns = (moved[ARM] - x[ARM]) / (2 * np.pi)
        np.testing.assert_allclose(turns, np.round(turns), atol=1e-12)
        for j in range(BASE_DOF, ROBOT_DOF):
            best = _nearest_possible(x[j], reference[j], vkc.lower[j], vkc.upper[j])
            assert abs(moved[j] - reference[j]) == pytest.approx(best, abs=1e-12)
        a = vkc.kinematics(x).frame_pose(vkc.tcp_frame)
        b = vkc.kinematics(moved).frame_pose(vkc.tcp_frame)
        assert np.linalg.norm(pin.log6(a.actInv(b)).vector) < 1e-9


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_a_pick_from_an_arm_wound_a_turn_ends_at_the_turns_nearest_its_start(household, seed):
    """The shoulder, the wrist 1 and the wrist 3 start a whole turn away from the goal IK's
    postures: the pick ends within half a turn of where each joint started, or as near as
    the limits allow."""
    case = make_case(household, "pick-can", seed)
    truth = case.world
    arm = np.array(truth.robot.arm)
    arm[[0, 5]] = 0.6  # rad: the tuck's shoulder and wrist 3 turned off the limits' middle
    wound = arm.copy()
    for j in (0, 3, 5):
        wound[j] += 2 * np.pi if arm[j] < 0 else -2 * np.pi

    def start(joints: np.ndarray):
        robot = truth.robot.model_copy(update={"arm": joints.tolist()})
        return truth.model_copy(update={"robot": robot})

    out = MotionPlanner(household).plan("pick", case.object, None, start(wound), rng_seed=seed)
    positions = np.asarray(out.trajectory.positions)
    vkc = out.vkc
    for j in range(BASE_DOF, ROBOT_DOF):
        first, last = positions[0, j], positions[-1, j]
        possible = _nearest_possible(last, first, vkc.lower[j], vkc.upper[j])
        assert abs(last - first) <= max(np.pi, possible + 1e-9), (j, first, last)
