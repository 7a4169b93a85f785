"""The two scenarios of Fig. 5 in the closet scene, run in closed loop in-process (the sim's
world stepped at 200 Hz, the controller at 20 Hz, perception in between).

``plain`` tracking replays the reference's velocities with a proportional correction and no
avoidance: what the robot would do without the MPC.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from schemas import AddPedestrian, Trajectory
from services.core.scene import Wall, load_scene
from services.motion_planner import MotionPlanner
from services.mpc.controller import Controller
from services.mpc.options import MpcOptions
from services.mpc.references import Reference
from services.perception.tracker import Tracker
from services.sim.interventions import apply_intervention
from services.sim.world import World
from tests.harness.command_delay import CommandDelay

__all__ = ["CROWD", "CROWD_OF_EIGHT", "FIG5", "Run", "plain_command", "run_scenario", "setup"]

SIM_DT = 0.005
# Fig. 5a's pedestrian and five more around the robot's way to the closet (m, m/s)
CROWD = [
    ((-0.8, 4.2), (0.1, 0.35)),
    ((0.3, 7.4), (0.0, -0.3)),
    ((1.0, 3.2), (-0.05, 0.3)),
    ((-2.4, 4.0), (0.0, 0.0)),
    ((2.6, 4.4), (-0.2, 0.05)),
    ((-0.3, 7.2), (0.1, 0.0)),
]
# the crowd and two more, walking across the robot's way from ahead of it: the eight people
# issue 14's MPC figure asks for
CROWD_OF_EIGHT = [*CROWD, ((0.8, 5.0), (-0.2, 0.15)), ((2.2, 6.0), (-0.3, 0.0))]
# pedestrian start and velocity (m, m/s). Fig. 5a's are the paper's; Fig. 5b keeps the paper's
# velocity, its start is placed where it crosses this scene's door-opening motion (README).
FIG5 = {
    "pick": ((-0.8, 4.2), (0.1, 0.35)),
    "place": ((2.4, 4.0), (-0.2, 0.1)),
}


@dataclass
class Run:
    name: str
    times: list[float] = field(default_factory=list)
    states: list[np.ndarray] = field(default_factory=list)
    commands: list[np.ndarray] = field(default_factory=list)
    sphere_distances: list[np.ndarray] = field(default_factory=list)  # per sphere to the ped
    solve_ms: list[float] = field(default_factory=list)
    iterations: list[int] = field(default_factory=list)
    costs: list[float] = field(default_factory=list)
    fallbacks: int = 0
    success: bool = False
    reason: str = ""
    position_error: float | None = None
    contacts: list[str] = field(default_factory=list)

    @property
    def min_distance(self) -> float:
        return float(np.min(self.sphere_distances)) if self.sphere_distances else np.inf


def setup(action: str, walls: tuple[Wall, ...] = ()) -> tuple[World, Trajectory]:
    """The world at the start of the scenario and the motion planner's reference for it;
    ``walls``: more walls than the closet's own (a partition, say)."""
    scene = load_scene("closet")
    if walls:
        scene = dataclasses.replace(scene, walls=[*scene.walls, *walls])
    world = World(scene)
    planner = MotionPlanner(scene)
    pick = planner.plan("pick", "closet", None, world.ground_truth()).trajectory
    if action == "pick":
        return world, pick
    final = np.asarray(pick.positions[-1])
    world.set_configuration(final[:3], final[3:9])
    world.attach("closet", "handle", tolerance=0.01)
    place = planner.plan("place", "closet", "open", world.ground_truth()).trajectory
    return world, place


def plain_command(ref: Reference, t: float, z: np.ndarray, limit: float) -> np.ndarray:
    """Reference velocity plus a proportional pull to the reference, in the base frame."""
    x_ref = ref.at(t)[0, :9]
    v = ref.velocity_at(t)[:9] + 1.5 * (x_ref - z)
    c, s = np.cos(z[2]), np.sin(z[2])
    vx, vy = c * v[0] + s * v[1], -s * v[0] + c * v[1]
    cmd = np.concatenate([[vx, vy, v[2]], v[3:9]])
    return np.clip(cmd, -np.array([limit, limit] + [0.5] * 7), np.array([limit, limit] + [0.5] * 7))


def run_scenario(
    action: str,
    controller: Controller | None,
    mode: str = "mpc",
    limit_s: float = 60.0,
    options: MpcOptions | None = None,
    crowd: list[tuple[tuple[float, float], tuple[float, float]]] | None = None,
    walls: tuple[Wall, ...] = (),
    command_delay: int = 0,
) -> Run:
    """The scenario in closed loop; ``crowd``: the pedestrians' starts and velocities (m, m/s),
    Fig. 5's one by default, ``[]`` for none. ``Run.sphere_distances``: per sphere, to the
    nearest of them. ``walls``: more walls (the controller must know the same scene).
    ``command_delay`` 1: pipelined lockstep, as in the stack (each answer drives the period
    after the next; ``Controller.tick_ahead``)."""
    world, trajectory = setup(action, walls)
    for k, ((px, py), (vx, vy)) in enumerate([FIG5[action]] if crowd is None else crowd):
        apply_intervention(
            world,
            AddPedestrian(kind="add_pedestrian", id=f"p{k}", position=[px, py], velocity=[vx, vy]),
        )
    tracker = Tracker()
    ref = Reference(trajectory)
    run = Run(f"{action}-{mode}")
    opts = options or MpcOptions()
    if controller is not None:
        controller.start("scenario", trajectory)
    ticks = int(limit_s / opts.dt)
    per_tick = round(opts.dt / SIM_DT)
    state, delay = None, CommandDelay(command_delay)
    for k in range(ticks):
        t = k * opts.dt
        truth = world.ground_truth()
        state = tracker.update(truth) or state
        z = np.concatenate([world.base, world.arm])
        if mode == "plain":
            cmd = plain_command(ref, t, z, trajectory.base_speed_limit)
            done = t > ref.duration + 3.0
        else:
            assert controller is not None
            out = delay.tick(controller, state, truth.stamp)
            cmd = delay.applied(out)
            if out.solve is not None:
                run.solve_ms.append(out.solve.solve_time * 1e3)
                run.iterations.append(out.solve.iterations)
                run.costs.append(out.solve.cost)
            run.fallbacks += int(out.fallback)
            done = out.done
            if done:
                run.success, run.reason = out.success, out.reason or ""
                run.position_error = out.position_error
        world.set_command(cmd[:3], cmd[3:])
        run.times.append(t)
        run.states.append(z)
        run.commands.append(cmd)
        for _ in range(per_tick):
            report = world.step(SIM_DT)
            run.contacts += [f"{c.a}|{c.b}" for c in report.contacts]
        centres = world.robot.sphere_centers(world.q)
        if world.pedestrians:
            run.sphere_distances.append(
                np.min(
                    [
                        np.linalg.norm(centres[:, :2] - ped.position, axis=1)
                        - world.robot.sphere_radii
                        - ped.radius
                        for ped in world.pedestrians.values()
                    ],
                    axis=0,
                )
            )
        if done:
            break
    return run
