"""One trajectory tracked in closed loop in-process: the simulator's world stepped at 200 Hz,
perception in between, the MPC's controller at 20 Hz, as the stack runs them in lockstep."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from schemas import Trajectory
from services.mpc.controller import Controller
from services.perception.tracker import Tracker
from services.sim.world import World
from tests.harness.command_delay import CommandDelay

__all__ = ["Tracked", "track"]

SIM_DT = 0.005  # s, the simulator's step


@dataclass
class Tracked:
    """How the tracking ended: reached the goal or not (the controller's reason), the final
    position error (m), every contact the world reported, and the nearest any robot sphere
    came to a pedestrian (m, inf without any); the world's events (a grasp that slipped)."""

    success: bool = False
    reason: str = "did not end"
    position_error: float | None = None
    contacts: list[str] = field(default_factory=list)
    nearest_pedestrian: float = np.inf
    commands: list[np.ndarray] = field(default_factory=list)
    events: list[str] = field(default_factory=list)


def track(
    world: World,
    controller: Controller,
    trajectory: Trajectory,
    limit_s: float = 90.0,
    tracker: Tracker | None = None,
    late: Callable[[int], bool] | None = None,
    command_delay: int = 0,
):
    """Track ``trajectory`` from the world's state until the controller ends the action or
    ``limit_s`` (s of simulated time) pass; the world is left where the robot stopped.
    ``tracker``: perception (its default noise if not given). ``late(k)``: whether tick k's
    solve misses its deadline, so that the tick sends the last plan's replay instead, as the
    realtime node does (the next solve then starts from the command sent). ``command_delay``
    1: pipelined lockstep, each tick's answer drives the period after the next
    (``Controller.tick_ahead``), the first period at rest."""
    tracker, state, out = tracker or Tracker(), None, Tracked()
    controller.start("tracked", trajectory)
    dt = controller.opts.dt
    replay, replayed = None, False
    delay = CommandDelay(command_delay)
    for k in range(int(limit_s / dt)):
        truth = world.ground_truth()
        state = tracker.update(truth) or state
        if late is not None and late(k) and replay is not None:
            tick, replayed = replay.next(), True
        else:
            if replayed:
                controller.commanded(replay.last, replay.carried)
                replayed = False
            tick = delay.tick(controller, state, truth.stamp)
            replay = controller.replay()
        command = delay.applied(tick)
        world.set_command(command[:3], command[3:])
        out.commands.append(command)
        for _ in range(round(dt / SIM_DT)):
            report = world.step(SIM_DT)
            out.contacts += [f"{c.a}|{c.b}" for c in report.contacts]
            out.events += report.events
        if world.pedestrians:
            centres = world.robot.sphere_centers(world.q)[:, :2]
            for ped in world.pedestrians.values():
                gaps = np.linalg.norm(centres - ped.position, axis=1) - world.robot.sphere_radii
                out.nearest_pedestrian = min(out.nearest_pedestrian, float(gaps.min()) - ped.radius)
        if tick.done:
            out.success, out.reason = bool(tick.success), tick.reason or ""
            out.position_error = tick.position_error
            break
    return out
