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
oracle of ``benchmarks.avoidability`` says so: not even a disc the base's spheres always
cover, moving at Table I's pick speed in any direction without an acceleration bound, could
have kept clear of the people as the simulator moves them, furniture and walls in its way
(until they all stand, or 30 s past the plan). A crowd the simulator refuses (a person placed
inside the robot) is set aside too. The bench says how many it set aside, reports the
collisions of the others and of all, and how many of those it counts touched a wall or the
furniture (the simulator's check of the links' own geometry)."""

from __future__ import annotations

import os

import numpy as np

from benchmarks.avoidability import avoidability
from benchmarks.common import Result, percentiles
from schemas import AddPedestrian
from services.core.robot_model import load_robot
from services.core.scene import load_scene
from services.core.table1 import TABLE_I
from services.motion_planner import MotionPlanner, PlanFailure
from services.mpc.controller import Controller
from services.sim.interventions import apply_intervention
from services.sim.world import Refused, World
from tests.harness.action_cases import make_pick_from
from tests.harness.closed_loop import track

ENCOUNTERS = int(os.environ.get("SMMP_BENCH_ENCOUNTERS", "20"))  # 50 in `make bench-full`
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


def run() -> list[Result]:
    robot = load_robot()
    results: list[Result] = []
    counted, set_aside, collided, collided_all, nearest, failed_plans = 0, 0, 0, 0, [], 0
    success, scene_contacts = 0, 0
    for scene_name, motions in MOTIONS.items():
        scene = load_scene(scene_name)
        planner = MotionPlanner(scene, robot)
        controller = Controller(robot, scene)
        for seed in range(ENCOUNTERS // len(MOTIONS)):
            rng = np.random.default_rng(1000 + seed)
            movable, holder, kind = motions[seed % len(motions)]
            case = make_pick_from(scene, movable, holder, kind, seed)
            try:
                plan = planner.plan("pick", movable, None, case.world, rng_seed=seed)
            except PlanFailure:
                failed_plans += 1
                continue
            world = World(scene, check_contacts=True)
            _load(world, case.world)
            positions = np.asarray(plan.trajectory.positions)
            times = np.asarray(plan.trajectory.times)
            try:
                _crowd(world, positions[:, :2], times, rng)
            except Refused:
                set_aside += 1
                continue
            avoidable = avoidability(world, robot, positions[0, :2], until=times[-1] + 30.0)
            out = track(world, controller, plan.trajectory, limit_s=times[-1] + 30.0)
            hits = [c for c in out.contacts if "pedestrian:" in c]
            collided_all += bool(hits)
            if not avoidable.avoidable:
                set_aside += 1
                continue
            counted += 1
            collided += bool(hits)
            # a dodge that drives into a wall or the furniture is no dodge
            scene_contacts += any("pedestrian:" not in c for c in out.contacts)
            success += out.success
            nearest.append(out.nearest_pedestrian)
    p5, p50 = percentiles(nearest or [np.nan], 5, 50)
    print(
        f"    {counted} encounters counted ({set_aside} set aside, {failed_plans} plans failed): "
        f"{collided} with a collision ({collided_all} of all); nearest sphere-to-person "
        f"min {min(nearest or [np.nan]):.3f} / p5 {p5:.3f} / p50 {p50:.3f} m; "
        f"{success} reached their goal; {scene_contacts} touched a wall or the furniture",
        flush=True,
    )
    name = "mpc.encounters"
    results += [
        Result(name, "encounters_counted", float(counted), "1"),
        Result(name, "encounters_set_aside", float(set_aside), "1"),
        Result(name, "plans_failed", float(failed_plans), "1"),
        Result(name, "collisions", float(collided), "1"),
        Result(name, "collisions_including_set_aside", float(collided_all), "1"),
        Result(name, "nearest_distance_min", float(min(nearest or [np.nan])), "m"),
        Result(name, "nearest_distance_p5", p5, "m"),
        Result(name, "nearest_distance_p50", p50, "m"),
        Result(name, "goals_reached", float(success), "1"),
        Result(name, "scene_contacts", float(scene_contacts), "1"),
    ]
    return results


def _load(world: World, truth) -> None:
    """Put ``world`` in the state of the ground truth ``truth`` (robot, objects, joints)."""
    from services.core.se3 import pose_to_se3

    world.set_configuration(np.asarray(truth.robot.base), np.asarray(truth.robot.arm))
    for obj in truth.objects:
        world.poses[obj.name] = pose_to_se3(obj.pose.position, obj.pose.orientation)
        world.joints[obj.name] = dict(obj.joints)
        world._moved(obj.name)
