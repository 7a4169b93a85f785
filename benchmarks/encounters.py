"""Pedestrian encounters: seeded random crowds of 1-6 people whose paths cross the robot's
planned motion, the MPC and the simulator in closed loop in-process (``tests.harness.
closed_loop``), in the household and in the kitchen. Reports collisions (a robot sphere inside
a person's cylinder, as the simulator's contact check finds it) and the nearest any robot
sphere came to a person.

Each person walks straight at 0.3-0.7 m/s through the point where the planned base will be at
a random time of the plan (from when a robot at Table I's place speed could have stepped
aside, to 90 % of its duration), from a start that puts them there at that time, and on for
3 m (the path kept inside the room). People do not avoid the robot.

An encounter is **set aside** as one no robot within Table I's limits could avoid when the
oracle of ``benchmarks.avoidability`` says so: not even the base alone (its own spheres
against the people, its own box against the walls and the furniture), translating at Table
I's pick speed in any direction and turning at its angular speed, without an acceleration
bound, could have kept clear of the people as the simulator moves them (until they all
stand, or 30 s past the plan). A crowd the simulator refuses (a person placed inside the
robot) is set aside too. The bench says how many it set aside, reports the collisions with
people of the others and of all, how many of those it counts touched a wall or the furniture
(the simulator's check of the links' own geometry), and how many touched either: a dodge
that drives into a wall is no dodge. The encounters run ``SMMP_BENCH_WORKERS`` at a time
(2), each in a worker process of its own."""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np

from benchmarks.avoidability import avoidability
from benchmarks.common import WORKERS, Result, fan_out, percentiles
from schemas import AddPedestrian
from services.core.robot_model import load_robot
from services.core.scene import Scene, load_scene
from services.core.table1 import TABLE_I
from services.motion_planner import MotionPlanner, PlanFailure
from services.mpc.controller import Controller
from services.mpc.options import MpcOptions
from services.sim.interventions import apply_intervention
from services.sim.world import Refused, World
from tests.harness.action_cases import make_pick_from
from tests.harness.closed_loop import track

ENCOUNTERS = int(os.environ.get("SMMP_BENCH_ENCOUNTERS", "20"))  # 50 in `make bench-full`
# each command a period late, as the stack's pipelined lockstep applies it (the sim's
# --command-delay); 20 encounters at 0 and 1, 2026-12-21: 2 and 2 with a person, min -0.318
# and -0.317 m, p50 0.216 and 0.211 m
COMMAND_DELAY = 1
PERSON_RADIUS = 0.25  # m, the simulator's default
FOOTPRINT_RADIUS = float(np.hypot(0.48, 0.395))  # m, half the base's diagonal (0.96 x 0.79 m)
# the motions the people cross: (scene, movable, holder, spot class)
MOTIONS = {
    "household": [("tea_can", "tea_table", "edge"), ("tea_can", "desk", "centre")],
    "kitchen": [("coffee_can", "shelf", "shelf"), ("tea_box", "desk", "corner")],
}


def _crowd(world: World, base_path: np.ndarray, times: np.ndarray, rng: np.random.Generator):
    """1-6 people crossing the planned base path, added to ``world``; returns them as (id,
    start, crossing, end, speed)."""
    reach = FOOTPRINT_RADIUS + PERSON_RADIUS + 0.1
    v, a = TABLE_I.linear_place, 2.5
    # late enough that a robot could step aside before the person arrives
    escape = reach / v + v / a + 0.3
    lo, hi = world.scene.bounds_min + 0.3, world.scene.bounds_max - 0.3
    people = []
    for k in range(int(rng.integers(1, 7))):
        for _ in range(50):
            speed = rng.uniform(0.3, 0.7)
            earliest = max(0.2 * times[-1], escape + reach / speed)
            if earliest >= 0.9 * times[-1]:
                continue
            tc = rng.uniform(earliest, 0.9 * times[-1])
            crossing = base_path[np.searchsorted(times, tc)]
            heading = rng.uniform(-np.pi, np.pi)
            velocity = speed * np.array([np.cos(heading), np.sin(heading)])
            start = crossing - velocity * tc
            end = crossing + velocity / speed * 3.0
            if np.all(start >= lo) and np.all(start <= hi):
                break
        else:
            continue
        end = np.clip(end, lo, hi)
        people.append((f"p{k}", start, crossing, end, speed))
    for pid, start, crossing, end, speed in people:
        apply_intervention(
            world,
            AddPedestrian(
                kind="add_pedestrian",
                id=pid,
                position=start.tolist(),
                waypoints=[crossing.tolist(), end.tolist()],
                speed=float(speed),
            ),
        )
    return people


@dataclass(frozen=True)
class Encounter:
    """One encounter's outcome: ``plan_failed``, ``refused`` (the simulator refused the
    crowd), or run: with a pedestrian collision or not, avoidable by the oracle or not, a
    contact with a wall or the furniture, the goal reached, the nearest sphere-to-person
    distance (m)."""

    outcome: str  # "plan_failed", "refused" or "run"
    collided: bool = False
    avoidable: bool = False
    scene_contact: bool = False
    success: bool = False
    nearest: float = float("nan")


_MODELS: dict[str, tuple[Scene, MotionPlanner]] = {}  # per worker process


def run_encounter(scene_name: str, seed: int, options: MpcOptions | None = None) -> Encounter:
    """The ``seed``-th encounter of ``scene_name``: the pick planned, the crowd put on its
    path, the closed loop run by a controller of its own (one carried over from the last
    encounter the worker ran starts from that one's solution, and the outcome then depended
    on which worker ran what: one encounter came out 1 mm clear or 7 mm deep)."""
    if scene_name not in _MODELS:
        scene = load_scene(scene_name)
        _MODELS[scene_name] = (scene, MotionPlanner(scene, load_robot()))
    scene, planner = _MODELS[scene_name]
    controller = Controller(planner.robot, scene, options)
    motions = MOTIONS[scene_name]
    rng = np.random.default_rng(1000 + seed)
    movable, holder, kind = motions[seed % len(motions)]
    case = make_pick_from(scene, movable, holder, kind, seed)
    try:
        plan = planner.plan("pick", movable, None, case.world, rng_seed=seed)
    except PlanFailure:
        return Encounter("plan_failed")
    world = World(scene, check_contacts=True)
    _load(world, case.world)
    positions = np.asarray(plan.trajectory.positions)
    times = np.asarray(plan.trajectory.times)
    try:
        _crowd(world, positions[:, :2], times, rng)
    except Refused:
        return Encounter("refused")
    avoidable = avoidability(world, controller.robot, positions[0, :3], until=times[-1] + 30.0)
    out = track(
        world, controller, plan.trajectory, limit_s=times[-1] + 30.0, command_delay=COMMAND_DELAY
    )
    return Encounter(
        "run",
        collided=any("pedestrian:" in c for c in out.contacts),
        avoidable=avoidable.avoidable,
        # a dodge that drives into a wall or the furniture is no dodge
        scene_contact=any("pedestrian:" not in c for c in out.contacts),
        success=out.success,
        nearest=out.nearest_pedestrian,
    )


def run() -> list[Result]:
    jobs = [(name, seed) for name in MOTIONS for seed in range(ENCOUNTERS // len(MOTIONS))]
    outcomes = list(fan_out([(run_encounter, job) for job in jobs]))
    ran = [o for o in outcomes if o.outcome == "run"]
    counted = [o for o in ran if o.avoidable]
    set_aside = sum(o.outcome == "refused" for o in outcomes) + len(ran) - len(counted)
    failed_plans = sum(o.outcome == "plan_failed" for o in outcomes)
    collided = sum(o.collided for o in counted)
    collided_all = sum(o.collided for o in ran)
    scene_contacts = sum(o.scene_contact for o in counted)
    touched = sum(o.collided or o.scene_contact for o in counted)
    success = sum(o.success for o in counted)
    nearest = [o.nearest for o in counted]
    p5, p50 = percentiles(nearest or [np.nan], 5, 50)
    print(
        f"    {len(counted)} encounters counted ({set_aside} set aside, {failed_plans} plans "
        f"failed): {collided} with a collision ({collided_all} of all); nearest "
        f"sphere-to-person min {min(nearest or [np.nan]):.3f} / p5 {p5:.3f} / p50 {p50:.3f} m; "
        f"{success} reached their goal; {scene_contacts} touched a wall or the furniture, "
        f"{touched} a person or either; {WORKERS} at a time",
        flush=True,
    )
    name = "mpc.encounters"
    return [
        Result(name, "encounters_counted", float(len(counted)), "1"),
        Result(name, "encounters_set_aside", float(set_aside), "1"),
        Result(name, "plans_failed", float(failed_plans), "1"),
        Result(name, "collisions", float(collided), "1"),
        Result(name, "collisions_including_set_aside", float(collided_all), "1"),
        Result(name, "nearest_distance_min", float(min(nearest or [np.nan])), "m"),
        Result(name, "nearest_distance_p5", p5, "m"),
        Result(name, "nearest_distance_p50", p50, "m"),
        Result(name, "goals_reached", float(success), "1"),
        Result(name, "scene_contacts", float(scene_contacts), "1"),
        Result(name, "collisions_with_people_or_scene", float(touched), "1"),
        Result(name, "encounters_at_a_time", float(WORKERS), "1"),
    ]


def _load(world: World, truth) -> None:
    """Put ``world`` in the state of the ground truth ``truth`` (robot, objects, joints)."""
    from services.core.se3 import pose_to_se3

    world.set_configuration(np.asarray(truth.robot.base), np.asarray(truth.robot.arm))
    for obj in truth.objects:
        world.poses[obj.name] = pose_to_se3(obj.pose.position, obj.pose.orientation)
        world.joints[obj.name] = dict(obj.joints)
        world._moved(obj.name)
