"""How far the base's own box would be from the walls and the furniture, with its centre at
each cell of the floor's clearance grid and a given heading.

For a convex body R and an obstacle set O, the distance between R placed at c and O is the
distance from c to the Minkowski sum O + (-R). On the grid that is the distance transform of
the obstacle cells dilated by the box's cells at that heading (the box is symmetric, so
-R = R). The box is grown by half a cell's diagonal, so that quantization errs towards the
obstacle; the field is computed once per heading bin and kept for the action.
"""

from __future__ import annotations

import coal
import numpy as np
from scipy import ndimage

from services.core.clearance_grid import ClearanceGrid
from services.core.robot_model import RobotModel

__all__ = ["BoxClearance", "base_box"]

HEADING_BIN = 0.05  # rad: the box's corner (0.62 m out) moves 3 cm within a bin


def base_box(robot: RobotModel) -> np.ndarray:
    """Half the extents (m, x and y in the base frame) of the base link's collision box, which
    the simulator checks against the scene."""
    for obj in robot.geom.geometryObjects:
        if obj.name.startswith("base_link") and isinstance(obj.geometry, coal.Box):
            offset = obj.placement.translation[:2]
            if np.any(np.abs(offset) > 1e-9):
                raise ValueError(f"the base box {obj.name} is off the base's centre: {offset}")
            return np.asarray(obj.geometry.halfSide[:2], float).copy()
    raise ValueError(f"{robot.urdf}: no collision box on base_link")


def _bins(heading):
    """The heading bin(s) of ``heading`` (rad, a float or an array): the box is symmetric,
    so headings a half turn apart share one."""
    return np.rint(np.mod(heading, np.pi) / HEADING_BIN).astype(int)


class BoxClearance:
    """``at(heading)[i, j]`` (m): the distance from the base's box, centred on cell (i, j) of
    ``grid`` and turned by ``heading`` (rad), to the nearest obstacle (0 where they overlap)."""

    def __init__(self, grid: ClearanceGrid, half_extents: np.ndarray) -> None:
        self.grid = grid
        self.half = np.asarray(half_extents, float)
        self._fields: dict[int, np.ndarray] = {}
        self._blocked = grid.clearance <= 0.0

    def at(self, heading: float) -> np.ndarray:
        """The field for ``heading`` (rad), from its bin's (computed at the first ask)."""
        key = int(_bins(heading))
        if key not in self._fields:
            self._fields[key] = self._field(key * HEADING_BIN)
        return self._fields[key]

    def at_points(self, points: np.ndarray) -> np.ndarray:
        """The field at each of ``points`` (k, 3: x, y, heading): the box's clearance there."""
        points = np.asarray(points, float)
        i, j = self.grid.cells(points).T
        keys = _bins(points[:, 2])
        out = np.empty(len(points))
        for key in np.unique(keys):  # a reference turns through a few bins
            at = keys == key
            out[at] = self.at(key * HEADING_BIN)[i[at], j[at]]
        return out

    def _field(self, heading: float) -> np.ndarray:
        cell = self.grid.cell
        grown = self.half + cell * np.sqrt(0.5)
        k = int(np.ceil(np.hypot(*grown) / cell))
        dx, dy = np.mgrid[-k : k + 1, -k : k + 1] * cell
        c, s = np.cos(heading), np.sin(heading)
        along, across = c * dx + s * dy, -s * dx + c * dy  # the offsets in the box's frame
        box = (np.abs(along) <= grown[0]) & (np.abs(across) <= grown[1])
        covered = ndimage.binary_dilation(self._blocked, structure=box)
        return ndimage.distance_transform_edt(~covered) * cell
