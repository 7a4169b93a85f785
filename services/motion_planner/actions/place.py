"""Place of a rigid object: the carried object upright at a free spot on a support or in a
container, through a pre-place above it (and, in a container that opens at a side, in front
of its opening)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from services.core.robot_model import RobotModel
from services.core.scene import Scene
from services.motion_planner.actions.pick import container_inward
from services.motion_planner.collisions import CollisionModel
from services.motion_planner.failures import PlanFailure
from services.motion_planner.goal_ik import arm_base
from services.motion_planner.goals import FrameGoal, GoalSet
from services.motion_planner.grasps import APPROACH_DISTANCE
from services.motion_planner.options import PlannerOptions
from services.motion_planner.placements import Occupant, placement_candidates
from services.motion_planner.problem import PlanJob, PlanProblem
from services.motion_planner.reachability import reachability_of
from services.motion_planner.vkc import build_vkc
from services.motion_planner.world import WorldSnapshot, obstacles

__all__ = ["PRE_PLACE_BACKOFF", "PRE_PLACE_HEIGHT", "RETREAT_LIFT", "place_problem"]

PRE_PLACE_HEIGHT = 0.06  # m above the spot the object passes through
# m the pre-place stands back out of a container that opens at a side, as a pick's pre-grasp
# stands back from the object: straight above the spot it was inside the container already,
# and the transit swept the object through the container's side on its way in
PRE_PLACE_BACKOFF = APPROACH_DISTANCE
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
    occupied = [
        Occupant(snap.poses[o].translation, scene.objects[o].movable.radius)
        for o in scene.movables
        if o != name
    ]
    spots = placement_candidates(
        dest,
        snap.poses[target],
        snap.joints.get(target, {}),
        obj.movable.half_height,
        obj.movable.radius,
        base,
        occupied,
    )
    if not spots:
        raise PlanFailure("infeasible", f"no free placement on {target}")
    goals, approach = [], []
    for spot in spots[: options.max_candidates]:
        # the base faces the spot from where the arm stands now; a spot inside a container
        # (not on its top) from the side it opens on, as a pick from there comes
        inward = container_inward(scene, name, spot.translation, snap)
        toward = np.array([*inward, 0.0]) if inward is not None else spot.translation - base
        turned = _facing(spot, grasp, toward)
        lift = np.array([0.0, 0.0, PRE_PLACE_HEIGHT])
        if inward is not None:  # in through the side it opens on
            lift[:2] -= PRE_PLACE_BACKOFF * np.asarray(inward)
        above = pin.SE3(turned.rotation, turned.translation + lift)
        goals.append(
            GoalSet(
                [FrameGoal(vkc.object_frame, turned, "upright")],
                [FrameGoal(vkc.object_frame, above, "upright")],
                pre_index=PRE_PLACE_WAYPOINTS,
            )
        )
        approach.append(np.asarray(toward, float))
    job = PlanJob("place", name, name, target, options.place_speed)
    return PlanProblem(
        job,
        vkc,
        collisions,
        snap.x0,
        goals,
        approach,
        retreat_lift=RETREAT_LIFT,
        reach=reachability_of(robot),
    )


def _facing(spot: pin.SE3, grasp: pin.SE3, toward: np.ndarray) -> pin.SE3:
    """``spot`` turned about the vertical so that the hand, holding the object by ``grasp``
    (the object in the TCP frame), comes in along ``toward`` (world, m). The goal leaves the
    yaw free, but IK converges from near it only: the error's translation is a screw, coupled
    to the yaw error (a spot turned half round from the hand's side failed every IK)."""
    axis = grasp.inverse().rotation[:, 2]  # the TCP's approach in the object frame
    if np.hypot(axis[0], axis[1]) < 0.3 or np.hypot(toward[0], toward[1]) < 1e-6:
        return spot  # from above: any yaw will do
    yaw = np.arctan2(toward[1], toward[0]) - np.arctan2(axis[1], axis[0])
    return pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, yaw), spot.translation.copy())
