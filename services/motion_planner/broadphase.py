"""The broadphase of the collision model: cheap lower bounds on every pair's distance, at many
configurations at once.

A chain shape is bounded by a sphere about its origin (radius r_a); a scene shape by its
oriented box (its local AABB in its placement), so a long wall is near only where it is near;
two chain shapes by their two spheres. For a pair (a, b) at a configuration, with c_a the
centre of a's sphere:

    scene pair:  lb = |max(|R_b^T (c_a - p_b) - m_b| - h_b, 0)| - r_a
    chain pair:  lb = |c_a - c_b| - r_a - r_b

Both are lower bounds on the signed distance (m), exact enough that a pair beyond its margin
plus a range is never asked of coal. Evaluating them for a whole trajectory in one numpy
expression instead of once per waypoint is what makes the bound cheap: per waypoint, numpy's
call overhead cost more than the bounds themselves.
"""

from __future__ import annotations

import coal
import numpy as np

from services.core.collision import bounding_radius
from services.core.scene import CollisionShape

__all__ = ["PairBounds"]


class PairBounds:
    """Lower bounds (m) on the signed distance of each pair (a, b): ``a`` a chain geometry id,
    ``b`` a chain geometry id or -1 - the index of a scene shape."""

    def __init__(
        self,
        a: np.ndarray,
        b: np.ndarray,
        chain_shapes: list[coal.CollisionGeometry],
        scene: list[CollisionShape],
    ) -> None:
        self.a, self.b = np.asarray(a, dtype=int), np.asarray(b, dtype=int)
        self.radius = np.array([bounding_radius(shape) for shape in chain_shapes])
        self.scene_pairs = np.flatnonzero(self.b < 0)
        self.chain_pairs = np.flatnonzero(self.b >= 0)
        k = -1 - self.b[self.scene_pairs]
        rotation = np.array([s.placement.rotation for s in scene]).reshape(-1, 3, 3)
        origin = np.array([s.placement.translation for s in scene]).reshape(-1, 3)
        centre, half = [], []
        for shape in scene:
            shape.shape.computeLocalAABB()
            lo = np.array(shape.shape.aabb_local.min_)
            hi = np.array(shape.shape.aabb_local.max_)
            centre.append((lo + hi) / 2)
            half.append((hi - lo) / 2)
        # per scene pair: R^T p + m (its box's origin and centre in the box's frame) and the
        # half sizes; R^T (c - p) - m = R^T c - (R^T p + m)
        box_centre = np.array(centre).reshape(-1, 3)
        self._box_offset = (
            np.einsum("nji,nj->ni", rotation[k], origin[k]) + box_centre[k]
            if len(k)
            else np.zeros((0, 3))
        )
        self._box_half = np.array(half).reshape(-1, 3)[k] if len(k) else np.zeros((0, 3))
        # per axis i of the boxes' frames, the (3, S) matrix whose product with a centre c is
        # (R_s^T c)_i for every shape s at once; per scene pair, its (geometry, shape) cell of
        # that product's (n_geoms x S) rows, and its box's offset and half size along axis i.
        # One axis at a time keeps every array contiguous: the (..., pairs, 3) layout spent
        # three quarters of its time in strided gathers and reductions over the last axis
        self._axes = [np.ascontiguousarray(rotation[:, :, i].T) for i in range(3)]
        self._scene_cell = self.a[self.scene_pairs] * len(scene) + k
        self._offset_by_axis = np.ascontiguousarray(self._box_offset.T)
        self._half_by_axis = np.ascontiguousarray(self._box_half.T)
        self._scene_radius = self.radius[self.a[self.scene_pairs]]
        self._chain_radius = (
            self.radius[self.a[self.chain_pairs]] + self.radius[self.b[self.chain_pairs]]
        )

    def lower_bounds(self, centres: np.ndarray) -> np.ndarray:
        """(..., n_pairs) bounds from the chain geometries' origins ``centres`` (..., ng, 3)."""
        lead = centres.shape[:-2]
        out = np.empty((*lead, len(self.a)))
        if len(self.scene_pairs):
            flat = centres.reshape(-1, 3)
            squared = None
            for axis, offset, half in zip(
                self._axes, self._offset_by_axis, self._half_by_axis, strict=True
            ):
                gap = (flat @ axis).reshape(*lead, -1)[..., self._scene_cell]
                gap -= offset
                np.abs(gap, out=gap)
                gap -= half
                np.maximum(gap, 0.0, out=gap)
                gap *= gap
                if squared is None:
                    squared = gap
                else:
                    squared += gap
            out[..., self.scene_pairs] = np.sqrt(squared) - self._scene_radius
        if len(self.chain_pairs):
            gap = centres[..., self.a[self.chain_pairs], :]
            gap -= centres[..., self.b[self.chain_pairs], :]
            squared = np.einsum("...i,...i->...", gap, gap)
            out[..., self.chain_pairs] = np.sqrt(squared) - self._chain_radius
        return out
