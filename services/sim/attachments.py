"""What the gripper holds: a rigid object follows it; a door held at its handle turns about its
hinge as far as its joint allows; a released object settles on the surface below it."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from services.core.scene import Scene, SceneObject

__all__ = ["Attachment", "door_angle_for", "settle_height"]


@dataclass
class Attachment:
    """``offset`` is the link's pose in the TCP frame, frozen when the grasp closed."""

    object: str
    link: str
    offset: pin.SE3
    articulated: bool

    @property
    def label(self) -> str:
        return f"{self.object}/{self.link}"


def door_angle_for(
    obj: SceneObject, joint: str, handle: str, target: np.ndarray, current: float
) -> tuple[float, bool]:
    """The joint value that brings ``handle`` closest to the world point ``target``.

    The handle moves on a circle about the hinge axis, so the answer is the angle of the
    target about the axis minus the handle's own; it is unwrapped near ``current`` and clamped
    to the joint's limits. Returns (value, clamped).
    """
    model = obj.model
    jid = model.getJointId(joint)
    if model.parents[jid] != 0:
        raise ValueError(f"{obj.name}.{joint}: doors must hang from the object's root")
    hinge = obj.pose * model.jointPlacements[jid]
    h = model.frames[model.getFrameId(handle)].placement.translation
    p = hinge.actInv(np.asarray(target, dtype=float))
    axis = obj.hinge_axis(joint)
    u = np.cross(axis, [1.0, 0, 0]) if abs(axis[0]) < 0.9 else np.cross(axis, [0, 1.0, 0])
    u /= np.linalg.norm(u)
    v = np.cross(axis, u)
    angle = np.arctan2(p @ v, p @ u) - np.arctan2(h @ v, h @ u)
    angle = current + (angle - current + np.pi) % (2 * np.pi) - np.pi
    lo, hi = obj.joint_limits(joint)
    clipped = float(np.clip(angle, lo, hi))
    return clipped, clipped != angle


def settle_height(
    scene: Scene,
    poses: dict[str, pin.SE3],
    name: str,
    xy: np.ndarray,
    bottom: float,
    slack: float = 0.03,
) -> float:
    """Height of the highest surface under ``xy`` at or below ``bottom + slack`` (floor: 0)."""
    best = 0.0
    for other, obj in scene.objects.items():
        if other == name:
            continue
        pose = poses[other]
        local = pose.actInv(np.array([xy[0], xy[1], pose.translation[2]]))
        surfaces: list[float] = []
        if (
            obj.support is not None
            and np.all(local[:2] >= obj.support.min)
            and np.all(local[:2] <= obj.support.max)
        ):
            surfaces.append(obj.support.height)
        if (
            obj.container is not None
            and np.all(local[:2] >= obj.container.min[:2])
            and np.all(local[:2] <= obj.container.max[:2])
        ):
            surfaces.append(float(obj.container.min[2]))
            surfaces.extend(
                shelf.height
                for shelf in obj.container.surfaces
                if np.all(local[:2] >= shelf.min) and np.all(local[:2] <= shelf.max)
            )
        for height in surfaces:
            world = pose.translation[2] + height
            if best < world <= bottom + slack:
                best = world
    return best
