"""Where a carried object may be put down: the compartments of a container and what already
stands in each."""

from __future__ import annotations

import numpy as np

from services.core.scene import load_scene
from services.motion_planner.placements import Occupant, placement_candidates


def _local(obj, spots):
    return [obj.pose.actInv(p.translation) for p in spots]


def test_what_stands_on_a_shelf_leaves_the_compartment_below_it_free():
    """Two boxes on the cabinet's shelf: the floor below them is free. Occupancy was told in
    the plan only (xy), so the boxes above took every spot below (generated household 26:
    "no free placement on cabinet" with its bottom empty)."""
    scene = load_scene("household")
    cabinet = scene.objects["cabinet"]
    shelf = cabinet.container.surfaces[0].height
    frame = cabinet.container_frame(cabinet.pose, {})
    on_shelf = [
        Occupant(frame.act(np.array([0.0, y, shelf + 0.05])), 0.078) for y in (-0.2, 0.0, 0.2)
    ]
    free = placement_candidates(cabinet, cabinet.pose, {}, 0.05, 0.078, np.zeros(3), [], limit=100)
    spots = placement_candidates(
        cabinet, cabinet.pose, {}, 0.05, 0.078, np.zeros(3), on_shelf, limit=100
    )
    below = [p for p in _local(cabinet, spots) if p[2] < shelf]
    assert below and len(below) == len([p for p in _local(cabinet, free) if p[2] < shelf])
    # and on the shelf itself they still keep the others' room
    assert all(
        min(np.linalg.norm(p[:2] - cabinet.pose.actInv(o.centre)[:2]) for o in on_shelf) >= 0.196
        for p in _local(cabinet, spots)
        if p[2] > shelf
    )


def test_a_can_taller_than_a_drawers_walls_has_places_in_it():
    """A drawer is open at the top: its rim (0.16 m above its floor) closes over nothing, so
    a can 0.12 m tall, which wanted 5 cm of room above it, fits (generated households 21, 23,
    30, 36, 37: "no free placement on drawer_unit")."""
    scene = load_scene("kitchen")
    chest = scene.objects["drawer_unit"]
    out = {"drawer_joint": 0.38}
    spots = placement_candidates(chest, chest.pose, out, 0.06, 0.04, np.zeros(3), [])
    assert spots
    assert all(chest.contains(p.translation, chest.pose, out) for p in spots)
    # a cabinet's compartments are closed above: a box too tall for the one under the shelf,
    # with the hand's 5 cm, goes on the shelf only
    cabinet = scene.objects["cabinet"]
    c = cabinet.container
    shelf, floor, top = c.surfaces[0].height, float(c.min[2]), float(c.max[2])
    assert top - shelf > shelf - floor
    tall = (shelf - floor - 0.05) / 2 + 0.002
    spots = placement_candidates(cabinet, cabinet.pose, {}, tall, 0.04, np.zeros(3), [])
    assert spots and all(p[2] > shelf for p in _local(cabinet, spots))


def test_a_box_goes_beside_a_can_in_a_drawer_keeping_4_cm_between_their_footprints():
    """Each footprint's own radius: a can (4 cm) in the drawer leaves room for a box
    (7.8 cm) beside it. Both were given the carried box's, so the can took the drawer
    (generated household 31: "no free placement on drawer_unit")."""
    scene = load_scene("kitchen")
    chest = scene.objects["drawer_unit"]
    out = {"drawer_joint": 0.38}
    frame = chest.container_frame(chest.pose, out)
    c = chest.container
    can = Occupant(frame.act(np.array([(c.min[0] + c.max[0]) / 2, 0.06, c.min[2] + 0.06])), 0.04)
    spots = placement_candidates(chest, chest.pose, out, 0.05, 0.078, np.zeros(3), [can])
    assert spots
    gaps = [np.linalg.norm(p.translation[:2] - can.centre[:2]) - 0.078 - 0.04 for p in spots]
    assert min(gaps) >= 0.04 - 1e-9
