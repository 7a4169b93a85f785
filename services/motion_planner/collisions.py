"""Signed distances on the VKC and their linearization, for the trajectory optimizer.

Pairs: the chain's geometry (base spheres, arm links, what the chain carries) against the
scene's static shapes, and self pairs (arm against base, carried object against robot). Each
distance comes from coal; its gradient is n^T (J_a(p_a) - J_b(p_b)) from pinocchio's joint
Jacobians at the witness points.
"""

from __future__ import annotations

from dataclasses import dataclass

import coal
import numpy as np

from services.core.collision import DistanceResult, bounding_radius, coal_distance, to_coal
from services.core.robot_model import ROBOT_DOF
from services.core.scene import CollisionShape
from services.motion_planner.kinematics import Kinematics
from services.motion_planner.vkc import Vkc

__all__ = ["CollisionModel", "CollisionOptions", "DistanceRow"]

ROTATION_LEVER = 1.6  # m: no point of the robot is farther than this from a joint axis
OBJECT_LEVER = 1.0  # m: nor from the door's hinge
_DISTANCE_ONLY = coal.DistanceRequest()
_DISTANCE_ONLY.enable_signed_distance = True

GRIPPER_LINKS = frozenset({"gripper_link", "finger_left", "finger_right", "wrist_3_link"})
ARM_LINKS = frozenset(
    {
        "upper_arm_link",
        "forearm_link",
        "wrist_1_link",
        "wrist_2_link",
        "wrist_3_link",
        "gripper_link",
        "finger_left",
        "finger_right",
    }
)
BASE_LINKS = frozenset({"base_link", "arm_mount"})
# links that work close to what the hand handles: the gripper's margin, not the arm's (a
# side grasp puts wrist_2 0.015 m above the table the can stands on)
HAND_LINKS = GRIPPER_LINKS | {"wrist_2_link"}


@dataclass(frozen=True)
class CollisionOptions:
    """Safety margins (m) and the range within which pairs are linearized."""

    scene_margin: float = 0.03
    base_margin: float = 0.02
    gripper_margin: float = 0.01
    self_margin: float = 0.01
    object_margin: float = 0.01
    held_margin: float = 0.04  # what the chain carries (a can, a door) against the arm
    check_range: float = 0.10


@dataclass(frozen=True)
class DistanceRow:
    """One signed distance of the collision model at a configuration: ``distance`` (m, negative in
    penetration), its gradient d/dx (per unit of each coordinate), the pair's margin (m) and a
    label naming the pair."""

    distance: float
    gradient: np.ndarray  # d distance / d x
    margin: float
    label: str
    pair: int = -1


@dataclass(frozen=True)
class _Pair:
    a: int  # chain geometry id
    b: int  # chain geometry id, or -1 - index into the scene shapes
    margin: float
    label: str


class CollisionModel:
    """All pairs the optimizer keeps apart, and their linearization at a configuration."""

    def __init__(
        self,
        vkc: Vkc,
        scene: list[CollisionShape],
        options: CollisionOptions | None = None,
    ) -> None:
        self.vkc, self.scene, self.opts = vkc, scene, options or CollisionOptions()
        o = self.opts
        link = vkc.link_name
        pairs: list[_Pair] = []
        moving = [g for g in vkc.robot_geoms if link(g) not in BASE_LINKS]
        moving += vkc.base_sphere_geoms + list(vkc.object_geoms)
        for g in moving:
            name = link(g)
            for k, shape in enumerate(scene):
                if g in vkc.object_geoms and shape.owner == vkc.object_name:
                    continue  # the door against its own cabinet: they meet at the hinge
                if g in vkc.base_sphere_geoms:
                    margin = o.base_margin
                elif g in vkc.object_geoms:
                    margin = o.object_margin
                elif name in HAND_LINKS:
                    margin = o.gripper_margin
                else:
                    margin = o.scene_margin
                pairs.append(_Pair(g, -1 - k, margin, f"{name}|{shape.owner}/{shape.link}"))
        arm = [g for g in vkc.robot_geoms if link(g) in ARM_LINKS]
        base = [g for g in vkc.robot_geoms if link(g) in BASE_LINKS]
        upper = [g for g in vkc.robot_geoms if link(g) == "upper_arm_link"]
        wrist = [g for g in arm if link(g) in GRIPPER_LINKS | {"wrist_1_link", "wrist_2_link"}]
        for a in arm:
            for b in base:
                if not (link(a) == "upper_arm_link" and link(b) == "arm_mount"):
                    pairs.append(_Pair(a, b, o.self_margin, f"{link(a)}|{link(b)}"))
        for a in wrist:
            for b in upper:
                pairs.append(_Pair(a, b, o.self_margin, f"{link(a)}|{link(b)}"))
        for a in vkc.object_geoms:
            # against the robot's own links (the base box, not its conservative spheres)
            for b in vkc.robot_geoms:
                if link(b) not in GRIPPER_LINKS:
                    pairs.append(_Pair(a, b, o.held_margin, f"{link(a)}|{link(b)}"))
        self.pairs = pairs
        self._radius_chain = np.array(
            [bounding_radius(g.geometry) for g in vkc.geom.geometryObjects]
        )
        self._radius_scene = np.array([bounding_radius(s.shape) for s in scene])
        self._scene_center = np.array([s.placement.translation for s in scene]).reshape(-1, 3)
        # scene shapes as oriented boxes (their local AABBs) for a tight broadphase bound
        self._scene_rot = np.array([s.placement.rotation for s in scene]).reshape(-1, 3, 3)
        box_c, box_h = [], []
        for shape in scene:
            shape.shape.computeLocalAABB()
            lo = np.array(shape.shape.aabb_local.min_)
            hi = np.array(shape.shape.aabb_local.max_)
            box_c.append((lo + hi) / 2)
            box_h.append((hi - lo) / 2)
        self._box_center = np.array(box_c).reshape(-1, 3)
        self._box_half = np.array(box_h).reshape(-1, 3)
        self._scene_tf = [to_coal(s.placement) for s in scene]
        self._a = np.array([p.a for p in pairs], dtype=int)
        self._b = np.array([p.b for p in pairs], dtype=int)
        self._margin = np.array([p.margin for p in pairs])
        self.margins = self._margin
        self.sweep_weights = self._sweep_weights()

    def _sweep_weights(self) -> np.ndarray:
        """Per pair, w such that w . |dx| bounds how much the pair's distance can change.

        A shape moves only with the joints that support it, each point at most its lever
        arm (m per rad) from the joint's axis; two shapes on the chain move relative to each
        other only with the joints that support one and not the other (a door held in the
        hand moves with the hand).
        """
        v = self.vkc
        model = v.model
        lever = np.full(model.nv, ROTATION_LEVER)
        lever[:2] = 1.0
        lever[ROBOT_DOF:] = OBJECT_LEVER
        support = np.zeros((len(v.geom.geometryObjects), model.nv))
        for g, obj in enumerate(v.geom.geometryObjects):
            for j in model.supports[obj.parentJoint]:
                if j > 0:
                    support[g, model.joints[j].idx_v] = 1.0
        w = np.zeros((len(self.pairs), model.nv))
        for i, pair in enumerate(self.pairs):
            sa = support[pair.a]
            w[i] = sa if pair.b < 0 else np.abs(sa - support[pair.b])
        return w * lever

    def pair_distances(self, x: np.ndarray, horizon: float) -> np.ndarray:
        """Signed distance (m) of every pair at ``x``; pairs surely beyond ``horizon`` get it."""
        self._update(x, jacobians=False)
        out = np.full(len(self.pairs), horizon)
        for i in self._candidates(horizon - self._margin.min() if len(self._margin) else 0):
            out[i] = min(horizon, self._signed_distance(int(i)))
        return out

    def _signed_distance(self, i: int) -> float:
        """The distance of pair ``i`` alone (no witness points): the cheaper coal query."""
        pair = self.pairs[i]
        result = coal.DistanceResult()
        v = self.vkc
        ga = v.geom.geometryObjects[pair.a].geometry
        if pair.b < 0:
            k = -1 - pair.b
            shape_b, tf_b = self.scene[k].shape, self._scene_tf[k]
        else:
            shape_b, tf_b = v.geom.geometryObjects[pair.b].geometry, self._tf[pair.b]
        coal.distance(ga, self._tf[pair.a], shape_b, tf_b, _DISTANCE_ONLY, result)
        return result.min_distance

    def _update(self, at: np.ndarray | Kinematics, jacobians: bool) -> Kinematics:
        """The chain's kinematics at ``at`` (computed unless given), and coal's transforms."""
        if isinstance(at, Kinematics) and (at.jacobians or not jacobians):
            kin = at
        else:
            x = at.x if isinstance(at, Kinematics) else at
            kin = self.vkc.kinematics(x, jacobians)
        self._placements = kin.geometry_placements()
        self._tf = [to_coal(m) for m in self._placements]
        return kin

    def _candidates(self, extra: float) -> np.ndarray:
        """Pairs whose lower bound on distance is below margin + ``extra``.

        Chain shapes are bounded by spheres; scene shapes by their oriented boxes, so a long
        wall is only near where it is near.
        """
        centers = np.array([m.translation for m in self._placements])
        ca = centers[self._a]
        ra = self._radius_chain[self._a]
        is_scene = self._b < 0
        gap = np.empty(len(self.pairs))
        if is_scene.any():
            k = -1 - self._b[is_scene]
            local = np.einsum(
                "nji,nj->ni", self._scene_rot[k], ca[is_scene] - self._scene_center[k]
            )
            outside = np.maximum(np.abs(local - self._box_center[k]) - self._box_half[k], 0.0)
            gap[is_scene] = np.linalg.norm(outside, axis=1) - ra[is_scene]
        if (~is_scene).any():
            b = self._b[~is_scene]
            gap[~is_scene] = (
                np.linalg.norm(ca[~is_scene] - centers[b], axis=1)
                - ra[~is_scene]
                - self._radius_chain[b]
            )
        return np.flatnonzero(gap < self._margin + extra)

    def _distance(self, i: int) -> DistanceResult:
        pair = self.pairs[i]
        ga = self.vkc.geom.geometryObjects[pair.a]
        if pair.b < 0:
            k = -1 - pair.b
            return coal_distance(
                ga.geometry, self._tf[pair.a], self.scene[k].shape, self._scene_tf[k]
            )
        gb = self.vkc.geom.geometryObjects[pair.b]
        return coal_distance(ga.geometry, self._tf[pair.a], gb.geometry, self._tf[pair.b])

    def rows(self, at: np.ndarray | Kinematics) -> list[DistanceRow]:
        """Linearized distances of the pairs within range at ``at`` (a configuration, or the
        chain's kinematics with Jacobians at one)."""
        kin = self._update(at, jacobians=True)
        joint = [g.parentJoint for g in self.vkc.geom.geometryObjects]
        out = []
        for i in self._candidates(self.opts.check_range):
            pair = self.pairs[i]
            res = self._distance(int(i))
            if res.distance > pair.margin + self.opts.check_range:
                continue
            grad = res.normal @ kin.point_jacobian(joint[pair.a], res.point_a)
            if pair.b >= 0:
                grad = grad - res.normal @ kin.point_jacobian(joint[pair.b], res.point_b)
            out.append(DistanceRow(res.distance, grad, pair.margin, pair.label, int(i)))
        return out

    def violation(self, x: np.ndarray) -> float:
        """Sum over pairs of max(0, margin - distance) (m): the optimizer's penalty term."""
        # only pairs whose broadphase bound is inside their margin can be violated
        self._update(x, jacobians=False)
        total = 0.0
        for i in self._candidates(0.0):
            total += max(0.0, self._margin[i] - self._signed_distance(int(i)))
        return total

    def min_distance(self, x: np.ndarray, horizon: float = 0.05) -> tuple[float, str]:
        """Smallest signed distance (m) at ``x`` over pairs within ``horizon``, and its pair."""
        self._update(x, jacobians=False)
        worst, label = horizon, ""
        for i in self._candidates(horizon - self._margin.min() if len(self._margin) else 0):
            res = self._distance(int(i))
            if res.distance < worst:
                worst, label = res.distance, self.pairs[i].label
        return worst, label

    def base_clearance(self, x: np.ndarray) -> float:
        """Smallest (distance - margin) of the base spheres to the scene at ``x`` (m)."""
        v = self.vkc
        self._update(x, jacobians=False)
        worst = self.opts.check_range
        spheres = set(v.base_sphere_geoms)
        for i in self._candidates(self.opts.check_range):
            if self.pairs[i].a in spheres and self.pairs[i].b < 0:
                worst = min(worst, self._distance(int(i)).distance - self.pairs[i].margin)
        return worst

    def clearance(self, x: np.ndarray) -> tuple[float, str]:
        """Smallest (distance - margin) at ``x`` over pairs within range, and its pair."""
        self._update(x, jacobians=False)
        worst, label = self.opts.check_range, ""
        for i in self._candidates(self.opts.check_range):
            res = self._distance(int(i))
            slack = res.distance - self.pairs[i].margin
            if slack < worst:
                worst, label = slack, self.pairs[i].label
        return worst, label
