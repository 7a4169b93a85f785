"""What the MPC's stage parameters are made of: the reference over the horizon, pedestrians'
predicted positions (Eq. 6), wall planes and furniture faces (Eq. 8), and the handle's
planned positions for the attachment term (Eq. 9)."""

from __future__ import annotations

import numpy as np

from schemas import TrackedPedestrian, Trajectory
from services.core.scene import Scene

__all__ = [
    "FAR",
    "Reference",
    "box_distance",
    "furniture_boxes",
    "furniture_weights",
    "pedestrian_params",
    "wall_planes",
]

FAR = 1e3  # m: where an absent pedestrian or plane is put


class Reference:
    """A time-parameterized trajectory sampled at arbitrary times (held at its end)."""

    def __init__(self, trajectory: Trajectory) -> None:
        self.trajectory = trajectory
        self.times = np.asarray(trajectory.times)
        self.positions = np.asarray(trajectory.positions)
        self.velocities = np.asarray(trajectory.velocities)

    @property
    def duration(self) -> float:
        """The trajectory's duration (s)."""
        return float(self.times[-1])

    def at(self, t: np.ndarray | float) -> np.ndarray:
        """The reference state(s) at time(s) ``t`` (s), held at the ends; one row per time."""
        t = np.clip(np.atleast_1d(t), 0.0, self.duration)
        return np.stack([np.interp(t, self.times, col) for col in self.positions.T], axis=1)

    def velocity_at(self, t: float) -> np.ndarray:
        """The reference velocity at time ``t`` (s); zero after the end."""
        if t >= self.duration:
            return np.zeros(self.velocities.shape[1])
        return np.array([np.interp(t, self.times, col) for col in self.velocities.T])


def pedestrian_params(
    peds: list[TrackedPedestrian], base: np.ndarray, times: np.ndarray, count: int
) -> np.ndarray:
    """(len(times), count, 3): x, y, r of the nearest ``count`` pedestrians, predicted at
    constant velocity (Eq. 6)."""
    out = np.tile(np.array([FAR, FAR, 0.25]), (len(times), count, 1))
    live = [p for p in peds if not p.stale]
    live.sort(key=lambda p: float(np.hypot(p.position[0] - base[0], p.position[1] - base[1])))
    for j, ped in enumerate(live[:count]):
        pos, vel = np.asarray(ped.position), np.asarray(ped.velocity)
        out[:, j, :2] = pos + np.outer(times, vel)
        out[:, j, 2] = ped.radius
    return out


def wall_planes(scene: Scene, base: np.ndarray, count: int) -> np.ndarray:
    """(count, 3): n_x, n_y, c of the nearest walls' faces (n into the room; d = n.p - c)."""
    planes = []
    for wall in scene.walls:
        point, normal = wall.plane(scene.room_center)
        planes.append((float(normal @ (base[:2] - point)), normal, float(normal @ point)))
    planes.sort(key=lambda p: p[0])
    out = np.tile(np.array([1.0, 0.0, -FAR]), (count, 1))
    for j, (_, n, c) in enumerate(planes[:count]):
        out[j] = [n[0], n[1], c]
    return out


def _footprint(scene: Scene, name: str, poses: dict, joints: dict) -> tuple | None:
    obj = scene.objects[name]
    pts = []
    for shape in obj.shapes(poses[name], joints.get(name, {})):
        shape.shape.computeLocalAABB()
        lo, hi = np.array(shape.shape.aabb_local.min_), np.array(shape.shape.aabb_local.max_)
        corners = np.array(
            [[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]
        )
        world = corners @ shape.placement.rotation.T + shape.placement.translation
        pts.append(world)
    if not pts:
        return None
    pts = np.vstack(pts)
    # the footprint in the object's own frame, where it is a rectangle
    local = (pts - poses[name].translation) @ poses[name].rotation
    return poses[name], local[:, :2].min(axis=0), local[:, :2].max(axis=0)


def furniture_boxes(
    scene: Scene, base: np.ndarray, poses: dict, joints: dict, skip: set[str], count: int
) -> np.ndarray:
    """(count, 5): cx, cy, yaw, half x, half y of the nearest furniture footprints (the
    rectangle, in the object's frame, that holds all its collision shapes)."""
    boxes = []
    for name, obj in scene.objects.items():
        if obj.movable is not None or name in skip:
            continue
        fp = _footprint(scene, name, poses, joints)
        if fp is None:
            continue
        pose, lo, hi = fp
        yaw = float(np.arctan2(pose.rotation[1, 0], pose.rotation[0, 0]))
        centre_local = np.array([(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, 0.0])
        centre = pose.act(centre_local)
        half = (hi - lo) / 2
        dist = float(np.linalg.norm(centre[:2] - base[:2])) - float(np.linalg.norm(half))
        boxes.append((dist, [centre[0], centre[1], yaw, half[0], half[1]]))
    boxes.sort(key=lambda b: b[0])
    out = np.tile(np.array([FAR, FAR, 0.0, 0.1, 0.1]), (count, 1))
    for j, (_, box) in enumerate(boxes[:count]):
        out[j] = box
    return out


def box_distance(boxes: np.ndarray, points: np.ndarray) -> np.ndarray:
    """(T, count): distance from the nearest of ``points`` (T, n, 2) to each box footprint."""
    out = np.empty((points.shape[0], boxes.shape[0]))
    for j, (cx, cy, yaw, hx, hy) in enumerate(boxes):
        c, s = np.cos(yaw), np.sin(yaw)
        dx, dy = points[..., 0] - cx, points[..., 1] - cy
        lx, ly = c * dx + s * dy, -s * dx + c * dy
        d = np.hypot(np.maximum(np.abs(lx) - hx, 0), np.maximum(np.abs(ly) - hy, 0))
        out[:, j] = d.min(axis=1)
    return out


def furniture_weights(
    boxes: np.ndarray, base_refs: np.ndarray, spheres: list, near: float = 0.12, full: float = 0.3
) -> np.ndarray:
    """(T, count) weights in [0, 1]: 0 where the reference's base spheres come within
    ``near`` of a box's footprint (less their radius), 1 beyond ``full``."""
    c, s = np.cos(base_refs[:, 2]), np.sin(base_refs[:, 2])
    pts, radii = [], []
    for sp in spheres:
        pts.append(
            np.stack(
                [
                    base_refs[:, 0] + c * sp.center[0] - s * sp.center[1],
                    base_refs[:, 1] + s * sp.center[0] + c * sp.center[1],
                ],
                axis=1,
            )
        )
        radii.append(sp.radius)
    points = np.stack(pts, axis=1)  # (T, n, 2)
    clearance = box_distance(boxes, points) - max(radii)
    return np.clip((clearance - near) / (full - near), 0.0, 1.0)
