"""The sim as a process over loopback Zenoh: lockstep determinism, realtime, queries."""

from __future__ import annotations

import time

import pytest

from schemas import (
    AddPedestrian,
    AttachRequest,
    ClockTick,
    GroundTruth,
    Health,
    InterventionCommand,
    MoveObject,
)
from services import topics
from tests.conftest import wait_for

STEPS = 1500


def _run_lockstep(client, spawn) -> dict[int, str]:
    truths: dict[int, str] = {}
    client.subscribe(
        topics.GROUND_TRUTH,
        lambda t: truths.__setitem__(t.step, t.model_dump_json()),
    )
    sim = spawn("services.sim", "--clock", "lockstep")
    wait_for(lambda: client.alive("sim"), 30, "the sim")
    reply = client.query(
        topics.INTERVENE,
        InterventionCommand(
            intervention=AddPedestrian(
                kind="add_pedestrian", id="p1", position=[3.0, 1.0], velocity=[-0.2, -0.1]
            )
        ),
    )
    assert reply.accepted, reply.reason
    time.sleep(0.5)
    assert max(truths) == 0, "lockstep without a controller must not advance"
    ticker = spawn("tests.nodes.ticker")
    wait_for(lambda: truths and max(truths) >= STEPS, 120, f"{STEPS} lockstep steps")
    ticker.terminate()
    ticker.wait(10)
    sim.terminate()
    sim.wait(10)
    return {k: v for k, v in truths.items() if k <= STEPS}


@pytest.mark.service
def test_lockstep_is_deterministic(router, client, spawn):
    first = _run_lockstep(client, spawn)
    second = _run_lockstep(client, spawn)
    assert sorted(first) == list(range(STEPS + 1))
    assert first == second
    start, end = (
        GroundTruth.model_validate_json(first[0]),
        GroundTruth.model_validate_json(first[STEPS]),
    )
    assert start.robot.base != end.robot.base, "the robot must have moved"
    assert end.pedestrians[0].position != start.pedestrians[0].position


@pytest.mark.service
def test_a_clock_hold_stops_the_lockstep_world_at_a_control_tick_until_released(
    router, client, spawn
):
    """What a motion planner does while it plans: the world waits, at a control tick."""
    ticks: list[ClockTick] = []
    client.subscribe(topics.CLOCK, ticks.append)
    spawn("services.sim", "--clock", "lockstep")
    wait_for(lambda: client.alive("sim"), 30, "the sim")
    spawn("tests.nodes.ticker")
    wait_for(lambda: ticks and ticks[-1].step >= 100, 60, "100 lockstep steps")
    hold = client.token(topics.clock_hold("test-planner"))

    def standing() -> ClockTick | None:
        last = ticks[-1]
        time.sleep(0.3)
        return last if ticks[-1].step == last.step else None

    held = wait_for(standing, 10, "the world to stop for the hold")
    assert held.step % 10 == 0 and held.control, "a hold stops the world at a control tick"
    time.sleep(0.5)
    assert ticks[-1].step == held.step, "the world moved during the hold"
    hold.undeclare()
    wait_for(lambda: ticks[-1].step >= held.step + 100, 30, "the world to go on")


@pytest.mark.service
@pytest.mark.parametrize("delay", [1, 0])
def test_pipelined_lockstep_steps_the_next_period_while_the_controller_solves(
    router, client, spawn, delay
):
    """A controller that answers a tick only once the world has stepped 5 steps past it (as a
    solve that overlaps the world's next period): pipelined, the world goes on without a tick
    waiting out its timeout; with ``--command-delay 0`` every tick waits for it instead."""
    health: dict[str, Health] = {}
    client.subscribe(topics.health("sim"), lambda h: health.__setitem__(h.service, h))
    ticks: list[ClockTick] = []
    client.subscribe(topics.CLOCK, ticks.append)
    spawn(
        "services.sim",
        "--clock",
        "lockstep",
        "--command-delay",
        str(delay),
        "--lockstep-timeout",
        "0.2",
    )
    wait_for(lambda: client.alive("sim"), 30, "the sim")
    spawn("tests.nodes.ticker", "--after", "5")
    wait_for(lambda: ticks and ticks[-1].step >= 300, 60, "300 lockstep steps")
    assert {t.command_delay for t in ticks[-100:]} == {delay}
    wait_for(lambda: "sim" in health and health["sim"].detail.get("steps", 0) >= 300, 30, "health")
    timeouts = health["sim"].detail["tick_timeouts"]
    if delay:
        assert timeouts == 0, health["sim"].detail
    else:
        assert timeouts >= 10, health["sim"].detail


@pytest.mark.service
def test_realtime_steps_on_the_wall_clock_and_answers_queries(router, client, spawn):
    ticks: list[ClockTick] = []
    client.subscribe(topics.CLOCK, ticks.append)
    spawn("services.sim", "--clock", "realtime")
    wait_for(lambda: len(ticks) > 10, 30, "clock ticks")
    t0, s0 = time.monotonic(), ticks[-1].stamp
    time.sleep(2.0)
    rate = (ticks[-1].stamp - s0) / (time.monotonic() - t0)
    assert 0.8 < rate < 1.2, f"sim time ran at {rate:.2f}x the wall clock"
    reply = client.query(topics.ATTACH, AttachRequest(op="attach", object="tea_can"))
    assert not reply.ok and "from tea_can/tea_can" in reply.reason
    reply = client.query(
        topics.INTERVENE,
        InterventionCommand(
            intervention=MoveObject(kind="move_object", object="sofa", position=[0, 0, 0])
        ),
    )
    assert not reply.accepted and "unknown object 'sofa'" in reply.reason


def _realtime_sim(client, spawn, *args: str) -> list[GroundTruth]:
    """A realtime simulator started with ``args``; its ground truth as it arrives (the list
    grows)."""
    truths: list[GroundTruth] = []
    client.subscribe(topics.GROUND_TRUTH, truths.append)
    spawn("services.sim", "--clock", "realtime", *args)
    wait_for(lambda: truths, 30, "ground truth")
    return truths


@pytest.fixture
def realtime_truths(client, spawn) -> list[GroundTruth]:
    """A realtime simulator's ground truth, as it arrives (the list grows)."""
    return _realtime_sim(client, spawn)


@pytest.mark.service
def test_a_non_finite_command_on_the_bus_is_dropped_and_the_world_stays_valid(
    client, realtime_truths
):
    truths = realtime_truths
    command = client.key(topics.MPC_COMMAND.key)
    encoding = "application/json;smmp.control.VelocityCommand/1"
    for arm in ("[NaN, 0, 0, 0, 0, 0]", "[Infinity, 0, 0, 0, 0, 0]", "[1e308, 0, 0, 0, 0, 0]"):
        body = f'{{"tick": 0, "stamp": 0.0, "base": [0.1, 0, 0], "arm": {arm}}}'
        client.session.put(command, body.encode(), encoding=encoding)
        time.sleep(0.3)  # one at a time: each would be applied for at least a step
    seen = len(truths)
    # the world keeps publishing valid (finite) ground truth: the commands were not applied
    wait_for(lambda: len(truths) > seen + 20, 10, "valid ground truth after the bad commands")
    latest = truths[-1].robot
    assert all(abs(v) < 10 for v in [*latest.base, *latest.arm])


@pytest.mark.service
def test_only_the_current_epochs_controller_moves_the_robot(client, realtime_truths):
    """A controller still answering the world from before a simulator restart is ignored."""
    from schemas import VelocityCommand

    truths = realtime_truths
    start = truths[-1].robot.base[0]
    publisher = client.publisher(topics.MPC_COMMAND)

    def drive(epoch: int) -> None:
        for _ in range(10):
            now = truths[-1].stamp
            publisher.put(
                VelocityCommand(tick=0, epoch=epoch, stamp=now, base=[0.5, 0, 0], arm=[0] * 6)
            )
            time.sleep(0.05)

    drive(epoch=1)  # the world is in epoch 0
    assert truths[-1].robot.base[0] == pytest.approx(start, abs=1e-9)
    drive(epoch=0)
    assert truths[-1].robot.base[0] > start + 0.05


@pytest.mark.service
def test_a_command_answering_an_old_state_is_dropped(client, spawn):
    """Realtime, a command computed from a state older than the max age (0.3 s) is not
    applied: a controller seconds behind the world drove the arm into the cabinet it reached
    for. A command answering the present moves the robot."""
    from schemas import VelocityCommand

    # no command timeout to speak of: only the brake itself can stop the robot below, however
    # late this process (on a loaded machine) sees the ground truth that shows it
    truths = _realtime_sim(client, spawn, "--command-timeout", "60")
    publisher = client.publisher(topics.MPC_COMMAND)

    def drive(age: float) -> None:
        for _ in range(10):
            stamp = max(0.0, truths[-1].stamp - age)
            publisher.put(VelocityCommand(tick=0, stamp=stamp, base=[0.5, 0, 0], arm=[0] * 6))
            time.sleep(0.05)

    wait_for(lambda: truths[-1].stamp > 2.0, 30, "two simulated seconds")
    start = truths[-1].robot.base[0]
    drive(age=1.0)
    assert truths[-1].robot.base[0] == pytest.approx(start, abs=1e-9)
    drive(age=0.0)
    moving = truths[-1].robot.base[0]
    assert moving > start + 0.05
    # the controller's own braking is applied however old the state it answers
    stamp = max(0.0, truths[-1].stamp - 1.0)
    for _ in range(15):
        stop = VelocityCommand(tick=0, stamp=stamp, base=[0, 0, 0], arm=[0] * 6, mode="brake")
        publisher.put(stop)
        time.sleep(0.01)
    wait_for(lambda: abs(truths[-1].robot.base_velocity[0]) < 1e-6, 10, "the brake applied")
