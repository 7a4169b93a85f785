"""Pick: the robot alone reaches a grasp of a movable object or of an articulated object's
handle, through a pre-grasp on the approach line."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from services.core.robot_model import RobotModel
from services.core.scene import Scene
from services.motion_planner.collisions import CollisionModel
from services.motion_planner.failures import PlanFailure
from services.motion_planner.goal_ik import arm_base
from services.motion_planner.goals import FrameGoal, GoalSet
from services.motion_planner.grasps import APPROACH_DISTANCE, handle_grasps, side_grasps
from services.motion_planner.options import PlannerOptions
from services.motion_planner.problem import PlanJob, PlanProblem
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
    """The pick of ``name``: its grasps ranked by how well they face the robot (and, inside a
    container, how squarely they come in through its opening), ``max_candidates`` of them."""
    if snap.holding is not None:
        raise PlanFailure("invalid_request", f"the gripper already holds {snap.holding}")
    obj = scene.objects[name]
    if obj.articulated is not None:
        link = obj.articulated.handle
        link_pose = obj.link_pose(link, snap.poses[name], snap.joints[name])
        grasps = handle_grasps()
    elif obj.movable is not None:
        link, link_pose, grasps = name, snap.poses[name], side_grasps()
    else:
        raise PlanFailure("invalid_request", f"{name} is furniture; it cannot be picked")
    vkc = build_vkc(robot)
    # the gripper keeps its margin from the link it picks too: the grasps leave 2 cm
    # between the fingers and a can, 5 cm around a handle
    collisions = CollisionModel(vkc, obstacles(scene, snap, {}), options.collision)
    toward = link_pose.translation[:2] - arm_base(snap.x0)[:2]
    toward /= max(np.linalg.norm(toward), 1e-9)
    into = container_inward(scene, name, link_pose.translation, snap)

    def score(g: pin.SE3) -> float:
        approach = (link_pose * g).rotation[:2, 2]
        if into is not None:  # in a cabinet, come in through its opening
            return -float(approach @ into) * 10 - float(approach @ toward)
        return -float(approach @ toward)

    goals = []
    for grasp in sorted(grasps, key=score)[: options.max_candidates]:
        tcp_goal = link_pose * grasp
        pre = tcp_goal * pin.SE3(np.eye(3), np.array([0, 0, -APPROACH_DISTANCE]))
        goals.append(
            GoalSet(
                [FrameGoal(vkc.tcp_frame, tcp_goal)],
                [FrameGoal(vkc.tcp_frame, pre)],
                pre_index=PRE_GRASP_WAYPOINTS,
            )
        )
    # the base faces the grasp along its approach axis
    approach = [g.final[0].target.rotation[:, 2] for g in goals]  # type: ignore[union-attr]
    job = PlanJob("pick", name, link, None, options.pick_speed)
    return PlanProblem(job, vkc, collisions, snap.x0, goals, approach, retreat_lift=0.0)


def container_inward(
    scene: Scene, name: str, point: np.ndarray, snap: WorldSnapshot
) -> np.ndarray | None:
    """The horizontal direction into the container ``point`` is in (its -x), if any."""
    for other, obj in scene.objects.items():
        if other == name or obj.container is None:
            continue
        local = snap.poses[other].actInv(point)
        if np.all(local >= obj.container.min) and np.all(local <= obj.container.max):
            inward = -snap.poses[other].rotation[:2, 0]
            return inward / np.linalg.norm(inward)
    return None
