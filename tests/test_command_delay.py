"""Pipelined lockstep (``ClockTick.command_delay`` 1): each answer drives the period after the
next. The controller solves from the state the last command leaves the robot in
(``services.mpc.delay``); the node answers every tick from that tick's own state, in order,
while the world runs a period ahead; Fig. 5's scenarios and Alg. 1's door hold with the delay."""

from __future__ import annotations

import numpy as np
import pytest

from schemas import (
    ClockTick,
    RobotState,
    TrackedObject,
    TrackedPedestrian,
    TrackedState,
)
from services.core.robot_model import load_robot
from services.core.scene import load_scene
from services.mpc.controller import Controller, TickOutput
from services.mpc.delay import predict_tracked
from services.mpc.node import MpcNode
from tests.harness.fig5 import run_scenario
from tests.samples import POSE
from tests.test_mpc import _limits_hold, grasped_for_opening

LOWER, UPPER = np.full(6, -3.0), np.full(6, 3.0)


def _state(stamp: float, door: float, base=(1.0, 2.0, np.pi / 2), step: int = 10) -> TrackedState:
    return TrackedState(
        stamp=stamp,
        step=step,
        robot=RobotState(base=list(base), arm=[0.0, -1.0, 1.0, 0.0, 2.95, 0.0]),
        objects=[
            TrackedObject(name="cabinet", pose=POSE, joints={"door": door}, last_seen=stamp),
            TrackedObject(name="can", pose=POSE, last_seen=stamp),
        ],
        pedestrians=[
            TrackedPedestrian(id="a", position=[0.0, 0.0], velocity=[1.0, -0.5], last_seen=stamp),
            TrackedPedestrian(
                id="b", position=[5.0, 5.0], velocity=[1.0, 1.0], last_seen=0.0, stale=True
            ),
        ],
    )


def test_the_prediction_moves_robot_people_and_joints_as_the_ocps_model_does():
    before, now = _state(0.05, door=0.30), _state(0.10, door=0.32)
    u = np.array([0.2, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 2.0, 0.0])
    ahead = predict_tracked(now, u, 0.05, LOWER, UPPER, before)
    assert ahead.stamp == pytest.approx(0.15)
    # the base's x axis points along world y at theta = pi / 2 (Eq. 1, base-frame twist)
    np.testing.assert_allclose(ahead.robot.base, [1.0, 2.01, np.pi / 2], atol=1e-12)
    np.testing.assert_allclose(ahead.robot.arm[0], 0.025)
    assert ahead.robot.arm[4] == 3.0, "kept within the joint's limit"
    np.testing.assert_allclose(ahead.pedestrians[0].position, [0.05, -0.025])
    assert ahead.pedestrians[1].position == [5.0, 5.0], "a stale person is left where seen"
    joints = {o.name: o.joints for o in ahead.objects}
    assert joints["cabinet"]["door"] == pytest.approx(0.34), "on at its measured rate"
    assert joints["can"] == {}
    assert now.robot.base == [1.0, 2.0, np.pi / 2] and now.stamp == 0.10, "not modified"
    alone = predict_tracked(now, u, 0.05, LOWER, UPPER)
    assert {o.name: o.joints for o in alone.objects}["cabinet"]["door"] == 0.32
    stale = predict_tracked(now.model_copy(update={"robot_stale": True}), u, 0.05, LOWER, UPPER)
    assert stale.robot.base == now.robot.base


class _Recording:
    """A controller that records which state each pipelined tick was solved from."""

    def __init__(self) -> None:
        self.solved: list[tuple[float, int]] = []

    def tick_ahead(self, state: TrackedState, now: float) -> TickOutput:
        self.solved.append((now, state.step))
        return TickOutput(np.zeros(3), np.zeros(6), "hold")


def _node() -> tuple[MpcNode, _Recording, list[int]]:
    node = MpcNode()
    controller = _Recording()
    node.controller = controller
    node.controller.opts = type("Opts", (), {"dt": 0.05})()
    node.detail.update(missed_deadlines=0)
    answered: list[int] = []
    node._publish = lambda step, *args: answered.append(step)
    node.call_soon = lambda handler, *args: handler(*args)
    return node, controller, answered


def _tracked(step: int, epoch: int = 0) -> TrackedState:
    return _state(step * 0.005, door=0.0, step=step).model_copy(update={"epoch": epoch})


def _tick(step: int, epoch: int = 0) -> ClockTick:
    return ClockTick(
        step=step,
        epoch=epoch,
        stamp=step * 0.005,
        dt=0.005,
        lockstep=True,
        control=True,
        command_delay=1,
    )


def test_the_node_answers_each_pipelined_tick_from_its_own_state_in_order():
    """The world ran a period ahead: tick 20 is published before tick 10's state has come
    through perception. Both are answered, in order, each from its own step's state (the
    newest state would make a run depend on how late a solve started); a tick shown again
    is answered once; a tick of the simulator's run before a restart is dropped."""
    node, controller, answered = _node()
    node.on_clock(_tick(10))
    node.on_clock(_tick(20))
    node.on_clock(_tick(20))
    assert answered == []
    for step in range(10, 25):
        node.on_tracked(_tracked(step))
    assert answered == [10, 20]
    assert [s for _, s in controller.solved] == [10, 20]
    assert controller.solved[0][0] == pytest.approx(0.05)
    node.on_clock(_tick(30))
    node.on_tracked(_tracked(5, epoch=1))  # the simulator restarted from a checkpoint
    node.on_clock(_tick(10, epoch=1))
    node.on_tracked(_tracked(10, epoch=1))
    assert answered == [10, 20, 10]
    assert not node.pending_ticks


@pytest.fixture(scope="module")
def controller():
    return Controller(load_robot(), load_scene("closet"))


@pytest.mark.slow
@pytest.mark.parametrize("action", ["pick", "place"])
def test_fig5_with_the_pipelines_delay_avoids_the_person_and_touches_nothing(controller, action):
    """Fig. 5a's pick and 5b's door (Alg. 1) with each command a period late, as in the
    stack. Without the door's joint predicted on at its rate the forearm touched the door
    61 steps in a row (the dampers saw it a period behind the arm)."""
    controller.cancel()
    controller.last_command = np.zeros(9)
    run = run_scenario(action, controller, "mpc", limit_s=60, command_delay=1)
    assert run.success, run.reason
    assert run.min_distance > 0, f"a sphere came within {run.min_distance:.3f} m"
    assert not run.contacts, sorted(set(run.contacts))
    assert run.position_error < 0.01
    _limits_hold(run, 0.8 if action == "pick" else 0.5)


@pytest.mark.slow
@pytest.mark.parametrize(
    ("scene_name", "name"), [("studio", "cabinet"), ("kitchen", "drawer_unit")]
)
def test_other_households_doors_and_drawers_open_with_the_delay(scene_name, name):
    """The delay on articulated objects it was not built on: the studio's cabinet (facing
    north) and the kitchen's drawer (prismatic, its joint predicted on at its measured rate
    too), grasped where the planner's pick ends: opened, nothing touched, the grip kept."""
    from tests.harness.closed_loop import track

    scene, world, place = grasped_for_opening(scene_name, name)
    controller = Controller(load_robot(scene.robot.urdf, scene.robot.spheres), scene)
    out = track(world, controller, place, limit_s=60.0, command_delay=1)
    assert out.success, out.reason
    assert not out.contacts, sorted(set(out.contacts))
    assert not [e for e in out.events if "slipped" in e], out.events
    spec = scene.objects[name].articulated
    assert world.joints[name][spec.joint] > spec.open_above
