"""Foxglove's well-known schemas (JSON-schema encoding) and conversions from ground truth:
``foxglove.FrameTransforms`` for the robot's links and the objects, ``foxglove.SceneUpdate``
for the objects' and robot's geometry and the pedestrians, so that a recording opens in
Foxglove with a 3D view."""

from __future__ import annotations

import coal
import numpy as np
import pinocchio as pin

from schemas import GroundTruth
from services.core.robot_model import RobotModel
from services.core.scene import CollisionShape, Scene
from services.core.se3 import pose_to_se3, quat_xyzw

__all__ = ["FRAME_TRANSFORMS_SCHEMA", "SCENE_UPDATE_SCHEMA", "frame_transforms", "scene_update"]

_VEC3 = {"type": "object", "properties": {k: {"type": "number"} for k in "xyz"}}
_QUAT = {"type": "object", "properties": {k: {"type": "number"} for k in "xyzw"}}
_TIME = {"type": "object", "properties": {"sec": {"type": "integer"}, "nsec": {"type": "integer"}}}
_POSE = {"type": "object", "properties": {"position": _VEC3, "orientation": _QUAT}}
_COLOR = {"type": "object", "properties": {k: {"type": "number"} for k in "rgba"}}

FRAME_TRANSFORMS_SCHEMA = {
    "title": "foxglove.FrameTransforms",
    "type": "object",
    "properties": {
        "transforms": {
            "type": "array",
            "items": {
                "type": "object",
                "properties": {
                    "timestamp": _TIME,
                    "parent_frame_id": {"type": "string"},
                    "child_frame_id": {"type": "string"},
                    "translation": _VEC3,
                    "rotation": _QUAT,
                },
            },
        }
    },
}
_PRIMITIVE = {"type": "object", "properties": {"pose": _POSE, "size": _VEC3, "color": _COLOR}}
_CYLINDER = {
    "type": "object",
    "properties": {
        "pose": _POSE,
        "size": _VEC3,
        "bottom_scale": {"type": "number"},
        "top_scale": {"type": "number"},
        "color": _COLOR,
    },
}
SCENE_UPDATE_SCHEMA = {
    "title": "foxglove.SceneUpdate",
    "type": "object",
    "properties": {
        "deletions": {"type": "array", "items": {"type": "object"}},
        "entities": {
            "type": "array",
            "items": {
                "type": "object",
                "properties": {
                    "timestamp": _TIME,
                    "frame_id": {"type": "string"},
                    "id": {"type": "string"},
                    "lifetime": _TIME,
                    "frame_locked": {"type": "boolean"},
                    "metadata": {"type": "array", "items": {"type": "object"}},
                    "cubes": {"type": "array", "items": _PRIMITIVE},
                    "spheres": {"type": "array", "items": _PRIMITIVE},
                    "cylinders": {"type": "array", "items": _CYLINDER},
                    "arrows": {"type": "array"},
                    "lines": {"type": "array"},
                    "triangles": {"type": "array"},
                    "texts": {"type": "array"},
                    "models": {"type": "array"},
                },
            },
        },
    },
}


def _time(stamp: float) -> dict:
    sec = int(stamp)
    return {"sec": sec, "nsec": round((stamp - sec) * 1e9)}


def _pose(placement: pin.SE3) -> dict:
    t = placement.translation
    q = quat_xyzw(placement.rotation)
    return {
        "position": {"x": float(t[0]), "y": float(t[1]), "z": float(t[2])},
        "orientation": dict(zip("xyzw", q, strict=True)),
    }


def _transform(stamp: float, child: str, placement: pin.SE3) -> dict:
    p = _pose(placement)
    return {
        "timestamp": _time(stamp),
        "parent_frame_id": "world",
        "child_frame_id": child,
        "translation": p["position"],
        "rotation": p["orientation"],
    }


def frame_transforms(truth: GroundTruth, robot: RobotModel) -> dict:
    q = np.concatenate([truth.robot.base, truth.robot.arm])
    pin.framesForwardKinematics(robot.model, robot.data, q)
    transforms = []
    for frame in robot.model.frames:
        if frame.type == pin.FrameType.BODY:
            transforms.append(
                _transform(
                    truth.stamp, frame.name, robot.data.oMf[robot.model.getFrameId(frame.name)]
                )
            )
    for obj in truth.objects:
        transforms.append(
            _transform(truth.stamp, obj.name, pose_to_se3(obj.pose.position, obj.pose.orientation))
        )
    return {"transforms": transforms}


def _primitives(shapes: list[tuple[coal.CollisionGeometry, pin.SE3]], color: dict):
    cubes, cylinders, spheres = [], [], []
    for shape, placement in shapes:
        if isinstance(shape, coal.Box):
            x, y, z = (2 * np.asarray(shape.halfSide)).tolist()
            cubes.append(
                {"pose": _pose(placement), "size": {"x": x, "y": y, "z": z}, "color": color}
            )
        elif isinstance(shape, coal.Cylinder):
            d, h = 2 * shape.radius, 2 * shape.halfLength
            cylinders.append(
                {
                    "pose": _pose(placement),
                    "size": {"x": d, "y": d, "z": h},
                    "bottom_scale": 1.0,
                    "top_scale": 1.0,
                    "color": color,
                }
            )
        elif isinstance(shape, coal.Sphere):
            d = 2 * shape.radius
            spheres.append(
                {"pose": _pose(placement), "size": {"x": d, "y": d, "z": d}, "color": color}
            )
    return cubes, cylinders, spheres


def _entity(stamp: float, ident: str, shapes, color: dict) -> dict:
    cubes, cylinders, spheres = _primitives(shapes, color)
    return {
        "timestamp": _time(stamp),
        "frame_id": "world",
        "id": ident,
        "lifetime": {"sec": 0, "nsec": 0},
        "frame_locked": False,
        "metadata": [],
        "cubes": cubes,
        "spheres": spheres,
        "cylinders": cylinders,
        "arrows": [],
        "lines": [],
        "triangles": [],
        "texts": [],
        "models": [],
    }


def scene_update(truth: GroundTruth, scene: Scene, robot: RobotModel) -> dict:
    entities = []
    poses = {o.name: pose_to_se3(o.pose.position, o.pose.orientation) for o in truth.objects}
    joints = {o.name: o.joints for o in truth.objects}
    for name, obj in scene.objects.items():
        if name not in poses:
            continue
        shapes: list[CollisionShape] = obj.shapes(poses[name], joints[name])
        color = (
            {"r": 0.2, "g": 0.6, "b": 0.3, "a": 1.0}
            if obj.movable
            else {"r": 0.6, "g": 0.45, "b": 0.3, "a": 0.9}
        )
        entities.append(_entity(truth.stamp, name, [(s.shape, s.placement) for s in shapes], color))
    walls = [w.shape() for w in scene.walls]
    entities.append(
        _entity(
            truth.stamp,
            "walls",
            [(s.shape, s.placement) for s in walls],
            {"r": 0.9, "g": 0.9, "b": 0.9, "a": 0.3},
        )
    )
    q = np.concatenate([truth.robot.base, truth.robot.arm])
    gdata = robot.update_geometry(q)
    entities.append(
        _entity(
            truth.stamp,
            "robot",
            [(g.geometry, gdata.oMg[i]) for i, g in enumerate(robot.geom.geometryObjects)],
            {"r": 0.95, "g": 0.75, "b": 0.1, "a": 1.0},
        )
    )
    for ped in truth.pedestrians:
        cyl = coal.Cylinder(ped.radius, ped.height)
        placement = pin.SE3(np.eye(3), np.array([*ped.position, ped.height / 2]))
        entities.append(
            _entity(
                truth.stamp,
                f"pedestrian:{ped.id}",
                [(cyl, placement)],
                {"r": 0.8, "g": 0.2, "b": 0.2, "a": 0.8},
            )
        )
    return {"deletions": [], "entities": entities}
