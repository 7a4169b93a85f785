"""The floor's clearance grid: every footprint blocks the cells it covers, however thin."""

from __future__ import annotations

import numpy as np
import pytest

from services.core.clearance_grid import ClearanceGrid
from services.core.scene import load_scene


@pytest.mark.parametrize("cell", [0.03, 0.05, 0.08])
def test_an_open_door_blocks_the_floor_however_fine_the_grid(cell):
    """An open door is a panel 2 cm thick: between two rows of cell centres it blocked no
    cell, and the generator's check of standing room read 0.11 m of clearance where the
    base's spheres are 0.3 m into it (generated household 35)."""
    scene = load_scene("household")
    cabinet = scene.objects["cabinet"]
    joints = {"cabinet": {cabinet.articulated.joint: cabinet.articulated.open}}
    grid = ClearanceGrid.of_scene(scene, {}, joints, cell)
    opened = joints["cabinet"]
    door = [s for s in cabinet.shapes(cabinet.pose, opened) if s.link == "door"]
    assert door
    for shape in door:
        centre = shape.placement.translation
        for offset in np.linspace(-0.35, 0.35, 15):  # along the panel, in the plane
            along = shape.placement.rotation[:, 1] * offset
            point = centre + along
            assert grid.clearance_at(point[None, :2])[0] <= cell, (offset, point)
