"""Whether any robot within Table I's limits could have kept clear of a crowd: the oracle
that decides which pedestrian encounters the bench counts.

The question is answered for a robot more capable than the real one, so that an encounter
is set aside only when no robot could have avoided it. The robot is the base alone, posed:

- against the people, the base's own collision spheres (those the simulator's contact check
  tests against a person's cylinder); against the walls and the furniture, the base's own box
  (those the simulator tests against the scene). The arm is left out: it only adds to the
  body;
- it translates in any direction at Table I's pick speed and turns at Table I's angular
  speed, both from a standstill, with no acceleration bound and no reaction time;
- its heading is one of ``HEADINGS`` bins over a half turn (the base is symmetric under a
  half turn). A bin counts as free for the walls where the box fits at *some* of its
  sampled headings, and for a person where the spheres keep clear at *some* of them; a turn
  to the next bin is taken at once when the angular speed has covered a bin's width, and
  what the body sweeps between two bins is not checked;
- every cell's test errs a half cell's diagonal in its favour (the box shrunk by it, the
  people's reach short by it).

The people move as the simulator moves them (``services.sim.pedestrians``): along their
waypoints at their speed, then standing. The set of poses (x, y, heading bin) reachable
without touching a person is carried forward in time on a grid (each step dilated by the
distance and the turn the robot covers, then cut by the free poses at the step's end); the
encounter is avoidable when the set is not empty once every person stands still, where the
robot can then wait. A pose that touches a person only between two steps is missed, also in
the robot's favour.

Before this oracle posed the base, it used the largest disc the base's spheres cover at
every heading (0.52 m, against the box's 0.62 m half diagonal and the spheres' 0.71 m reach):
it counted encounters that only a body the base's corners could not follow escapes, and the
robots that "avoided" them drove 4-33 cm into the walls.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy import ndimage

from services.core.clearance_grid import ClearanceGrid
from services.core.robot_model import RobotModel
from services.core.table1 import TABLE_I
from services.mpc.box_clearance import base_box
from services.mpc.detour import base_body
from services.sim.world import World

__all__ = ["Avoidability", "avoidability"]

CELL = 0.03  # m, the grid's resolution
HEADINGS = 16  # heading bins over a half turn: 11.25 degrees each
SAMPLES = 3  # headings sampled within a bin
STEP_CELLS = 2  # the cells the robot covers in a step of the reachable set


@dataclass(frozen=True)
class Avoidability:
    """The oracle's answer: ``avoidable``, and the time (s) by which every pose the robot
    could reach touched a person (``None`` when avoidable)."""

    avoidable: bool
    trapped_at: float | None
    # a pose (x, y in m, heading in rad) the robot could be in at the end, where avoidable
    refuge: np.ndarray | None = None


def _bin_headings(k: int) -> np.ndarray:
    """The headings (rad) sampled within bin ``k`` of ``HEADINGS`` over a half turn."""
    width = np.pi / HEADINGS
    return (k - 0.5 + (np.arange(SAMPLES) + 0.5) / SAMPLES) * width


def _box_mask(half: np.ndarray, heading: float, cell: float) -> np.ndarray:
    """The cells (2k + 1 square) about a centre cell that the box of ``half`` extents (m)
    covers at ``heading`` (rad), its cells' centres in it."""
    k = int(np.ceil(np.hypot(*half) / cell))
    dx, dy = np.mgrid[-k : k + 1, -k : k + 1] * cell
    c, s = np.cos(heading), np.sin(heading)
    along, across = c * dx + s * dy, -s * dx + c * dy
    return (np.abs(along) <= half[0]) & (np.abs(across) <= half[1])


@lru_cache(maxsize=8)
def _person_stamps(
    centres: tuple[tuple[float, float], ...], radii: tuple[float, ...], reach: float, cell: float
) -> np.ndarray:
    """(HEADINGS, 2k + 1, 2k + 1): the base-centre cells about a person's cell where the
    base's spheres (``centres``, ``radii`` in m, base frame) come within ``reach`` (m, the
    person's radius less the half-cell slack) of the person at every sampled heading of the
    bin (a cell is free in a bin where some heading keeps clear)."""
    c_arr, r_arr = np.asarray(centres), np.asarray(radii)
    k = int(np.ceil((np.hypot(*c_arr.T).max() + r_arr.max() + reach) / cell)) + 1
    da, db = np.mgrid[-k : k + 1, -k : k + 1] * cell
    out = np.ones((HEADINGS, 2 * k + 1, 2 * k + 1), bool)
    for b in range(HEADINGS):
        for heading in _bin_headings(b):
            c, s = np.cos(heading), np.sin(heading)
            hit = np.zeros(da.shape, bool)
            for (ox, oy), r in zip(c_arr, r_arr, strict=True):
                hit |= np.hypot(da + c * ox - s * oy, db + s * ox + c * oy) < r + reach
            out[b] &= hit
    return out


def avoidability(
    world: World,
    robot: RobotModel,
    base: np.ndarray,
    until: float,
    speed: float = TABLE_I.linear_pick,
    angular: float = TABLE_I.angular,
) -> Avoidability:
    """Could the base, starting at ``base`` (x, y in m, heading in rad) and moving at up to
    ``speed`` (m/s) and ``angular`` (rad/s), keep clear of ``world``'s pedestrians until they
    all stand still, or for ``until`` (s)? ``world`` is not changed."""
    base = np.asarray(base, float)
    slack = CELL * np.sqrt(0.5)
    grid = ClearanceGrid.of_scene(world.scene, world.poses, world.joints, CELL)
    blocked = grid.clearance <= 0.0
    half = np.maximum(base_box(robot) - slack, 0.0)
    static = np.zeros((HEADINGS, *grid.shape), bool)
    for b in range(HEADINGS):
        for heading in _bin_headings(b):
            static[b] |= ~ndimage.binary_dilation(blocked, structure=_box_mask(half, heading, CELL))
    start = grid.index(base[:2])
    start_bin = int(np.rint(np.mod(base[2], np.pi) / (np.pi / HEADINGS))) % HEADINGS
    static[start_bin][start] = True  # the robot stands where it starts
    body = base_body(robot)
    gx, gy = grid.centres()
    x0, y0 = gx[0, 0], gy[0, 0]
    people = copy.deepcopy(list(world.pedestrians.values()))
    stamps = {
        r: _person_stamps(tuple(map(tuple, body.centres)), tuple(body.radii), r - slack, CELL)
        for r in {p.radius for p in people}
    }

    def free_at() -> np.ndarray:
        free = static.copy()
        for p in people:
            stamp = stamps[p.radius]
            k = stamp.shape[1] // 2
            ci = int(np.floor((p.position[0] - x0) / CELL + 0.5)) - k
            cj = int(np.floor((p.position[1] - y0) / CELL + 0.5)) - k
            a0, b0 = max(ci, 0), max(cj, 0)
            a1 = min(ci + stamp.shape[1], grid.shape[0])
            b1 = min(cj + stamp.shape[2], grid.shape[1])
            if a0 < a1 and b0 < b1:
                free[:, a0:a1, b0:b1] &= ~stamp[:, a0 - ci : a1 - ci, b0 - cj : b1 - cj]
        return free

    step = STEP_CELLS * CELL / speed  # s
    turn_every = max(1, int(np.floor(np.pi / HEADINGS / (angular * step))))  # steps per bin
    k = STEP_CELLS
    disc = np.zeros((1, 2 * k + 1, 2 * k + 1), bool)
    # a step's reach, half a cell in the robot's favour
    disc[0] = np.hypot(*np.mgrid[-k : k + 1, -k : k + 1]) <= k + 0.5
    reached = np.zeros_like(static)
    reached[start_bin][start] = True
    reached &= free_at()
    t, n = 0.0, 0
    while True:
        if not reached.any():
            return Avoidability(False, t)
        if t >= until or all(not p.waypoints and not np.any(p.velocity) for p in people):
            b, i, j = (int(v[0]) for v in np.nonzero(reached))
            return Avoidability(True, None, np.array([gx[i, j], gy[i, j], b * np.pi / HEADINGS]))
        for p in people:
            p.step(step)
        t, n = t + step, n + 1
        grown = ndimage.binary_dilation(reached, structure=disc)
        if n % turn_every == 0:  # a bin's turn either way (a half turn wraps round)
            grown |= np.roll(reached, 1, axis=0) | np.roll(reached, -1, axis=0)
        reached = grown & free_at()
