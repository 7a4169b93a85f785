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
        # the scene shapes' rotations side by side (3 x 3S): c @ [R_1 ... R_S] is R_s^T c for
        # every shape s at once; per scene pair, its (chain geometry, scene shape)
        self._all_axes = rotation.transpose(1, 0, 2).reshape(3, -1)
        self._scene_geom, self._scene_shape = self.a[self.scene_pairs], k
        self._scene_radius = self.radius[self.a[self.scene_pairs]]
        self._chain_radius = (
            self.radius[self.a[self.chain_pairs]] + self.radius[self.b[self.chain_pairs]]
        )

    def lower_bounds(self, centres: np.ndarray) -> np.ndarray:
        """(..., n_pairs) bounds from the chain geometries' origins ``centres`` (..., ng, 3)."""
        lead = centres.shape[:-2]
        out = np.empty((*lead, len(self.a)))
        if len(self.scene_pairs):
            # every chain origin in every box's frame in one product, then the pairs' own
            ng, ns = centres.shape[-2], self._all_axes.shape[1] // 3
            local = (centres.reshape(-1, 3) @ self._all_axes).reshape(*lead, ng, ns, 3)
            local = local[..., self._scene_geom, self._scene_shape, :]
            local -= self._box_offset  # in place: these arrays are a trajectory's, not a point's
            np.abs(local, out=local)
            local -= self._box_half
            np.maximum(local, 0.0, out=local)
            squared = np.einsum("...i,...i->...", local, local)
            out[..., self.scene_pairs] = np.sqrt(squared) - self._scene_radius
        if len(self.chain_pairs):
            gap = centres[..., self.a[self.chain_pairs], :]
            gap -= centres[..., self.b[self.chain_pairs], :]
            squared = np.einsum("...i,...i->...", gap, gap)
            out[..., self.chain_pairs] = np.sqrt(squared) - self._chain_radius
        return out
