"""Where a carried object can go: placements on a support's top or a container's shelves."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import pinocchio as pin

from services.core.grasp_kinds import opens_up
from services.core.scene import Container, SceneObject

__all__ = ["Occupant", "placement_candidates"]

RELEASE_HEIGHT = 0.015  # m above the surface (beyond the 1 cm margin); it settles when released
SEPARATION = 0.04  # m between the footprints of a placed object and another's
# m above an object in a compartment for the hand that brings it in from the side
HAND_HEADROOM = 0.05


class Occupant(NamedTuple):
    """Another object where a place may go: its centre (world, m) and the radius of its
    footprint (m)."""

    centre: np.ndarray
    radius: float


def placement_candidates(
    target: SceneObject,
    target_pose: pin.SE3,
    target_joints: dict[str, float],
    half_height: float,
    radius: float,
    toward: np.ndarray,
    occupied: list[Occupant],
    spacing: float = 0.08,
    edge: float = 0.06,
    limit: int = 8,
) -> list[pin.SE3]:
    """Upright poses of the object's centre on ``target``, nearest to ``toward`` first.

    Points keep ``radius + edge`` from the surface's edges and 4 cm between their footprint
    and those of the ``occupied`` that stand in the same compartment: between its floor and
    the shelf or top over it.
    """
    # (frame, floor height, min, max, headroom): a container's regions are in its own frame
    # (a drawer's box)
    regions: list[tuple[pin.SE3, float, np.ndarray, np.ndarray, float]] = []
    if target.support is not None:
        s = target.support
        regions.append((target_pose, s.height, s.min, s.max, np.inf))
    if target.container is not None:
        c = target.container
        frame = target.container_frame(target_pose, target_joints)
        floors = [(float(c.min[2]), c.min[:2], c.max[:2])]
        floors += [(shelf.height, shelf.min, shelf.max) for shelf in c.surfaces]
        regions += [(frame, h, lo, hi, _headroom(c, h)) for h, lo, hi in floors]
    out: list[tuple[float, pin.SE3]] = []
    margin = radius + edge
    for frame, height, lo, hi, headroom in regions:
        if target.support is None and headroom < 2 * half_height + HAND_HEADROOM:
            continue
        floor = float(frame.act(np.array([0.0, 0.0, height]))[2])
        beside = [o for o in occupied if floor - 0.01 <= o.centre[2] <= floor + headroom]
        xs = np.arange(lo[0] + margin, hi[0] - margin + 1e-9, spacing)
        ys = np.arange(lo[1] + margin, hi[1] - margin + 1e-9, spacing)
        if xs.size == 0 or ys.size == 0:
            xs, ys = np.array([(lo[0] + hi[0]) / 2]), np.array([(lo[1] + hi[1]) / 2])
        yaw = pin.rpy.matrixToRpy(frame.rotation)[2]
        for x in xs:
            for y in ys:
                world = frame.act(np.array([x, y, height + half_height + RELEASE_HEIGHT]))
                if any(
                    np.linalg.norm(world[:2] - o.centre[:2]) < radius + o.radius + SEPARATION
                    for o in beside
                ):
                    continue
                pose = pin.SE3(pin.rpy.rpyToMatrix(0, 0, yaw), world)
                out.append((float(np.linalg.norm(world[:2] - toward[:2])), pose))
    out.sort(key=lambda item: item[0])
    return [pose for _, pose in out[:limit]]


def _headroom(container: Container, height: float) -> float:
    """Room (m) above a compartment's floor at ``height``, up to the shelf over it or the
    container's top. A container open at the top (a drawer, a bin) has no top: its rim
    closes over nothing (a can stands taller than a drawer's walls; the chest's top, the
    geometry over a shut drawer, is the collision check's), so only a shelf above limits it."""
    above = [h for h in container.surface_heights if h > height]
    if not opens_up(container.opening):
        above.append(float(container.max[2]))
    return min(above, default=np.inf) - height
