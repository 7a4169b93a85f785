"""Whether any robot within Table I's limits could have kept clear of a crowd: the oracle
that decides which pedestrian encounters the bench counts.

The question is answered for a robot more capable than the real one, so that an encounter
is set aside only when no robot could have avoided it:

- its body is the largest disc about the base's centre that the base's own collision
  spheres cover at every heading (the arm and the base's corners only add to it);
- it moves in any direction at Table I's pick speed from a standstill, with no acceleration
  bound and no reaction time;
- it may go anywhere in the room that the disc fits between the walls and the furniture
  (the scene's footprints at the start's joint values), half a grid cell in its favour.

The people move as the simulator moves them (``services.sim.pedestrians``): along their
waypoints at their speed, then standing. The set of disc centres reachable without touching
a person is carried forward in time on a grid (each step dilated by the distance the robot
covers, then cut by the free space at the step's end); the encounter is avoidable when the
set is not empty once every person stands still, where the robot can then wait. A disc
position that touches a person only between two steps is missed, also in the robot's
favour: the steps are 20 ms, in which nobody moves more than 1.6 cm.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from services.core.clearance_grid import ClearanceGrid
from services.core.robot_model import RobotModel
from services.core.table1 import TABLE_I
from services.mpc.detouring import base_body
from services.sim.world import World

__all__ = ["Avoidability", "avoidability", "inscribed_base_radius"]

CELL = 0.02  # m, the grid's resolution
STEP = 0.02  # s, the time step of the reachable set


@dataclass(frozen=True)
class Avoidability:
    """The oracle's answer: ``avoidable``, and the time (s) by which every position the robot
    could reach touched a person (``None`` when avoidable)."""

    avoidable: bool
    trapped_at: float | None
    disc_radius: float  # m


def inscribed_base_radius(robot: RobotModel) -> float:
    """The radius (m) of the largest disc about the base's centre that the base's spheres
    cover in the plane, whatever the heading."""
    return float(base_body(robot).inscribed.radii[0])


def avoidability(
    world: World,
    robot: RobotModel,
    base: np.ndarray,
    until: float,
    speed: float = TABLE_I.linear_pick,
) -> Avoidability:
    """Could a disc the size of :func:`inscribed_base_radius` starting at ``base`` (x, y in
    m) and moving at up to ``speed`` (m/s) keep clear of ``world``'s pedestrians until they
    all stand still, or for ``until`` (s)? ``world`` is not changed."""
    rho = inscribed_base_radius(robot)
    grid = ClearanceGrid.of_scene(world.scene, world.poses, world.joints, CELL)
    start = grid.index(np.asarray(base))
    # the robot stands at its start, however near the grid puts that to the furniture
    free_static = grid.clearance >= min(rho - CELL / 2, grid.clearance[start])
    gx, gy = grid.centres()
    shape = grid.shape
    people = copy.deepcopy(list(world.pedestrians.values()))

    def free_at() -> np.ndarray:
        free = free_static.copy()
        for p in people:
            free &= np.hypot(gx - p.position[0], gy - p.position[1]) >= rho + p.radius - CELL / 2
        return free

    reached = np.zeros(shape, bool)
    reached[start] = True
    reached &= free_at()
    steps_per_cell = speed * STEP / CELL
    k = int(np.ceil(steps_per_cell))
    disc = np.hypot(*np.mgrid[-k : k + 1, -k : k + 1]) <= steps_per_cell + 0.5
    t = 0.0
    while True:
        if not reached.any():
            return Avoidability(False, t, rho)
        if t >= until or all(not p.waypoints and not np.any(p.velocity) for p in people):
            return Avoidability(True, None, rho)
        for p in people:
            p.step(STEP)
        t += STEP
        reached = ndimage.binary_dilation(reached, structure=disc) & free_at()
