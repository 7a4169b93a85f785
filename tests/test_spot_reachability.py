"""Picks where the object stands at the edge of the arm's reach: the box at the back of a desk
against the kitchen's wall, and the bench's oracle that says which spots no grasp reaches."""

from __future__ import annotations

import time

import numpy as np
import pytest

from benchmarks.graspability import GraspabilityOracle
from services.core.scene import load_scene
from services.motion_planner import MotionPlanner
from tests.harness.action_cases import SPOT_CLASSES, make_pick_from


@pytest.fixture(scope="module")
def kitchen():
    return load_scene("kitchen")


def _back_of_desk(scene, seed: int):
    case = make_pick_from(scene, "tea_box", "desk", SPOT_CLASSES[seed % 3], seed)
    box = next(o for o in case.world.objects if o.name == "tea_box")
    desk = scene.objects["desk"]
    back_edge = desk.pose.translation[1] + desk.support.min[1]
    # the seeds below put the box 0.1 m from the desk's back edge, 0.5 m from its front
    assert box.pose.position[1] - back_edge < 0.11
    return case


@pytest.mark.slow
@pytest.mark.parametrize("seed", [2, 4, 8])
def test_a_box_at_the_back_of_a_desk_against_a_wall_is_picked(kitchen, seed):
    # only a base turned square to the desk's end, or at the far end of the arm's reach,
    # leaves the base's corner out of the desk: the first draw of base placements (facing
    # the box within 0.35 rad, 0.85 m at most) found none for seeds 4 and 8
    case = _back_of_desk(kitchen, seed)
    out = MotionPlanner(kitchen).plan(
        "pick", "tea_box", None, case.world, deadline=time.monotonic() + 60
    )
    end = np.asarray(out.waypoints[-1])
    box = next(o for o in case.world.objects if o.name == "tea_box")
    tcp = out.vkc.frame_pose(end, out.vkc.tcp_frame).translation
    assert np.linalg.norm(tcp - np.asarray(box.pose.position)) < 0.1  # the hand at the box
    assert out.collisions.clearance(end)[0] > -0.005  # the SCO's tolerance


@pytest.mark.full  # 45 s: the oracle searches every placement of 14 grasps in the corner
def test_the_oracle_finds_a_grasp_where_the_planner_does_and_none_in_a_walled_corner(kitchen):
    oracle = GraspabilityOracle(kitchen)
    reachable = oracle(_back_of_desk(kitchen, 4))
    assert reachable.graspable and reachable.clearance >= 0.0
    # the box's long side along the wall in the desk's west back corner, 0.75 m from the west
    # wall: the fingers span only its short side, so the hand comes along the wall or from
    # above, and the forearm is in the wall either way
    corner = oracle(_back_of_desk(kitchen, 11))
    assert not corner.graspable
    assert corner.clearance < -0.05 and "wall" in corner.pair
    assert corner.ik_solves > 1000  # it searched, not gave up
