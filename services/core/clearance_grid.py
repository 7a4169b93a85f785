"""The floor's clearance on a grid: how far each point is from the nearest wall, piece of
furniture or room bound, from the scene's own footprints (``floor_plan``)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin
from scipy import ndimage

from services.core.floor_plan import floor_plan
from services.core.scene import Scene

__all__ = ["OBSTACLE_ROLES", "ClearanceGrid"]

OBSTACLE_ROLES = ("wall", "furniture", "articulated")  # movables stand on the furniture


@dataclass(frozen=True)
class ClearanceGrid:
    """``clearance[i, j]`` (m): the distance from the centre of cell (i, j), at
    ``origin + (i + 1/2, j + 1/2) cell``, to the nearest obstacle footprint or room bound
    (0 inside one). Exact to a cell: a cell that holds a footprint's centre or a point of its
    outline is blocked, however thin the footprint."""

    origin: np.ndarray  # (2,) m, the grid's lower corner
    cell: float  # m
    clearance: np.ndarray  # (nx, ny) m

    @classmethod
    def of_scene(
        cls,
        scene: Scene,
        poses: dict[str, pin.SE3],
        joints: dict[str, dict[str, float]],
        cell: float,
        margin: float = 0.5,
        roles: tuple[str, ...] = OBSTACLE_ROLES,
    ) -> ClearanceGrid:
        """The grid over the room and ``margin`` (m) beyond its bounds, with each object at
        ``poses`` and ``joints`` (the scene file's where missing), the footprints of
        ``roles`` and the room's bounds the obstacles."""
        origin = scene.bounds_min[:2] - margin
        shape = tuple(np.ceil((scene.bounds_max[:2] + margin - origin) / cell).astype(int))
        gx, gy = cls._centres(origin, cell, shape)
        blocked = np.zeros(shape, bool)

        def block_cells_of(points: np.ndarray) -> None:
            # the cells that hold the points: a footprint thinner than a cell (a door panel)
            # may hold no cell's centre
            ij = np.clip(((points - origin) / cell).astype(int), 0, np.array(shape) - 1)
            blocked[ij[:, 0], ij[:, 1]] = True

        for fp in floor_plan(scene, poses, joints).footprints:
            if fp.role not in roles:
                continue
            if fp.circle is not None:
                cx, cy, r = fp.circle
                blocked |= np.hypot(gx - cx, gy - cy) <= r
                block_cells_of(np.array([[cx, cy]]))
                continue
            poly = np.asarray(fp.polygon)
            inside = np.ones(shape, bool)
            for a, b in zip(poly, np.roll(poly, -1, axis=0), strict=True):  # counter-clockwise
                inside &= (b[0] - a[0]) * (gy - a[1]) - (b[1] - a[1]) * (gx - a[0]) >= 0
                steps = int(np.ceil(np.linalg.norm(b - a) / (cell / 2))) + 1
                block_cells_of(a + np.linspace(0.0, 1.0, steps)[:, None] * (b - a))
            blocked |= inside
        lo, hi = scene.bounds_min[:2], scene.bounds_max[:2]
        blocked |= (gx < lo[0]) | (gx > hi[0]) | (gy < lo[1]) | (gy > hi[1])
        return cls(origin, cell, ndimage.distance_transform_edt(~blocked) * cell)

    @staticmethod
    def _centres(origin: np.ndarray, cell: float, shape: tuple[int, ...]):
        xs = origin[0] + (np.arange(shape[0]) + 0.5) * cell
        ys = origin[1] + (np.arange(shape[1]) + 0.5) * cell
        return np.meshgrid(xs, ys, indexing="ij")

    @property
    def shape(self) -> tuple[int, int]:
        return self.clearance.shape  # type: ignore[return-value]

    def centres(self) -> tuple[np.ndarray, np.ndarray]:
        """The cells' centres (x, y), each (nx, ny) m."""
        return self._centres(self.origin, self.cell, self.shape)

    def cells(self, xy: np.ndarray) -> np.ndarray:
        """(..., 2) the cells that hold the points ``xy`` (..., 2+) (m), clipped to the grid."""
        xy = np.asarray(xy)[..., :2]
        return np.clip(((xy - self.origin) / self.cell).astype(int), 0, np.array(self.shape) - 1)

    def index(self, xy: np.ndarray) -> tuple[int, int]:
        """The cell that holds point ``xy`` (m), clipped to the grid."""
        ij = self.cells(xy)
        return int(ij[0]), int(ij[1])

    def clearance_at(self, points: np.ndarray) -> np.ndarray:
        """The clearance (m) of the cells that hold ``points`` (k, 2+) (m): :meth:`index` for
        many points at once."""
        ij = self.cells(points)
        return self.clearance[ij[:, 0], ij[:, 1]]
