"""The household seen from above: every shape's footprint on the floor (x, y in m), the
surfaces things can be put on, and the swing of each articulated part.

What the console's map and the run's plots draw; computed from the scene's own collision
shapes at a given state, so a scene file of one's own is drawn as the planners see it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import coal
import numpy as np
import pinocchio as pin
from scipy.spatial import ConvexHull

from services.core.scene import CollisionShape, Scene

__all__ = ["FloorPlan", "Footprint", "Swing", "TopSurface", "floor_plan", "footprint"]

VERTICAL = 0.99  # |cos| above which a cylinder's axis counts as vertical: drawn as a circle
SWING_SAMPLES = 16


@dataclass(frozen=True)
class Footprint:
    """One shape's outline on the floor: a polygon (counter-clockwise, m) or a circle.

    ``role``: wall, furniture, movable, articulated (a moving part) or robot. ``top``: its
    highest point (m), for drawing order."""

    owner: str
    link: str
    role: str
    top: float
    polygon: list[tuple[float, float]] = field(default_factory=list)
    circle: tuple[float, float, float] | None = None  # (x, y, radius)


@dataclass(frozen=True)
class TopSurface:
    """Where a movable can be put: ``owner``'s surface at world height ``height`` (m) over the
    floor polygon ``polygon``."""

    owner: str
    name: str
    height: float
    polygon: list[tuple[float, float]]


@dataclass(frozen=True)
class Swing:
    """The path of an articulated part's handle from closed to open (m), and where it is."""

    object: str
    joint: str
    closed: float
    open: float
    value: float
    path: list[tuple[float, float]]


@dataclass(frozen=True)
class FloorPlan:
    bounds: tuple[float, float, float, float]  # x_min, y_min, x_max, y_max (m)
    footprints: list[Footprint]
    surfaces: list[TopSurface]
    swings: list[Swing]


def _hull(points: np.ndarray) -> list[tuple[float, float]]:
    xy = np.asarray(points, float)[:, :2]
    hull = ConvexHull(xy, qhull_options="QJ")
    return [(float(x), float(y)) for x, y in xy[hull.vertices]]


def _box_corners(half: np.ndarray, placement: pin.SE3) -> np.ndarray:
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    return (placement.rotation @ (signs * half).T).T + placement.translation


def footprint(shape: coal.CollisionGeometry, placement: pin.SE3, owner: str, link: str, role: str):
    """The outline of ``shape`` at ``placement`` seen from above."""
    center = placement.translation
    if isinstance(shape, coal.Sphere):
        r = float(shape.radius)
        return Footprint(
            owner, link, role, float(center[2] + r), circle=(*map(float, center[:2]), r)
        )
    if isinstance(shape, coal.Cylinder):
        axis = placement.rotation[:, 2]
        r, h = float(shape.radius), float(shape.halfLength)
        if abs(axis[2]) > VERTICAL:
            circle = (float(center[0]), float(center[1]), r)
            return Footprint(owner, link, role, float(center[2] + h), circle=circle)
        angles = np.linspace(0, 2 * np.pi, 12, endpoint=False)
        ring = np.stack([np.cos(angles), np.sin(angles), np.zeros_like(angles)], 1) * r
        lift = np.array([0.0, 0.0, h])
        local = np.concatenate([ring + lift, ring - lift])
        points = (placement.rotation @ local.T).T + center
        return Footprint(owner, link, role, float(points[:, 2].max()), polygon=_hull(points))
    if isinstance(shape, coal.Box):
        half = np.asarray(shape.halfSide, float)
    else:  # meshes and the rest: their local bounding box
        shape.computeLocalAABB()
        box = shape.aabb_local
        half = (np.asarray(box.max_) - np.asarray(box.min_)) / 2
        placement = placement * pin.SE3(
            np.eye(3), (np.asarray(box.max_) + np.asarray(box.min_)) / 2
        )
    points = _box_corners(half, placement)
    return Footprint(owner, link, role, float(points[:, 2].max()), polygon=_hull(points))


def _of(shapes: list[CollisionShape], role: str) -> list[Footprint]:
    return [footprint(s.shape, s.placement, s.owner, s.link, role) for s in shapes]


def _rectangle(pose: pin.SE3, lo: np.ndarray, hi: np.ndarray, height: float):
    corners = np.array([[lo[0], lo[1]], [hi[0], lo[1]], [hi[0], hi[1]], [lo[0], hi[1]]])
    local = np.column_stack([corners, np.full(4, height)])
    world = (pose.rotation @ local.T).T + pose.translation
    return float(world[0, 2]), [(float(x), float(y)) for x, y in world[:, :2]]


def floor_plan(
    scene: Scene,
    poses: dict[str, pin.SE3],
    joints: dict[str, dict[str, float]],
    robot_spheres: tuple[np.ndarray, np.ndarray] | None = None,
) -> FloorPlan:
    """The plan with each object at ``poses[name]`` (world, m) and ``joints[name]`` (rad or m;
    the scene file's where missing); ``robot_spheres``: the robot's sphere centres (n x 3, m)
    and radii (n, m), drawn as circles."""
    footprints = _of([w.shape() for w in scene.walls], "wall")
    surfaces: list[TopSurface] = []
    swings: list[Swing] = []
    for name, obj in scene.objects.items():
        pose = poses.get(name, obj.pose)
        q = {**obj.joints, **joints.get(name, {})}
        moving = obj.moving_links()
        for s in obj.shapes(pose, q):
            role = "movable" if obj.movable else "articulated" if s.link in moving else "furniture"
            footprints.append(footprint(s.shape, s.placement, s.owner, s.link, role))
        if obj.support is not None:
            sup = obj.support
            height, polygon = _rectangle(pose, sup.min, sup.max, sup.height)
            surfaces.append(TopSurface(name, "top", height, polygon))
        if obj.container is not None:
            frame = obj.container_frame(pose, q)
            for k, shelf in enumerate(obj.container.surfaces):
                height, polygon = _rectangle(frame, shelf.min, shelf.max, shelf.height)
                surfaces.append(TopSurface(name, f"shelf {k}", height, polygon))
        if obj.articulated is not None:
            swings.append(_swing(name, obj, pose, q))
    if robot_spheres is not None:
        centers, radii = robot_spheres
        for k, (c, r) in enumerate(zip(centers, radii, strict=True)):
            circle = (float(c[0]), float(c[1]), float(r))
            footprints.append(
                Footprint("robot", f"sphere {k}", "robot", float(c[2] + r), circle=circle)
            )
    bounds = (*map(float, scene.bounds_min[:2]), *map(float, scene.bounds_max[:2]))
    return FloorPlan(bounds, footprints, surfaces, swings)  # type: ignore[arg-type]


def _swing(name: str, obj, pose: pin.SE3, q: dict[str, float]) -> Swing:
    art = obj.articulated
    path = []
    for value in np.linspace(art.closed, art.open, SWING_SAMPLES):
        p = obj.link_pose(art.handle, pose, {**q, art.joint: float(value)}).translation
        path.append((float(p[0]), float(p[1])))
    return Swing(name, art.joint, art.closed, art.open, float(q.get(art.joint, art.closed)), path)
