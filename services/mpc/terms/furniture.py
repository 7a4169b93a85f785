"""The furniture's footprints: the base's spheres kept off each nearby piece's rectangle.

A single separating plane (Eq. 8 taken literally) would forbid the whole half-plane beside a
cabinet, where the planner may well have put the base; the rectangle forbids only itself.
Where the reference itself runs close to the piece, the barrier's zero moves with the plan's
own clearance (a barrier at contact would only hold the robot off its goal there; one faded
out, as it was, guarded nothing). An articulated piece is two rectangles, its body and its
door (or drawer), each in its own frame: the union of an open cabinet and its door reached
out to where the robot stands to pick from it. A held door's footprint moves with it, stage
by stage, along the door's planned angle: it sweeps towards the robot, and a base that
leaves its plan must not walk into it.
"""

from __future__ import annotations

from typing import Any

import casadi as ca
import numpy as np
import pinocchio as pin

from services.core.scene import Scene, SceneObject
from services.core.se3 import pose_to_se3
from services.mpc.options import MpcOptions
from services.mpc.terms.base import BarrierSlots, StageSymbols, StageWorld
from services.mpc.terms.prediction import FAR
from services.mpc.terms.rectangles import rectangle_distance, reference_clearance, stage_clearance

__all__ = ["Furniture", "door_footprints", "furniture_boxes"]


def _rectangle(shapes: list, frame: pin.SE3) -> tuple | None:
    """The rectangle, in ``frame``'s x-y, that holds every one of ``shapes`` (their AABBs)."""
    pts = []
    for shape in shapes:
        shape.shape.computeLocalAABB()
        lo, hi = np.array(shape.shape.aabb_local.min_), np.array(shape.shape.aabb_local.max_)
        corners = np.array(
            [[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]
        )
        pts.append(corners @ shape.placement.rotation.T + shape.placement.translation)
    if not pts:
        return None
    local = (np.vstack(pts) - frame.translation) @ frame.rotation
    return frame, local[:, :2].min(axis=0), local[:, :2].max(axis=0)


def _footprints(scene: Scene, name: str, poses: dict, joints: dict) -> list[tuple]:
    """The object's footprint rectangles: one for its body, in its own frame; an articulated
    object's moving part (a door, a drawer) its own, in that part's frame, so that an open
    door does not widen the cabinet's box to where the robot stands to reach into it."""
    obj, pose = scene.objects[name], poses[name]
    out = []
    for link, lo, hi in _per_object(_LOCAL_FOOTPRINTS, obj, _local_footprints):
        frame = pose if link is None else obj.link_pose(link, pose, joints.get(name, {}))
        out.append((frame, lo, hi))
    return out


def _local_footprints(obj: SceneObject) -> list[tuple[str | None, np.ndarray, np.ndarray]]:
    """(link, lo, hi) of each footprint rectangle in its own frame: the body's in the object's
    (link None), the moving part's in its link's. Both are rigid there, so they are computed
    once, at the object's default joints; each tick only places their frames (recomputing
    every shape's box each tick was 7 % of the MPC's time in the Fig. 6 story)."""
    identity = pin.SE3.Identity()
    shapes = obj.shapes(identity, {})
    if obj.articulated is None:
        boxes = [(None, _rectangle(shapes, identity))]
    else:
        door, _, _ = _door_box(obj)
        moving = obj.moving_links()
        boxes = [
            (None, _rectangle([s for s in shapes if s.link not in moving], identity)),
            (
                door,
                _rectangle(
                    [s for s in shapes if s.link in moving], obj.link_pose(door, identity, {})
                ),
            ),
        ]
    return [(link, box[1], box[2]) for link, box in boxes if box is not None]


def furniture_boxes(
    scene: Scene, base: np.ndarray, poses: dict, joints: dict, skip: set[str], count: int
) -> np.ndarray:
    """(count, 5): cx, cy (m), yaw (rad), half x, half y (m) of the footprints nearest the
    base (each the rectangle, in its part's frame, that holds the part's collision shapes)."""
    boxes = []
    for name, obj in scene.objects.items():
        if obj.movable is not None or name in skip:
            continue
        for frame, lo, hi in _footprints(scene, name, poses, joints):
            yaw = float(np.arctan2(frame.rotation[1, 0], frame.rotation[0, 0]))
            centre = frame.act(np.array([(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, 0.0]))
            half = (hi - lo) / 2
            dist = float(np.linalg.norm(centre[:2] - base[:2])) - float(np.linalg.norm(half))
            boxes.append((dist, [centre[0], centre[1], yaw, half[0], half[1]]))
    boxes.sort(key=lambda b: b[0])
    out = np.tile(np.array([FAR, FAR, 0.0, 0.1, 0.1]), (count, 1))
    for j, (_, box) in enumerate(boxes[:count]):
        out[j] = box
    return out


_DOOR_BOXES: dict[int, tuple[SceneObject, tuple[str, pin.SE3, np.ndarray]]] = {}
_LOCAL_FOOTPRINTS: dict[int, tuple[SceneObject, list]] = {}


def _per_object(cache: dict[int, tuple[SceneObject, Any]], obj: SceneObject, compute) -> Any:
    """``compute(obj)``, once per object (a scene's objects live as long as the process)."""
    cached = cache.get(id(obj))
    if cached is not None and cached[0] is obj:
        return cached[1]
    cache[id(obj)] = (obj, compute(obj))
    return cache[id(obj)][1]


def _door_box(obj: SceneObject) -> tuple[str, pin.SE3, np.ndarray]:
    """The door link of articulated ``obj``, its box in that link, the box's half sizes."""
    return _per_object(_DOOR_BOXES, obj, _find_door_box)


def _find_door_box(obj: SceneObject) -> tuple[str, pin.SE3, np.ndarray]:
    door = obj.moving_body
    shape = next(
        g for g in obj.geom.geometryObjects if obj.model.frames[g.parentFrame].name == door
    )
    in_link = obj.model.frames[shape.parentFrame].placement.inverse() * shape.placement
    return door, in_link, np.array(shape.geometry.halfSide)


def door_footprints(w: StageWorld, name: str) -> np.ndarray | None:
    """(K, 5) the held door's footprint at each stage's planned angle (the reference's column
    after the robot's nine), or None if ``name`` is not a tracked articulated object."""
    obj = w.scene.objects.get(name)
    track = next((t for t in w.state.objects if t.name == name), None)
    if obj is None or obj.articulated is None or track is None or w.z_ref.shape[1] < 10:
        return None
    pose = pose_to_se3(track.pose.position, track.pose.orientation)
    door, in_link, half = _door_box(obj)
    rows = []
    for q in w.z_ref[:, 9]:
        box = obj.link_pose(door, pose, {obj.articulated.joint: float(q)}) * in_link
        yaw = np.arctan2(box.rotation[1, 0], box.rotation[0, 0])
        rows.append([box.translation[0], box.translation[1], yaw, half[0], half[1]])
    return np.array(rows)


class Furniture(BarrierSlots):
    """sqrt(Q_pi) sqrt(f_d(d - r + a)) for each base sphere and footprint, d the distance to
    the rectangle, a >= 0 the allowance: how much nearer than the plan's own margin the plan
    itself comes at that stage, a = max(0, m - c_ref) with c_ref the reference's clearance to
    the rectangle and m = ``furniture_plan_margin``. Where the plan keeps m or more, the
    barrier holds at contact; where it runs closer (the base beside the cabinet it picks
    from, the door it opens), the barrier moves with it, so that the robot may come as near
    as its plan does and not much nearer. Parameters: (cx, cy, yaw, half x, half y, a) per
    slot; with a held door, the last slot is the door's footprint at each stage.

    (The barrier used to be faded out wherever the reference ran within 0.12 m of a piece:
    while a door was led that was the whole action, and a base dodging a pedestrian walked
    8.5 cm into the door it held.)"""

    name = "furniture"

    per_slot = 6

    def __init__(self, opts: MpcOptions) -> None:
        super().__init__(opts.max_furniture, opts.q_planar, opts.furniture_barrier)
        self.plan_margin = opts.furniture_plan_margin
        self.root_penetration = float(np.sqrt(opts.q_penetration))

    def stage(self, s: StageSymbols) -> list[ca.SX]:
        out = []
        for cx, cy, yaw, hx, hy, allowance in self.slots(s.p):
            for k in s.base_columns:
                px, py = s.centres[0, k], s.centres[1, k]
                gap = rectangle_distance(cx, cy, yaw, hx, hy, px, py) - s.radii[k]
                out.append(np.sqrt(self.weight) * self.barrier.sqrt_of(gap + allowance))
                # past contact, or past the plan's own overlap: a = m - c_ref, so that
                # max(0, a - m) = max(0, -c_ref)
                if self.root_penetration:
                    overlap = ca.fmax(0.0, allowance - self.plan_margin)
                    out.append(self.root_penetration * ca.fmax(0.0, -(gap + overlap)))
        return out

    def values(self, w: StageWorld) -> np.ndarray:
        boxes = furniture_boxes(w.scene, w.z, w.poses, w.joints, w.held, self.count)
        clearance = reference_clearance(boxes, w.z_ref[:, :3], w.base)
        rows = np.concatenate([np.tile(boxes, (w.stages, 1, 1)), clearance[:, :, None]], axis=2)
        if w.moving_box is not None:  # the last slot follows the held door, stage by stage
            rows[:, -1, :5] = w.moving_box
            # stage k's door against stage k's base
            rows[:, -1, 5] = stage_clearance(w.moving_box, w.z_ref[:, :3], w.base)
        rows[:, :, 5] = np.maximum(0.0, self.plan_margin - rows[:, :, 5])
        return rows.reshape(w.stages, self.width)
