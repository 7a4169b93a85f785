"""Place of an articulated object: the held door turned to open or closed, its joint the VKC's
last coordinate, the closure keeping the object's root where it stands."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from services.core.robot_model import RobotModel
from services.core.scene import Scene
from services.motion_planner.collisions import CollisionModel
from services.motion_planner.failures import PlanFailure
from services.motion_planner.goals import FrameGoal, GoalSet, JointGoal
from services.motion_planner.options import PlannerOptions
from services.motion_planner.problem import PlanJob, PlanProblem
from services.motion_planner.seed_path import ArcUnreachable, articulated_seed_path
from services.motion_planner.vkc import build_vkc
from services.motion_planner.world import WorldSnapshot, obstacles

__all__ = ["DOOR_TARGETS", "articulated_place_problem"]

# a place target of an articulated object -> the joint value it names
DOOR_TARGETS = {"open": "open", "open_pose": "open", "closed": "closed", "closed_pose": "closed"}


def articulated_place_problem(
    scene: Scene,
    robot: RobotModel,
    options: PlannerOptions,
    name: str,
    target: str | None,
    snap: WorldSnapshot,
) -> PlanProblem:
    """The place of the held articulated ``name`` at ``target`` (``open`` or ``closed``): one
    goal (the joint at its value), seeded by the handle followed along the arc."""
    obj = scene.objects[name]
    spec = obj.articulated
    assert spec is not None
    if snap.holding != f"{name}/{spec.handle}":
        raise PlanFailure(
            "invalid_request",
            f"the gripper holds {snap.holding or 'nothing'}, not {name}'s handle",
        )
    if target not in DOOR_TARGETS:
        raise PlanFailure(
            "invalid_request", f"place {name} needs 'open' or 'closed', not {target!r}"
        )
    value = spec.open if DOOR_TARGETS[target] == "open" else spec.closed
    handle = obj.link_pose(spec.handle, snap.poses[name], snap.joints[name])
    grasp = robot.tcp_pose(snap.x0).actInv(handle)
    riders = _riders(scene, name, snap)
    vkc = build_vkc(robot, obj, grasp, snap.poses[name], [(scene.objects[r], p) for r, p in riders])
    # the moving links of the object ride on the chain, and what stands in a drawer; its body
    # stays an obstacle
    door_links = {f.name for f in obj.model.frames if f.parentJoint != 0}
    skip: dict[str, set[str] | None] = {name: door_links, **{r: None for r, _ in riders}}
    collisions = CollisionModel(vkc, obstacles(scene, snap, skip), options.collision)
    x0 = np.append(snap.x0, snap.joints[name][spec.joint])
    closure = FrameGoal(vkc.object_frame, vkc.closure_target)
    goal = GoalSet([JointGoal(vkc.nq - 1, value)], [], closure=closure)
    try:
        seed = articulated_seed_path(vkc, x0, value, options.seed_path)
    except ArcUnreachable as err:
        raise PlanFailure(
            "infeasible", f"the arm cannot follow {name}'s handle to {err.value:.2f} rad"
        ) from err
    job = PlanJob("place", name, spec.handle, DOOR_TARGETS[target], options.place_speed)
    return PlanProblem(
        job, vkc, collisions, x0, [goal], [np.zeros(3)], retreat_lift=None, seed_path=seed
    )


def _riders(scene: Scene, name: str, snap: WorldSnapshot) -> list[tuple[str, pin.SE3]]:
    """The movables standing in ``name``'s container if it moves with the joint (a drawer's
    box), each with its pose in the moving link's frame."""
    obj = scene.objects[name]
    container = obj.container
    if container is None or container.link is None:
        return []
    pose, joints = snap.poses[name], snap.joints[name]
    door_pose = obj.link_pose(obj.moving_body, pose, joints)
    out = []
    for other in scene.movables:
        if snap.holding is not None and snap.holding.split("/", 1)[0] == other:
            continue
        if obj.contains(snap.poses[other].translation, pose, joints):
            out.append((other, door_pose.actInv(snap.poses[other])))
    return out
