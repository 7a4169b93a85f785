"""Human interventions (Fig. 6) applied to the world, or refused with the reason."""

from __future__ import annotations

import numpy as np

from schemas import AddPedestrian, MoveObject, RemovePedestrian, SetJoint
from schemas.interventions import Intervention
from schemas.limits import MAX_PEDESTRIANS
from services.core.collision import pair_distance
from services.core.se3 import pose_to_se3
from services.sim.attachments import settle_height
from services.sim.pedestrians import Pedestrian
from services.sim.world import Refused, World

__all__ = ["apply_intervention", "first_overlap"]

PENETRATION_TOLERANCE = 0.005  # m


def first_overlap(world: World, name: str) -> str | None:
    """Describe the deepest overlap of ``name``'s shapes with anything else, if any."""
    obj = world.scene.objects[name]
    mine = obj.shapes(world.poses[name], world.joints[name])
    worst: tuple[float, str] | None = None
    others = world.shapes(exclude=name)
    gdata = world.robot.update_geometry(world.q)
    robot_shapes = [
        (f"robot/{world.robot.model.frames[g.parentFrame].name}", g.geometry, gdata.oMg[i])
        for i, g in enumerate(world.robot.geom.geometryObjects)
    ]
    candidates = [(f"{s.owner}/{s.link}", s.shape, s.placement) for s in others] + robot_shapes
    for shape in mine:
        for label, other, placement in candidates:
            res = pair_distance(shape.shape, shape.placement, other, placement)
            if res.distance < -PENETRATION_TOLERANCE and (worst is None or res.distance < worst[0]):
                worst = (res.distance, label)
    if worst is None:
        return None
    return f"{name} would be inside {worst[1]} ({-worst[0]:.3f} m deep)"


def _inside_the_room(world: World, what: str, point: list[float]) -> None:
    """Refuse a floor position (x, y in m) outside the scene's bounds: nothing of the household
    is there, and the planners' grids and the walls' barriers only cover the room."""
    lo, hi = world.scene.bounds_min[:2], world.scene.bounds_max[:2]
    xy = np.asarray(point[:2], float)
    if np.any(xy < lo) or np.any(xy > hi):
        raise Refused(
            f"{what} at ({xy[0]:.2f}, {xy[1]:.2f}) is outside the room "
            f"[{lo[0]:.2f}, {hi[0]:.2f}] x [{lo[1]:.2f}, {hi[1]:.2f}] m"
        )


def _move_object(world: World, cmd: MoveObject) -> str:
    obj = world.object(cmd.object)
    _inside_the_room(world, cmd.object, cmd.position)
    if world.attachment is not None and world.attachment.object == cmd.object:
        raise Refused(f"the robot holds {cmd.object}; it cannot be moved now")
    if obj.movable is None:
        raise Refused(f"{cmd.object} is furniture; only movable objects can be moved")
    old = world.poses[cmd.object]
    orientation = cmd.orientation or [0.0, 0.0, 0.0, 1.0]
    pose = pose_to_se3(cmd.position, orientation)
    for settle in (False, True):
        if settle:  # where the person let go, it falls onto the surface below
            bottom = pose.translation[2] - obj.movable.half_height
            surface = settle_height(
                world.scene, world.poses, world.joints, cmd.object, pose.translation[:2], bottom
            )
            pose.translation[2] = max(pose.translation[2], surface + obj.movable.half_height)
            if bottom - surface > 0.002:
                pose.translation[2] = surface + obj.movable.half_height
        world.poses[cmd.object] = pose
        world._moved(cmd.object)
        overlap = first_overlap(world, cmd.object)
        if overlap is not None:
            world.poses[cmd.object] = old
            world._moved(cmd.object)
            raise Refused(overlap)
    p = pose.translation
    return f"moved {cmd.object} to ({p[0]:.3f}, {p[1]:.3f}, {p[2]:.3f})"


def _set_joint(world: World, cmd: SetJoint) -> str:
    obj = world.object(cmd.object)
    if obj.articulated is None:
        raise Refused(f"{cmd.object} has no articulated joint")
    joint = cmd.joint or obj.articulated.joint
    if joint not in world.joints[cmd.object]:
        raise Refused(
            f"{cmd.object} has no joint {joint!r}; it has {sorted(world.joints[cmd.object])}"
        )
    if world.attachment is not None and world.attachment.object == cmd.object:
        raise Refused(f"the robot holds {cmd.object}'s handle; its door cannot be moved now")
    lo, hi = obj.joint_limits(joint)
    if not lo - 1e-9 <= cmd.value <= hi + 1e-9:
        raise Refused(f"{cmd.object}.{joint} = {cmd.value} is outside its limits [{lo}, {hi}]")
    old = world.joints[cmd.object][joint]
    world.set_joint(cmd.object, joint, cmd.value)
    overlap = first_overlap(world, cmd.object)
    if overlap is not None:
        world.set_joint(cmd.object, joint, old)
        raise Refused(overlap)
    unit = "m" if obj.articulated.prismatic and joint == obj.articulated.joint else "rad"
    return f"set {cmd.object}.{joint} to {cmd.value:.3f} {unit}"


def _add_pedestrian(world: World, cmd: AddPedestrian) -> str:
    if cmd.id in world.pedestrians:
        raise Refused(f"pedestrian {cmd.id!r} already exists")
    _inside_the_room(world, f"pedestrian {cmd.id!r}", cmd.position)
    for i, waypoint in enumerate(cmd.waypoints):
        _inside_the_room(world, f"pedestrian {cmd.id!r}'s waypoint {i}", waypoint)
    ped = Pedestrian(
        cmd.id,
        np.array(cmd.position, float),
        np.array(cmd.velocity, float),
        waypoints=[np.array(w, float) for w in cmd.waypoints],
        speed=cmd.speed,
    )
    if cmd.id not in world.pedestrians and len(world.pedestrians) >= MAX_PEDESTRIANS:
        raise Refused(f"{MAX_PEDESTRIANS} pedestrians are in the room already")
    centers = world.robot.sphere_centers(world.q)
    gaps = np.linalg.norm(centers[:, :2] - ped.position, axis=1) - world.robot.sphere_radii
    if np.any(gaps < ped.radius):
        raise Refused(f"pedestrian {cmd.id!r} at {cmd.position} would stand inside the robot")
    world.pedestrians[cmd.id] = ped
    return f"added pedestrian {cmd.id} at {cmd.position} moving {cmd.velocity}"


def _remove_pedestrian(world: World, cmd: RemovePedestrian) -> str:
    if world.pedestrians.pop(cmd.id, None) is None:
        raise Refused(f"unknown pedestrian {cmd.id!r}; known: {sorted(world.pedestrians)}")
    return f"removed pedestrian {cmd.id}"


def apply_intervention(world: World, intervention: Intervention) -> str:
    """Apply it and say what happened, or raise :class:`Refused` with the reason."""
    if isinstance(intervention, MoveObject):
        return _move_object(world, intervention)
    if isinstance(intervention, SetJoint):
        return _set_joint(world, intervention)
    if isinstance(intervention, AddPedestrian):
        return _add_pedestrian(world, intervention)
    if isinstance(intervention, RemovePedestrian):
        return _remove_pedestrian(world, intervention)
    raise Refused(f"unknown intervention {type(intervention).__name__}")
