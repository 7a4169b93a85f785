"""Alg. 1 keeps the robot off the door it leads: the arm's links by velocity dampers in the
follower, the base by the furniture barrier that moves with the plan's own clearance."""

from __future__ import annotations

import collections

import coal
import numpy as np
import pinocchio as pin
import pytest

from services.core.collision import coal_distance, to_coal
from services.core.robot_model import load_robot
from services.core.scene import CollisionShape, load_scene
from services.mpc.arm_clearance import GUARDED_LINKS, ArmDampers, MovingShape
from services.mpc.controller import Controller
from services.mpc.follower import follow_arm
from services.mpc.options import MpcOptions
from services.sim.world import World
from tests.harness.fig5 import run_scenario

DT = 0.05
ARM = np.array([0.0, -1.2, 1.6, -0.4, 1.57, 0.0])
BASE = np.array([1.0, 2.0, 0.3])


def _forearm_distance(robot, q: np.ndarray, box: coal.Box, placement: pin.SE3) -> float:
    robot.update_geometry(q)
    return min(
        coal_distance(g.geometry, to_coal(robot.geom_data.oMg[i]), box, to_coal(placement)).distance
        for i, g in enumerate(robot.geom.geometryObjects)
        if robot.model.frames[g.parentFrame].name in GUARDED_LINKS
    )


def test_a_damper_holds_the_forearm_off_a_board_that_swings_at_it():
    """A board 3 cm from the arm, closing at 0.1 m/s; the TCP asked to stay where it is.
    Without the dampers the arm stays and the gap closes by the board's 5 mm a period; with
    them it closes by at most half of what is left above the 1 cm safety gap."""
    robot = load_robot()
    q = np.concatenate([BASE, ARM])
    robot.update_geometry(q)
    forearm = next(
        i
        for i, g in enumerate(robot.geom.geometryObjects)
        if robot.model.frames[g.parentFrame].name == "forearm_link"
    )
    centre = robot.geom_data.oMg[forearm].translation
    board = coal.Box(0.03, 0.9, 1.9)
    away = np.array([np.cos(BASE[2] + 1.2), np.sin(BASE[2] + 1.2), 0.0])
    placement = pin.SE3(pin.rpy.rpyToMatrix(0, 0, BASE[2] + 1.2), centre + 0.3 * away)
    # slide the board along ``away`` until it stands 3 cm off the arm
    gap = _forearm_distance(robot, q, board, placement)
    placement.translation -= (gap - 0.03) * away
    gap = _forearm_distance(robot, q, board, placement)
    assert gap == pytest.approx(0.03, abs=2e-3)
    later = pin.SE3(placement.rotation, placement.translation - 0.005 * away)  # 0.1 m/s at it
    shape = CollisionShape("cabinet", "door", "door", board, placement)
    limits = np.full(6, 0.5)

    def next_gap(obstacles) -> float:
        follow = follow_arm(robot, BASE, BASE, q, q, ARM, limits, DT, obstacles=obstacles)
        q_next = np.concatenate([BASE, ARM + follow.rate * DT])
        return _forearm_distance(robot, q_next, board, later)

    settings = ArmDampers()
    assert next_gap(None) < gap - 0.004
    held = next_gap([MovingShape(shape, later)])
    assert held >= gap - settings.xi * (gap - settings.safety) - 1e-3


def _fig5b_door_contacts(opts: MpcOptions) -> dict[tuple[str, str], float]:
    """Fig. 5b with its pedestrian through the MPC in-process: the deepest penetration (m)
    per contact pair the simulator reported; the door opened and the pedestrian stayed
    clear."""
    depth: dict[tuple[str, str], float] = collections.defaultdict(float)
    original = World.step

    def step(self, dt):
        report = original(self, dt)
        for c in report.contacts:
            depth[(c.a, c.b)] = max(depth[(c.a, c.b)], -c.distance)
        return report

    World.step = step
    try:
        run = run_scenario("place", Controller(load_robot(), load_scene("closet"), opts), "mpc")
    finally:
        World.step = original
    assert run.success, run.reason
    assert run.min_distance > 0, f"a sphere came within {run.min_distance:.3f} m"
    return dict(depth)


@pytest.mark.slow
def test_fig5b_the_robot_dodges_the_pedestrian_without_touching_the_door():
    """Fig. 5b with its pedestrian and the default options: the base leaves its plan to let
    the pedestrian by. The furniture barrier was faded out wherever the plan ran within
    0.12 m of a piece, which is the whole of a door's place: the base went 8.5 cm into the
    closet's door; the barrier that moves with the plan's own clearance keeps it off. The
    follower's arm did not know the door: the forearm went 10 cm and the upper arm 12 cm
    into it; the arm's dampers (on by default since 2026-12-21) keep it off. Nothing of the
    robot touches the door."""
    depth = _fig5b_door_contacts(MpcOptions())
    assert not depth, {pair: round(d, 3) for pair, d in depth.items()}


@pytest.mark.slow
def test_fig5b_without_the_arm_dampers_the_forearm_goes_into_the_door():
    """The dampers are what keeps the arm off: without them the base still stays off the
    door, and the arm does not (the defect the dampers mend, kept visible)."""
    depth = _fig5b_door_contacts(MpcOptions(arm_dampers=False))
    base = {pair: round(d, 3) for pair, d in depth.items() if any("base" in n for n in pair)}
    assert not base, base
    arm = {pair: d for pair, d in depth.items() if not any("base" in n for n in pair)}
    assert max(arm.values(), default=0.0) > 0.02, arm
