"""The tracked world as the planner sees it: the robot's state, the objects' poses and joints,
and the scene's shapes placed there as obstacles."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from schemas import GroundTruth
from services.core.scene import CollisionShape, Scene
from services.core.se3 import pose_to_se3
from services.motion_planner.failures import PlanFailure

__all__ = ["WorldSnapshot", "obstacles"]


@dataclass(frozen=True)
class WorldSnapshot:
    """The robot's state ``x0`` (its 9 coordinates), each object's world pose and joint values
    (m, rad), and what the gripper holds (``object/link``, or None)."""

    x0: np.ndarray
    poses: dict[str, pin.SE3]
    joints: dict[str, dict[str, float]]
    holding: str | None

    @classmethod
    def of(cls, world: GroundTruth) -> WorldSnapshot:
        """The snapshot of a world message."""
        poses = {o.name: pose_to_se3(o.pose.position, o.pose.orientation) for o in world.objects}
        joints = {o.name: dict(o.joints) for o in world.objects}
        x0 = np.concatenate([world.robot.base, world.robot.arm])
        return cls(x0, poses, joints, world.robot.holding)


def obstacles(
    scene: Scene, snap: WorldSnapshot, skip: dict[str, set[str] | None]
) -> list[CollisionShape]:
    """The scene's static shapes and every object's shapes where ``snap`` has it; ``skip`` maps
    an object to the links to leave out (None: the whole object, e.g. the one carried)."""
    out = scene.static_shapes()
    for name, obj in scene.objects.items():
        if name not in snap.poses:
            raise PlanFailure("invalid_request", f"the world snapshot lacks {name!r}")
        links = skip.get(name, set())
        if links is None:
            continue
        out += [s for s in obj.shapes(snap.poses[name], snap.joints[name]) if s.link not in links]
    return out
