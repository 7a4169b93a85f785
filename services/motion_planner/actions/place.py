"""Place of a rigid object: the carried object upright at a free spot on a support or in a
container, through a pre-place above it."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from services.core.robot_model import RobotModel
from services.core.scene import Scene
from services.motion_planner.collisions import CollisionModel
from services.motion_planner.failures import PlanFailure
from services.motion_planner.goal_ik import arm_base
from services.motion_planner.goals import FrameGoal, GoalSet
from services.motion_planner.options import PlannerOptions
from services.motion_planner.placements import placement_candidates
from services.motion_planner.problem import PlanJob, PlanProblem
from services.motion_planner.vkc import build_vkc
from services.motion_planner.world import WorldSnapshot, obstacles

__all__ = ["PRE_PLACE_HEIGHT", "RETREAT_LIFT", "place_problem"]

PRE_PLACE_HEIGHT = 0.06  # m above the spot the object passes through
PRE_PLACE_WAYPOINTS = 4  # waypoints from the pre-place to the place
RETREAT_LIFT = 0.04  # m the carried object rises while the gripper backs off the support


def place_problem(
    scene: Scene,
    robot: RobotModel,
    options: PlannerOptions,
    name: str,
    target: str | None,
    snap: WorldSnapshot,
) -> PlanProblem:
    """The place of the carried ``name`` on or in ``target``: free spots nearest the robot
    first, ``max_candidates`` of them; the object rides on the VKC with the grasp it has now."""
    obj = scene.objects[name]
    if snap.holding != f"{name}/{name}":
        raise PlanFailure(
            "invalid_request", f"the gripper holds {snap.holding or 'nothing'}, not {name}"
        )
    if target is None or target not in scene.objects:
        raise PlanFailure("unknown_object", f"unknown place target {target!r}")
    dest = scene.objects[target]
    if dest.support is None and dest.container is None:
        raise PlanFailure("invalid_request", f"{target} is neither a support nor a container")
    if obj.movable is None:
        raise PlanFailure("invalid_request", f"{name} is not a movable object")
    grasp = robot.tcp_pose(snap.x0).actInv(snap.poses[name])
    vkc = build_vkc(robot, obj, grasp)
    collisions = CollisionModel(vkc, obstacles(scene, snap, {name: None}), options.collision)
    base = arm_base(snap.x0)
    occupied = [snap.poses[o].translation for o in scene.movables if o != name]
    spots = placement_candidates(
        dest, snap.poses[target], obj.movable.half_height, obj.movable.radius, base, occupied
    )
    if not spots:
        raise PlanFailure("infeasible", f"no free placement on {target}")
    goals = []
    for spot in spots[: options.max_candidates]:
        above = pin.SE3(spot.rotation, spot.translation + np.array([0, 0, PRE_PLACE_HEIGHT]))
        goals.append(
            GoalSet(
                [FrameGoal(vkc.object_frame, spot, "upright")],
                [FrameGoal(vkc.object_frame, above, "upright")],
                pre_index=PRE_PLACE_WAYPOINTS,
            )
        )
    # the base faces the spot from where the arm stands now
    approach = [g.final[0].target.translation - base for g in goals]  # type: ignore[union-attr]
    job = PlanJob("place", name, name, target, options.place_speed)
    return PlanProblem(job, vkc, collisions, snap.x0, goals, approach, retreat_lift=RETREAT_LIFT)
