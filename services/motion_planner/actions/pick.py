"""Pick: the robot alone reaches a grasp of a movable object or of an articulated object's
handle, through a pre-grasp on the approach line."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from services.core.collision import bounding_radius
from services.core.robot_model import RobotModel
from services.core.scene import CollisionShape, Scene
from services.motion_planner.collisions import CollisionModel
from services.motion_planner.failures import PlanFailure
from services.motion_planner.goal_ik import VERTICAL, arm_base
from services.motion_planner.goals import FrameGoal, GoalSet
from services.motion_planner.grasps import (
    APPROACH_DISTANCE,
    SIDE_PITCHES,
    handle_grasps,
    side_grasps,
    top_grasps,
)
from services.motion_planner.hand import hand_of
from services.motion_planner.options import PlannerOptions
from services.motion_planner.problem import PlanJob, PlanProblem
from services.motion_planner.reachability import reachability_of
from services.motion_planner.vkc import build_vkc
from services.motion_planner.world import WorldSnapshot, obstacles

__all__ = ["PRE_GRASP_WAYPOINTS", "pick_problem"]

PRE_GRASP_WAYPOINTS = 4  # waypoints from the pre-grasp to the grasp


def pick_problem(
    scene: Scene,
    robot: RobotModel,
    options: PlannerOptions,
    name: str,
    snap: WorldSnapshot,
) -> PlanProblem:
    """The pick of ``name``: ``max_candidates`` of its grasps, those that leave the hand room
    (at the grasp and the pre-grasp) first, then by how well they face the robot (and, inside a
    container, how squarely they come in through its opening)."""
    if snap.holding is not None:
        raise PlanFailure("invalid_request", f"the gripper already holds {snap.holding}")
    obj = scene.objects[name]
    hand = hand_of(robot)
    if obj.articulated is not None:
        link = obj.articulated.handle
        link_pose = obj.link_pose(link, snap.poses[name], snap.joints[name])
        grasps = handle_grasps()
    elif obj.movable is not None:
        link, link_pose = name, snap.poses[name]
        grasps = side_grasps(pitches=SIDE_PITCHES)
        grasps += top_grasps(obj.movable.half_height, hand.finger_reach)
    else:
        raise PlanFailure("invalid_request", f"{name} is furniture; it cannot be picked")
    vkc = build_vkc(robot)
    shapes = obstacles(scene, snap, {})
    # the gripper keeps its margin from the link it picks too: the grasps leave 2 cm
    # between the fingers and a can, 5 cm around a handle
    collisions = CollisionModel(vkc, shapes, options.collision)
    toward = link_pose.translation[:2] - arm_base(snap.x0)[:2]
    toward /= max(np.linalg.norm(toward), 1e-9)
    into = container_inward(scene, name, link_pose.translation, snap)
    # the hand needs its margin, less what the optimizer itself tolerates
    room = options.collision.gripper_margin - options.sco.collision_tolerance
    # only the shapes near the object can touch the hand at its grasps
    near = [s for s in shapes if _near(s, link_pose.translation, HAND_RANGE)]

    def rank(g: pin.SE3) -> tuple[int, float]:
        tcp = link_pose * g
        pre = tcp * pin.SE3(np.eye(3), np.array([0, 0, -APPROACH_DISTANCE]))
        clear = min(hand.clearance(tcp, near)[0], hand.clearance(pre, near)[0])
        tier = 0 if clear >= room else 1 if clear >= 0.0 else 2
        horizontal = _horizontal(tcp.rotation[:, 2])
        if horizontal is None:  # from above: the robot may stand anywhere around it
            return tier, 0.0
        if into is not None:  # in a cabinet, come in through its opening
            return tier, -float(horizontal @ into) * 10 - float(horizontal @ toward)
        return tier, -float(horizontal @ toward)

    goals, approach = [], []
    for grasp in sorted(grasps, key=rank)[: options.max_candidates]:
        tcp_goal = link_pose * grasp
        pre = tcp_goal * pin.SE3(np.eye(3), np.array([0, 0, -APPROACH_DISTANCE]))
        goals.append(
            GoalSet(
                [FrameGoal(vkc.tcp_frame, tcp_goal)],
                [FrameGoal(vkc.tcp_frame, pre)],
                pre_index=PRE_GRASP_WAYPOINTS,
            )
        )
        approach.append(tcp_goal.rotation[:, 2])  # the base stands behind it (from above: anywhere)
    job = PlanJob("pick", name, link, None, options.pick_speed)
    return PlanProblem(
        job,
        vkc,
        collisions,
        snap.x0,
        goals,
        approach,
        retreat_lift=0.0,
        reach=reachability_of(robot),
    )


HAND_RANGE = 0.6  # m: farther from the grasped point than this, nothing reaches the hand


def _horizontal(axis: np.ndarray) -> np.ndarray | None:
    """The unit horizontal part of ``axis``; None for an axis from above."""
    h = np.asarray(axis[:2], float)
    n = float(np.linalg.norm(h))
    return h / n if n >= VERTICAL else None


def _near(shape: CollisionShape, point: np.ndarray, reach: float) -> bool:
    centre = shape.placement.translation
    return float(np.linalg.norm(centre - point)) < reach + bounding_radius(shape.shape)


def container_inward(
    scene: Scene, name: str, point: np.ndarray, snap: WorldSnapshot
) -> np.ndarray | None:
    """The horizontal direction into the container ``point`` is in (against its opening), if
    any."""
    for other, obj in scene.objects.items():
        if other == name or obj.container is None:
            continue
        local = snap.poses[other].actInv(point)
        if np.all(local >= obj.container.min) and np.all(local <= obj.container.max):
            inward = -(snap.poses[other].rotation @ obj.container.opening)[:2]
            return inward / np.linalg.norm(inward)
    return None
