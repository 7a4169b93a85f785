"""How fast a chain's shapes can move with each coordinate: the lever arms behind the
continuous collision check's sweep bounds.

A point p of a shape fixed to joint i moves, when coordinate k (joint j's) changes by dq, by at
most L(g, k) |dq|: 1 for a prismatic joint, and for a revolute joint its largest distance to the
joint's axis, bounded, whatever the configuration, by the distance from the joint's origin:

    L(g, k) <= |P_j t_{i1}| + sum over the joints i after i1 up to g's of |t_i|
               (+ the travel of each prismatic i) + |t_g| + r_g,

t_i the joint placements' offsets (in the parent joint's frame), P_j the projection across
joint j's axis (the first offset is fixed in j's frame: only its part across the axis
counts), t_g the shape's offset on its joint and r_g its bounding radius (a rotation about an
axis through a joint's origin keeps distances from that origin; farther up the chain an
offset may point anywhere). Along a straight
segment in coordinates the shape then moves at most sum_k L(g, k) |dx_k|, and a pair's distance
changes by at most that of its two shapes over the coordinates that move one and not the other.
A constant lever (1.6 m for every revolute joint) overstated a wrist's reach tenfold and, for a
wide door held in the hand, could understate the base's.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from services.core.collision import bounding_radius

__all__ = ["lever_arms"]


def _prismatic(joint: pin.JointModel) -> bool:
    name = joint.shortname()
    return name.startswith("JointModelP") and not name.startswith("JointModelPlanar")


def lever_arms(model: pin.Model, geometries: list[pin.GeometryObject]) -> np.ndarray:
    """(len(geometries), nv): L(g, k), m per unit of coordinate k (per m of a prismatic joint,
    per rad of a revolute one), 0 where coordinate k does not move geometry g. Joints other
    than prismatic ones are bounded as rotations about an axis through their origin (every
    non-prismatic joint of a VKC is a revolute one)."""
    travel = np.zeros(model.njoints)  # how far a prismatic joint can move its children (m)
    for j in range(1, model.njoints):
        if _prismatic(model.joints[j]):
            k = model.joints[j].idx_q
            lo, hi = model.lowerPositionLimit[k], model.upperPositionLimit[k]
            travel[j] = max(abs(lo), abs(hi)) if np.isfinite(lo) and np.isfinite(hi) else np.inf
    out = np.zeros((len(geometries), model.nv))
    for g, obj in enumerate(geometries):
        # up the chain from the shape's joint: ``beyond`` bounds the distance from the current
        # joint's child's origin (or, at the start, from the shape's joint's own origin)
        joint, child = obj.parentJoint, None
        beyond = float(np.linalg.norm(obj.placement.translation)) + bounding_radius(obj.geometry)
        while joint > 0:
            spec = model.joints[joint]
            columns = slice(spec.idx_v, spec.idx_v + spec.nv)
            if _prismatic(spec):
                out[g, columns] = 1.0
            elif child is None:
                out[g, columns] = beyond
            else:
                offset = model.jointPlacements[child].translation
                axis = _axis(spec)
                across = offset - (offset @ axis) * axis if axis is not None else offset
                out[g, columns] = float(np.linalg.norm(across)) + beyond
            if child is not None:
                beyond += float(np.linalg.norm(model.jointPlacements[child].translation))
            beyond += travel[joint]
            joint, child = model.parents[joint], joint
    return out


def _axis(joint: pin.JointModel) -> np.ndarray | None:
    """A revolute joint's unit axis in its frame (None: not a one-axis revolute joint)."""
    name = joint.shortname()
    if name in ("JointModelRX", "JointModelRY", "JointModelRZ"):
        return np.eye(3)["XYZ".index(name[-1])]
    if name == "JointModelRevoluteUnaligned":
        axis = np.array(joint.extract().axis, float)
        return axis / np.linalg.norm(axis)
    return None
