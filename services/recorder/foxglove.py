"""The run as Foxglove's well-known messages, built with the SDK's own types (``foxglove.messages``,
serialized by the SDK with the official schemas).

The frame tree: ``world`` is the fixed frame; ``robot/<link>`` for each body of the robot,
``<object>/<link>`` for each link of each object, ``pedestrian/<id>`` for each person. The
geometry (:func:`scene_geometry`) is sent once per entity, expressed in and locked to its
link's frame; only the transforms (:func:`frame_transforms`) move at the recording rate. The
plan's base path, the MPC's predicted base path and events (as ``foxglove.Log``) come on their
own channels.

Timestamps are integer nanoseconds of simulation time (:func:`nanoseconds`): a stamp summed
step by step such as 12.999999999999 s rounds to (13 s, 0 ns), never to (12 s, 1e9 ns).
"""

from __future__ import annotations

import coal
import numpy as np
import pinocchio as pin
from foxglove import messages as fm

from schemas import Event, GroundTruth, MpcPrediction, Trajectory
from services.core.robot_model import RobotModel
from services.core.scene import Scene
from services.core.se3 import pose_to_se3, quat_xyzw

__all__ = [
    "WORLD",
    "event_log",
    "frame_transforms",
    "nanoseconds",
    "path_update",
    "pedestrian_frame",
    "pedestrians_gone",
    "prediction_update",
    "robot_frame",
    "scene_geometry",
    "timestamp",
]

WORLD = "world"
NS = 1_000_000_000
FURNITURE = fm.Color(r=0.6, g=0.45, b=0.3, a=0.9)
MOVABLE = fm.Color(r=0.2, g=0.6, b=0.3, a=1.0)
WALL = fm.Color(r=0.9, g=0.9, b=0.9, a=0.35)
ROBOT = fm.Color(r=0.95, g=0.75, b=0.1, a=1.0)
PERSON = fm.Color(r=0.8, g=0.2, b=0.2, a=0.8)
PLAN = fm.Color(r=0.1, g=0.4, b=0.9, a=1.0)
PREDICTION = fm.Color(r=0.9, g=0.2, b=0.8, a=1.0)
LEVELS = {
    "warning": fm.LogLevel.Warning,
    "collision": fm.LogLevel.Warning,
    "safe_stop": fm.LogLevel.Warning,
}


def nanoseconds(stamp: float) -> int:
    """Simulation time ``stamp`` (s) as integer nanoseconds, rounded once."""
    return round(stamp * NS)


def timestamp(ns: int) -> fm.Timestamp:
    """Integer nanoseconds as (sec, nsec) with 0 <= nsec < 1e9."""
    sec, nsec = divmod(ns, NS)
    return fm.Timestamp(sec=sec, nsec=nsec)


def robot_frame(link: str) -> str:
    return f"robot/{link}"


def pedestrian_frame(ident: str) -> str:
    return f"pedestrian/{ident}"


def _vector_and_quaternion(placement: pin.SE3) -> tuple[fm.Vector3, fm.Quaternion]:
    t = placement.translation
    x, y, z, w = quat_xyzw(placement.rotation)
    return (
        fm.Vector3(x=float(t[0]), y=float(t[1]), z=float(t[2])),
        fm.Quaternion(x=float(x), y=float(y), z=float(z), w=float(w)),
    )


def _pose(placement: pin.SE3) -> fm.Pose:
    position, orientation = _vector_and_quaternion(placement)
    return fm.Pose(position=position, orientation=orientation)


def _transform(stamp: fm.Timestamp, child: str, placement: pin.SE3) -> fm.FrameTransform:
    translation, rotation = _vector_and_quaternion(placement)
    return fm.FrameTransform(
        timestamp=stamp,
        parent_frame_id=WORLD,
        child_frame_id=child,
        translation=translation,
        rotation=rotation,
    )


def _object_links(scene: Scene, truth: GroundTruth):
    """(frame id, world placement) of every link of every object at ``truth``."""
    for state in truth.objects:
        obj = scene.objects.get(state.name)
        if obj is None:
            continue
        pose = pose_to_se3(state.pose.position, state.pose.orientation)
        pin.framesForwardKinematics(obj.model, obj.data, obj.q_of(state.joints))
        for frame in obj.model.frames:
            if frame.type == pin.FrameType.BODY:
                placement = pose * obj.data.oMf[obj.model.getFrameId(frame.name)]
                yield f"{state.name}/{frame.name}", placement


def frame_transforms(truth: GroundTruth, robot: RobotModel, scene: Scene) -> fm.FrameTransforms:
    """Every frame of the tree at ``truth``: the robot's bodies, the objects' links, the people."""
    stamp = timestamp(nanoseconds(truth.stamp))
    q = np.concatenate([truth.robot.base, truth.robot.arm])
    pin.framesForwardKinematics(robot.model, robot.data, q)
    transforms = [
        _transform(stamp, robot_frame(f.name), robot.data.oMf[i])
        for i, f in enumerate(robot.model.frames)
        if f.type == pin.FrameType.BODY
    ]
    transforms += [_transform(stamp, name, p) for name, p in _object_links(scene, truth)]
    for ped in truth.pedestrians:
        placement = pin.SE3(np.eye(3), np.array([*ped.position, 0.0]))
        transforms.append(_transform(stamp, pedestrian_frame(ped.id), placement))
    return fm.FrameTransforms(transforms=transforms)


def _primitives(shapes: list[tuple[coal.CollisionGeometry, pin.SE3]], color: fm.Color) -> dict:
    """The entity's cubes, cylinders and spheres for coal shapes at frame-relative placements."""
    cubes, cylinders, spheres = [], [], []
    for shape, placement in shapes:
        pose = _pose(placement)
        if isinstance(shape, coal.Box):
            x, y, z = (2 * np.asarray(shape.halfSide)).tolist()
            cubes.append(fm.CubePrimitive(pose=pose, size=fm.Vector3(x=x, y=y, z=z), color=color))
        elif isinstance(shape, coal.Cylinder):
            d, h = 2 * shape.radius, 2 * shape.halfLength
            cylinders.append(
                fm.CylinderPrimitive(
                    pose=pose,
                    size=fm.Vector3(x=d, y=d, z=h),
                    bottom_scale=1.0,
                    top_scale=1.0,
                    color=color,
                )
            )
        elif isinstance(shape, coal.Sphere):
            d = 2 * shape.radius
            spheres.append(
                fm.SpherePrimitive(pose=pose, size=fm.Vector3(x=d, y=d, z=d), color=color)
            )
    return {"cubes": cubes, "cylinders": cylinders, "spheres": spheres}


def _entity(stamp: fm.Timestamp, ident: str, frame: str, shapes, color: fm.Color):
    return fm.SceneEntity(
        timestamp=stamp,
        frame_id=frame,
        id=ident,
        frame_locked=True,
        **_primitives(shapes, color),
    )


def scene_geometry(scene: Scene, robot: RobotModel, truth: GroundTruth) -> fm.SceneUpdate:
    """All geometry, once: one entity per link (robot, objects), per wall and per person, each in
    its own frame (frame-locked), so that later only :func:`frame_transforms` move it."""
    stamp = timestamp(nanoseconds(truth.stamp))
    entities = []
    for state in truth.objects:
        obj = scene.objects.get(state.name)
        if obj is None:
            continue
        color = MOVABLE if obj.movable else FURNITURE
        pin.framesForwardKinematics(obj.model, obj.data, obj.q_of(state.joints))
        by_link: dict[str, list] = {}
        # shapes relative to their link: the placements at the object's own origin
        for shape in obj.shapes(pin.SE3.Identity(), state.joints):
            link = obj.data.oMf[obj.model.getFrameId(shape.link)]
            by_link.setdefault(shape.link, []).append(
                (shape.shape, link.inverse() * shape.placement)
            )
        for link, shapes in by_link.items():
            frame = f"{state.name}/{link}"
            entities.append(_entity(stamp, frame, frame, shapes, color))
    walls = [w.shape() for w in scene.walls]
    entities.append(_entity(stamp, "walls", WORLD, [(s.shape, s.placement) for s in walls], WALL))
    q = pin.neutral(robot.model)
    gdata = robot.update_geometry(q)
    pin.framesForwardKinematics(robot.model, robot.data, q)
    by_frame: dict[str, list] = {}
    for i, g in enumerate(robot.geom.geometryObjects):
        frame = robot.model.frames[g.parentFrame]
        relative = robot.data.oMf[g.parentFrame].inverse() * gdata.oMg[i]
        by_frame.setdefault(robot_frame(frame.name), []).append((g.geometry, relative))
    entities += [_entity(stamp, f, f, shapes, ROBOT) for f, shapes in by_frame.items()]
    for ped in truth.pedestrians:
        body = coal.Cylinder(ped.radius, ped.height)
        placement = pin.SE3(np.eye(3), np.array([0.0, 0.0, ped.height / 2]))
        frame = pedestrian_frame(ped.id)
        entities.append(_entity(stamp, frame, frame, [(body, placement)], PERSON))
    return fm.SceneUpdate(entities=entities)


def pedestrians_gone(ids: list[str], stamp: float) -> fm.SceneUpdate:
    """Deletions of the people who left."""
    ts = timestamp(nanoseconds(stamp) + 1)
    return fm.SceneUpdate(
        deletions=[
            fm.SceneEntityDeletion(
                timestamp=ts, type=fm.SceneEntityDeletionType.MatchingId, id=pedestrian_frame(i)
            )
            for i in ids
        ]
    )


def _line(stamp: float, ident: str, xy: np.ndarray, color: fm.Color) -> fm.SceneUpdate:
    points = [fm.Point3(x=float(x), y=float(y), z=0.02) for x, y in xy]
    line = fm.LinePrimitive(
        type=fm.LinePrimitiveLineType.LineStrip,
        pose=_pose(pin.SE3.Identity()),
        thickness=0.03,
        scale_invariant=False,
        points=points,
        color=color,
    )
    entity = fm.SceneEntity(
        timestamp=timestamp(nanoseconds(stamp)), frame_id=WORLD, id=ident, lines=[line]
    )
    return fm.SceneUpdate(entities=[entity])


def path_update(stamp: float, trajectory: Trajectory) -> fm.SceneUpdate:
    """The base path (x, y) of the action the MPC was just given, as a line in the world."""
    xy = np.asarray(trajectory.positions, float)[:, :2]
    return _line(stamp, "plan", xy, PLAN)


def prediction_update(prediction: MpcPrediction) -> fm.SceneUpdate:
    """The MPC's predicted base path over its horizon."""
    xy = np.asarray(prediction.states, float).reshape(len(prediction.states), -1)[:, :2]
    return _line(prediction.stamp, "mpc_prediction", xy, PREDICTION)


def event_log(event: Event, log_time: int) -> fm.Log:
    """The event as a log line at ``log_time`` (simulation time, ns)."""
    return fm.Log(
        timestamp=timestamp(log_time),
        level=LEVELS.get(event.kind, fm.LogLevel.Info),
        message=event.message,
        name=event.source,
        file=event.kind,
    )
