"""Signed distances on the VKC and their linearization, for the trajectory optimizer.

Pairs: the chain's geometry (base spheres, arm links, what the chain carries) against the
scene's static shapes, and self pairs (arm against base, carried object against robot). Each
distance comes from coal, a configuration's all in one call through pinocchio
(``pair_geometry.py``) after a broadphase (``broadphase.py``); its gradient is
n^T (J_a(p_a) - J_b(p_b)) from pinocchio's joint Jacobians at the witness points.
"""

from __future__ import annotations

from dataclasses import dataclass

import coal
import numpy as np
import pinocchio as pin

from services.core.scene import CollisionShape
from services.motion_planner.batch_kinematics import GeometryOrigins, UnsupportedJoint
from services.motion_planner.broadphase import PairBounds
from services.motion_planner.distance_rows import DistanceRow, DistanceRows
from services.motion_planner.kinematics import Kinematics
from services.motion_planner.lever_arms import lever_arms
from services.motion_planner.pair_geometry import PairGeometry
from services.motion_planner.vkc import Vkc

__all__ = ["CollisionModel", "CollisionOptions", "DistanceRow", "DistanceRows"]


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
        self._a = np.array([p.a for p in pairs], dtype=int)
        self._b = np.array([p.b for p in pairs], dtype=int)
        self._margin = np.array([p.margin for p in pairs])
        self._labels = [p.label for p in pairs]
        self.margins = self._margin
        self.bounds = PairBounds(
            self._a, self._b, [g.geometry for g in vkc.geom.geometryObjects], scene
        )
        self.geometry = PairGeometry(vkc.model, vkc.geom, scene, self._a, self._b)
        # the base spheres against the scene: the base placements' test, bounded on its own
        self._base_pairs = np.flatnonzero(np.isin(self._a, vkc.base_sphere_geoms) & (self._b < 0))
        self._base_bounds = PairBounds(
            self._a[self._base_pairs],
            self._b[self._base_pairs],
            [g.geometry for g in vkc.geom.geometryObjects],
            scene,
        )
        # whose bound is exact: the base spheres against the scene's boxes
        self._base_exact = np.array(
            [isinstance(scene[-1 - b].shape, coal.Box) for b in self._b[self._base_pairs]], bool
        )
        self._centres = np.zeros((len(vkc.geom.geometryObjects), 3))
        # the forward passes of batch queries: the chain's own data holds its Kinematics
        self._scratch = vkc.model.createData()
        try:  # the broadphase's centres along a trajectory, in one numpy pass
            self._origins: GeometryOrigins | None = GeometryOrigins(
                vkc.model, list(vkc.geom.geometryObjects)
            )
        except UnsupportedJoint:
            self._origins = None
        support = self._supports()
        self._support_a = support[self._a]
        # a scene shape (b < 0) moves with nothing
        self._support_b = np.where((self._b >= 0)[:, None], support[np.maximum(self._b, 0)], 0.0)
        self.sweep_weights = self._sweep_weights(support)

    def _supports(self) -> np.ndarray:
        """Per chain geometry, 1 at the coordinates of the joints that move it (geoms x nv)."""
        model = self.vkc.model
        support = np.zeros((len(self.vkc.geom.geometryObjects), model.nv))
        for g, obj in enumerate(self.vkc.geom.geometryObjects):
            for j in model.supports[obj.parentJoint]:
                if j > 0:
                    joint = model.joints[j]
                    support[g, joint.idx_v : joint.idx_v + joint.nv] = 1.0
        return support

    def _sweep_weights(self, support: np.ndarray) -> np.ndarray:
        """Per pair, w such that w . |dx| bounds how much the pair's distance can change.

        A shape moves only with the joints that support it, each point at most its lever arm
        (``lever_arms.py``) per unit of the joint; two shapes on the chain move relative to
        each other only with the joints that support one and not the other (a door held in
        the hand moves with the hand).
        """
        levers = lever_arms(self.vkc.model, list(self.vkc.geom.geometryObjects))
        w = np.zeros((len(self.pairs), self.vkc.model.nv))
        for i, pair in enumerate(self.pairs):
            if pair.b < 0:
                w[i] = levers[pair.a]
            else:
                only_a = (support[pair.a] > 0) & (support[pair.b] == 0)
                only_b = (support[pair.b] > 0) & (support[pair.a] == 0)
                w[i] = np.where(only_a, levers[pair.a], 0.0) + np.where(only_b, levers[pair.b], 0.0)
        return w

    def pair_distances(self, x: np.ndarray, horizon: float) -> np.ndarray:
        """Signed distance (m) of every pair at ``x``; pairs surely beyond ``horizon`` get it."""
        out = np.full(len(self.pairs), horizon)
        for i in self._near(x, horizon - self._margin.min() if len(self._margin) else 0):
            out[i] = min(horizon, self.geometry.distance(int(i)))
        return out

    def _update(self, x: np.ndarray) -> None:
        """The pair geometry placed at configuration ``x`` (on the scratch data: the chain's own
        holds its latest Kinematics), and the broadphase's centres."""
        pin.forwardKinematics(self.vkc.model, self._scratch, x)
        self.geometry.place(self._scratch)
        self._centres = self.geometry.centres()

    def _candidates(self, extra: float) -> np.ndarray:
        """Pairs whose lower bound on distance is below margin + ``extra`` at the last update."""
        return np.flatnonzero(self.bounds.lower_bounds(self._centres) < self._margin + extra)

    def _near(self, x: np.ndarray, extra: float) -> np.ndarray:
        """The pairs whose bound at ``x`` is below margin + ``extra``, their distances computed."""
        self._update(x)
        near = self._candidates(extra)
        self.geometry.compute(near)
        return near

    def candidates_along(self, configurations, extra: float) -> list[np.ndarray]:
        """Per configuration, the pairs whose lower bound is below margin + ``extra``: the
        bounds of a whole trajectory in one evaluation."""
        if not len(configurations):
            return []
        if self._origins is not None:
            centres = self._origins(np.asarray(configurations))
        else:
            model, data = self.vkc.model, self._scratch
            placed = []
            for x in configurations:
                pin.forwardKinematics(model, data, x)
                self.geometry.place(data)
                placed.append(self.geometry.centres())
            centres = np.stack(placed)
        near = self.bounds.lower_bounds(centres) < self._margin + extra
        return [np.flatnonzero(row) for row in near]

    def rows(
        self, at: np.ndarray | Kinematics, candidates: np.ndarray | None = None
    ) -> DistanceRows:
        """Linearized distances of the pairs within range at ``at`` (a configuration, or the
        chain's kinematics with Jacobians at one); ``candidates``, if given, the pairs that
        :meth:`candidates_along` found near it with ``check_range``.

        With the world-frame motion axes J = [J_v; J_w] of the chain's coordinates, a point p
        of a body moves by J_v + J_w x p over the columns of the joints that support the body,
        so g = S_a (n^T J_v + (p_a x n)^T J_w) - S_b (n^T J_v + (p_b x n)^T J_w), S the
        supports' column masks (zero for the scene's shapes)."""
        if isinstance(at, Kinematics) and at.jacobians:
            J = at.world_jacobian()  # raises if another configuration was computed since
            data = self.vkc.kinematics_data
        else:  # a configuration of its own (an interior sample): the scratch data's pass
            data = self._scratch
            pin.computeJointJacobians(
                self.vkc.model, data, at.x if isinstance(at, Kinematics) else at
            )
            J = data.J
        self.geometry.place(data)
        if candidates is None:
            self._centres = self.geometry.centres()
            candidates = self._candidates(self.opts.check_range)
        candidates = np.asarray(candidates, dtype=int)
        self.geometry.compute(candidates)
        near, distances, on_a, on_b, normals = self.geometry.witnesses(
            candidates, self._margin[candidates] + self.opts.check_range
        )
        if not len(near):
            return DistanceRows.empty(self.vkc.model.nv)
        gradients = np.hstack((normals, _cross(on_a, normals))) @ J
        gradients *= self._support_a[near]
        chain = np.flatnonzero(self._b[near] >= 0)  # pairs whose b moves too
        if len(chain):
            n_b = normals[chain]
            of_b = np.hstack((n_b, _cross(on_b[chain], n_b))) @ J
            gradients[chain] -= self._support_b[near[chain]] * of_b
        return DistanceRows(distances, gradients, self._margin[near], near, self._labels)

    def violation(self, x: np.ndarray) -> float:
        """Sum over pairs of max(0, margin - distance) (m): the optimizer's penalty term."""
        return float(self.violations([x])[0])

    def violations(self, configurations, margins: np.ndarray | None = None) -> np.ndarray:
        """:meth:`violation` at each of ``configurations``, with the pairs' own margins or,
        if given, ``margins`` (per pair, none above the pair's own)."""
        margins = self._margin if margins is None else margins
        out = np.zeros(len(configurations))
        model, data = self.vkc.model, self._scratch
        # only pairs whose broadphase bound is inside their margin can be violated
        for t, near in enumerate(self.candidates_along(configurations, 0.0)):
            if not len(near):
                continue
            pin.forwardKinematics(model, data, configurations[t])
            self.geometry.place(data)
            self.geometry.compute(near)
            gap = margins[near] - self.geometry.distances(near)
            out[t] = gap[gap > 0].sum()
        return out

    def min_distance(self, x: np.ndarray, horizon: float = 0.05) -> tuple[float, str]:
        """Smallest signed distance (m) at ``x`` over pairs within ``horizon``, and its pair."""
        worst, label = horizon, ""
        for i in self._near(x, horizon - self._margin.min() if len(self._margin) else 0):
            distance = self.geometry.distance(int(i))
            if distance < worst:
                worst, label = distance, self.pairs[i].label
        return worst, label

    def base_clearance(self, x: np.ndarray) -> float:
        """Smallest (distance - margin) of the base spheres to the scene at ``x`` (m), up to
        ``check_range``. Only those pairs are bounded and asked of coal: a base placement is
        tested before the arm is placed, a hundred times per goal."""
        self._update(x)
        pairs = self._base_pairs
        margin = self._margin[pairs]
        near = pairs[self._base_bounds.lower_bounds(self._centres) < margin + self.opts.check_range]
        if not len(near):
            return self.opts.check_range
        self.geometry.compute(near)
        gap = self.geometry.distances(near) - self._margin[near]
        return float(min(self.opts.check_range, gap.min()))

    def base_clear(self, configurations: np.ndarray) -> np.ndarray:
        """Whether the base spheres clear the scene by their margins (:meth:`base_clearance`
        >= 0) at each of ``configurations`` (S x nq): the base spheres' bounds of all in one
        evaluation. A box's bound is its exact distance outside it and below any margin inside
        it, so it decides on its own; coal is asked only where nothing but another shape's
        bound (a lower bound) is inside its margin."""
        configurations = np.asarray(configurations, dtype=float)
        if self._origins is None:
            return np.array([self.base_clearance(x) >= 0.0 for x in configurations], bool)
        bounds = self._base_bounds.lower_bounds(self._origins(configurations)).reshape(
            len(configurations), -1
        )
        short = bounds < self._margin[self._base_pairs]
        out = ~short.any(axis=1)
        by_box = (short & self._base_exact).any(axis=1)
        for s in np.flatnonzero(~out & ~by_box):
            out[s] = self.base_clearance(configurations[s]) >= 0.0
        return out

    def clearance(self, x: np.ndarray) -> tuple[float, str]:
        """Smallest (distance - margin) at ``x`` over pairs within range, and its pair."""
        worst, label = self.opts.check_range, ""
        for i in self._near(x, self.opts.check_range):
            slack = self.geometry.distance(int(i)) - self.pairs[i].margin
            if slack < worst:
                worst, label = slack, self.pairs[i].label
        return worst, label


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise a x b of (k, 3) arrays (numpy's ``cross`` costs tens of us in axis handling)."""
    a0, a1, a2 = a[:, 0], a[:, 1], a[:, 2]
    b0, b1, b2 = b[:, 0], b[:, 1], b[:, 2]
    return np.stack((a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0), axis=1)
