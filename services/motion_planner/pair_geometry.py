"""The collision model's pairs as one pinocchio GeometryModel, so that a configuration's
distances are computed in one call.

The model holds the chain's geometries (robot, base spheres, what the chain carries), the
scene's shapes attached to the world, and one collision pair per pair of the collision model,
in its order. For a configuration, the pairs the broadphase keeps are switched on and
pinocchio's ``computeDistances`` asks coal for each of them in C++: the same coal query as a
call per pair from Python, without the 5-10 us of Python around each (a plan makes about 40 000
such queries).
"""

from __future__ import annotations

from itertools import islice

import coal
import numpy as np
import pinocchio as pin

from services.core.collision import DistanceResult, distance_result, unit_normals
from services.core.scene import CollisionShape

__all__ = ["PairGeometry"]


class PairGeometry:
    """Pairs (a, b) of chain geometry ids ``a`` and chain geometry ids or -1 - scene indices
    ``b`` of a chain (its pinocchio ``model`` and ``chain`` geometry) and a ``scene``."""

    def __init__(
        self,
        model: pin.Model,
        chain: pin.GeometryModel,
        scene: list[CollisionShape],
        a: np.ndarray,
        b: np.ndarray,
    ) -> None:
        self.model = model
        self.chain_count = len(chain.geometryObjects)
        geometry = chain.copy()
        for k, shape in enumerate(scene):
            geometry.addGeometryObject(
                pin.GeometryObject(f"scene_{k}", 0, 0, shape.placement, shape.shape)
            )
        self.first = np.asarray(a, dtype=int)
        self.second = np.where(np.asarray(b) >= 0, b, self.chain_count - 1 - np.asarray(b))
        for first, second in zip(self.first, self.second, strict=True):
            geometry.addCollisionPair(pin.CollisionPair(int(first), int(second)))
        self.geometry = geometry
        self.data = pin.GeometryData(geometry)
        for request in self.data.distanceRequests:
            request.enable_signed_distance = True
            # pinocchio warm-starts GJK from the pair's last query; coal's default guess
            # makes a distance independent of what was asked before (plans repeat exactly)
            request.gjk_initial_guess = coal.GJKInitialGuess.DefaultGuess
        # the results' Python proxies, made once: they read the C++ results in place, at a
        # sixth of the cost of indexing the vector anew on every read
        self._results = list(self.data.distanceResults)
        count = len(geometry.geometryObjects)
        self._mask = np.zeros((count, count), dtype=bool)

    def place(self, data: pin.Data) -> None:
        """Move the chain's geometries to the joint placements of ``data`` (after a forward
        pass of the chain's model)."""
        pin.updateGeometryPlacements(self.model, data, self.geometry, self.data)

    def centres(self) -> np.ndarray:
        """(n_chain, 3) the world origins of the chain's geometries at the last placement (m)."""
        return np.array([m.translation for m in islice(self.data.oMg, self.chain_count)])

    def compute(self, pairs: np.ndarray) -> None:
        """Signed distances of ``pairs`` (indices) at the last placement; the others are left
        as they were."""
        mask = self._mask
        mask[:] = False
        mask[self.first[pairs], self.second[pairs]] = True
        mask[self.second[pairs], self.first[pairs]] = True
        self.data.setActiveCollisionPairs(self.geometry, mask, True)
        pin.computeDistances(self.geometry, self.data)

    def distance(self, pair: int) -> float:
        """Pair ``pair``'s signed distance (m) from the last :meth:`compute` that included it."""
        return self._results[pair].min_distance

    def distances(self, pairs: np.ndarray) -> np.ndarray:
        """The signed distances (m) of ``pairs`` from the last :meth:`compute` that included
        them."""
        results = self._results
        return np.array([results[i].min_distance for i in pairs.tolist()])

    def witnesses(
        self, pairs: np.ndarray, within: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Of ``pairs`` (k indices), from the last :meth:`compute` that included them, those
        whose signed distance is at most ``within`` (k,) m: their indices, distances (m), the
        witness points on a and on b (world, m) and the unit normals from b towards a, as
        :meth:`result` gives them one by one."""
        results = [self._results[i] for i in pairs.tolist()]
        distances = np.array([r.min_distance for r in results])
        keep = distances <= within
        results = [r for r, k in zip(results, keep.tolist(), strict=True) if k]
        on_a = np.array([r.getNearestPoint1() for r in results]).reshape(-1, 3)
        on_b = np.array([r.getNearestPoint2() for r in results]).reshape(-1, 3)
        normals = -np.array([r.normal for r in results]).reshape(-1, 3)  # coal's: a to b
        return pairs[keep], distances[keep], on_a, on_b, unit_normals(normals, on_a - on_b)

    def result(self, pair: int) -> DistanceResult:
        """Pair ``pair``'s distance with witness points and normal (from b towards a)."""
        return distance_result(self._results[pair])
