"""What the gripper holds: a rigid object follows it; a door held at its handle turns about its
hinge, a drawer slides along its rail, as far as the joint allows; a released object settles on
the surface below it."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from services.core.scene import Scene, SceneObject

__all__ = ["Attachment", "joint_value_for", "settle_height"]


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


def joint_value_for(
    obj: SceneObject, pose: pin.SE3, joint: str, handle: str, target: np.ndarray, current: float
) -> tuple[float, bool]:
    """The value of ``joint`` that brings ``handle`` closest to the world point ``target``, the
    object's root at ``pose``.

    A door's handle moves on a circle about the hinge axis, so the answer is the angle of the
    target about the axis minus the handle's own, unwrapped near ``current``; a drawer's handle
    slides along the joint's axis, so it is the target's offset along the axis from where the
    handle is at 0. Clamped to the joint's limits. Returns (value, clamped).
    """
    model = obj.model
    jid = model.getJointId(joint)
    if model.parents[jid] != 0:
        raise ValueError(f"{obj.name}.{joint}: doors and drawers must hang from the root")
    hinge = pose * model.jointPlacements[jid]
    h = model.frames[model.getFrameId(handle)].placement.translation
    p = hinge.actInv(np.asarray(target, dtype=float))
    axis, prismatic = obj.joint_axis(joint)
    if prismatic:
        value = float(axis @ (p - h))
    else:
        u = np.cross(axis, [1.0, 0, 0]) if abs(axis[0]) < 0.9 else np.cross(axis, [0, 1.0, 0])
        u /= np.linalg.norm(u)
        v = np.cross(axis, u)
        angle = np.arctan2(p @ v, p @ u) - np.arctan2(h @ v, h @ u)
        value = current + (angle - current + np.pi) % (2 * np.pi) - np.pi
    lo, hi = obj.joint_limits(joint)
    clipped = float(np.clip(value, lo, hi))
    return clipped, clipped != value


def settle_height(
    scene: Scene,
    poses: dict[str, pin.SE3],
    joints: dict[str, dict[str, float]],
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
        surfaces: list[float] = []  # world heights
        if obj.support is not None:
            local = pose.actInv(np.array([xy[0], xy[1], pose.translation[2]]))
            if np.all(local[:2] >= obj.support.min) and np.all(local[:2] <= obj.support.max):
                surfaces.append(pose.translation[2] + obj.support.height)
        if obj.container is not None:
            frame = obj.container_frame(pose, joints.get(other, {}))
            local = frame.actInv(np.array([xy[0], xy[1], frame.translation[2]]))
            c = obj.container
            if np.all(local[:2] >= c.min[:2]) and np.all(local[:2] <= c.max[:2]):
                surfaces.append(frame.translation[2] + float(c.min[2]))
                surfaces.extend(
                    frame.translation[2] + shelf.height
                    for shelf in c.surfaces
                    if np.all(local[:2] >= shelf.min) and np.all(local[:2] <= shelf.max)
                )
        for world in surfaces:
            if best < world <= bottom + slack:
                best = world
    return best
