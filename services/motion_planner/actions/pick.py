"""Pick: the robot alone reaches a grasp of a movable object or of an articulated object's
handle, through a pre-grasp on the approach line."""

from __future__ import annotations

from collections.abc import Callable

import coal
import numpy as np
import pinocchio as pin

from services.core.collision import bounding_radius
from services.core.grasp_kinds import fits_opening
from services.core.robot_model import RobotModel
from services.core.scene import CollisionShape, Scene, SceneObject
from services.motion_planner.collisions import CollisionModel
from services.motion_planner.failures import PlanFailure
from services.motion_planner.goal_ik import VERTICAL, arm_base
from services.motion_planner.goals import FrameGoal, GoalSet
from services.motion_planner.grasps import (
    APPROACH_DISTANCE,
    SIDE_PITCHES,
    box_grasps,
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

__all__ = [
    "PRE_GRASP_WAYPOINTS",
    "bar_axis",
    "container_inward",
    "pick_problem",
    "place_suitability",
]

PRE_GRASP_WAYPOINTS = 4  # waypoints from the pre-grasp to the grasp


def pick_problem(
    scene: Scene,
    robot: RobotModel,
    options: PlannerOptions,
    name: str,
    snap: WorldSnapshot,
    then_target: str | None = None,
) -> PlanProblem:
    """The pick of ``name``: ``max_candidates`` of its grasps, those whose hand is in collision
    at the grasp or the pre-grasp last, those that suit its next place at ``then_target`` (if
    given) first, then those that leave the hand room (at the grasp and the pre-grasp), then
    by how well they face the robot (and, inside a container, how squarely
    they come in through its opening)."""
    if snap.holding is not None:
        raise PlanFailure("invalid_request", f"the gripper already holds {snap.holding}")
    obj = scene.objects[name]
    hand = hand_of(robot)
    if obj.articulated is not None:
        link = obj.articulated.handle
        link_pose = obj.link_pose(link, snap.poses[name], snap.joints[name])
        grasps = handle_grasps(bar_axis(obj, link))
    elif obj.movable is not None and obj.movable.half_box is not None:
        link, link_pose = name, snap.poses[name]
        width = hand.finger_gap - 2 * options.collision.gripper_margin
        grasps = box_grasps(obj.movable.half_box, hand.finger_reach, width, SIDE_PITCHES)
        if not grasps:
            raise PlanFailure(
                "infeasible", f"{name} is wider than the gripper opens on every pair of faces"
            )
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
    hand_clearance = hand.against(
        [s for s in shapes if _near(s, link_pose.translation, HAND_RANGE)]
    )

    suits = place_suitability(scene, then_target)

    def rank(g: pin.SE3) -> tuple[bool, int, int, float]:
        tcp = link_pose * g
        pre = tcp * pin.SE3(np.eye(3), np.array([0, 0, -APPROACH_DISTANCE]))
        # the tiers ask only whether the hand clears ``room``: nearer pairs decide
        clear = min(hand_clearance.clearance(tcp, room)[0], hand_clearance.clearance(pre, room)[0])
        tier = 0 if clear >= room else 1 if clear >= 0.0 else 2
        # a hand in collision at its grasp comes last even if it suits the next place: a can
        # in a drawer is taken from above (and regrasped on a support) for a cabinet
        last = tier == 2
        unsuited = 0 if suits(tcp.rotation[:, 2]) else 1
        horizontal = _horizontal(tcp.rotation[:, 2])
        if horizontal is None:  # from above: the robot may stand anywhere around it
            return last, unsuited, tier, 0.0
        if into is not None:  # in a cabinet, come in through its opening
            facing = -float(horizontal @ into) * 10 - float(horizontal @ toward)
            return last, unsuited, tier, facing
        return last, unsuited, tier, -float(horizontal @ toward)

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
        # a handle's grasp at the IK's own turns: with the goals at the turns nearest the
        # start, the seeds reached other grasp postures (Fig. 5a's, the studio's cabinet), and
        # from those Alg. 1's base OCP jumped for a tick while leading the door (0.13 m/s
        # sideways), the follower's arm with it (2026-12-22; README, Known limitations)
        nearest_turns=obj.articulated is None,
    )


HAND_RANGE = 0.6  # m: farther from the grasped point than this, nothing reaches the hand


def place_suitability(scene: Scene, target: str | None) -> Callable[[np.ndarray], bool]:
    """Whether a grasp's approach (world unit vector, the TCP's z) suits placing the object in
    or on ``target``: into a container open at the top (a drawer, a bin) the hand comes from
    above, or steeply; into one open at a side, from that side (not from above, which the shelf
    over it blocks); on a support or anywhere else, any grasp."""
    dest = scene.objects.get(target) if target else None
    if dest is None or dest.container is None or dest.support is not None:
        return lambda approach: True
    opening = dest.container.opening
    return lambda approach: fits_opening(approach, opening)


def bar_axis(obj: SceneObject, link: str) -> np.ndarray:
    """The long axis of ``link``'s first collision shape (a box or a cylinder), in the link's
    frame: the bar the fingers close across."""
    frame = obj.model.getFrameId(link)
    shape = next((g for g in obj.geom.geometryObjects if g.parentFrame == frame), None)
    if shape is None:
        raise PlanFailure("invalid_request", f"{obj.name}/{link} has no collision shape to grasp")
    in_link = obj.model.frames[frame].placement.inverse() * shape.placement
    geometry = shape.geometry
    if isinstance(geometry, coal.Box):
        local = np.eye(3)[int(np.argmax(geometry.halfSide))]
    else:  # a cylinder or a capsule: its axis
        local = np.array([0.0, 0.0, 1.0])
    return in_link.rotation @ local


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
    any; None also for a container open at the top (a drawer: come from above or any side)."""
    for other, obj in scene.objects.items():
        if other == name or obj.container is None:
            continue
        joints = snap.joints.get(other, {})
        if obj.contains(point, snap.poses[other], joints):
            frame = obj.container_frame(snap.poses[other], joints)
            inward = -(frame.rotation @ obj.container.opening)[:2]
            norm = float(np.linalg.norm(inward))
            return inward / norm if norm > 0.5 else None
    return None
