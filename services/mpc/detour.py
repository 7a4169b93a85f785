"""A detour for the base around the people its reference walks into.

The real-time iteration is a local method: where the reference passes through a person's
predicted path, Eq. 5's barrier is flat inside its margin and the Gauss-Newton step pushes
the robot nowhere in particular (the encounters bench traced robots that stood still for
1.4 s while the prediction showed a 0.6 m overlap). Which side to pass on, or whether to back
off, is a discrete choice the QP cannot make. This module makes it by search, and the OCP
then tracks the detour instead of the reference's base path, its barriers refining it.

The search is over the base's centre (x, y) in time, on a grid about the robot, the heading
the reference's: the set of cells reachable from the robot's position at ``speed`` without
a base sphere coming within ``clearance`` of any person predicted at constant velocity
(Eq. 6), nor the centre nearer the furniture and walls than the reference and the start
come (``ClearanceGrid``), is carried forward stage by stage. The detour ends
at the reached cell nearest the reference's last stage and is traced back through the sets,
each stage's cell the reachable one nearest the reference there within a step of the next;
while a detour goes on, nearest the last tick's detour drawn a share of the way back to the
reference, so that the side it passes on holds from tick to tick.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from services.core.clearance_grid import ClearanceGrid

__all__ = ["BaseBody", "DetourSettings", "conflicts", "detour"]

MAX_STAMPS = 4096  # cached stamps (each a few hundred bytes); past it, the cache starts over


@dataclass(frozen=True)
class BaseBody:
    """The base's collision spheres in the plane: centres (n, 2) in the base frame and radii
    (n,), m."""

    centres: np.ndarray
    radii: np.ndarray
    # stamps by (heading, reach, cell), kept from tick to tick: a tick's search asks for
    # the same few headings as the last one, and computing them took a tenth of its time
    _stamps: dict[tuple[float, float, float], np.ndarray] = field(
        default_factory=dict, init=False, repr=False, compare=False
    )

    @cached_property
    def inscribed(self) -> BaseBody:
        """The largest disc about the base's centre that these spheres cover in the plane at
        every heading: a body that no turn can make larger."""
        radii = np.arange(0.0, 2.0, 1e-3)
        reach = np.inf
        for angle in np.linspace(0.0, 2 * np.pi, 720, endpoint=False):
            ray = np.outer(radii, [np.cos(angle), np.sin(angle)])
            inside = np.zeros(len(radii), bool)
            for centre, r in zip(self.centres, self.radii, strict=True):
                inside |= np.linalg.norm(ray - centre, axis=1) <= r
            outside = np.flatnonzero(~inside)
            reach = min(reach, radii[outside[0]] if outside.size else radii[-1])
        return BaseBody(np.zeros((1, 2)), np.array([reach]))

    def gaps(self, base: np.ndarray, heading: float | np.ndarray, people: np.ndarray):
        """The nearest sphere-to-person-surface distance (m) of a base at ``base`` (..., 2)
        with ``heading`` (rad, ...) to each person, people (..., count, 3: x, y, radius)
        broadcast against the base's leading axes: shape (..., count)."""
        heading = np.asarray(heading, float)[..., None]
        c, s = np.cos(heading), np.sin(heading)
        ox, oy = self.centres[:, 0], self.centres[:, 1]
        x = base[..., 0:1] + c * ox - s * oy  # (..., spheres)
        y = base[..., 1:2] + s * ox + c * oy
        px, py = people[..., None, :, 0], people[..., None, :, 1]  # (..., 1, count)
        d = np.hypot(x[..., :, None] - px, y[..., :, None] - py) - self.radii[:, None]
        return (d - people[..., None, :, 2]).min(axis=-2)

    def stamp(self, heading: float, reach: float, cell: float) -> np.ndarray:
        """The cells (2K + 1, 2K + 1) about a person's cell where a base centre with
        ``heading`` (rad) brings a sphere within ``reach`` (m, the person's radius and the
        clearance) of the person's centre, the person anywhere in its cell. Kept for the
        next ask (the caller rounds the heading)."""
        key = (heading, reach, cell)
        if key not in self._stamps:
            if len(self._stamps) >= MAX_STAMPS:
                self._stamps.clear()
            self._stamps[key] = self._stamp(heading, reach, cell)
        return self._stamps[key]

    def _stamp(self, heading: float, reach: float, cell: float) -> np.ndarray:
        slack = cell * np.sqrt(0.5)  # a person off its cell's centre
        k = int(np.ceil((np.hypot(*self.centres.T).max() + self.radii.max() + reach) / cell)) + 1
        da, db = np.mgrid[-k : k + 1, -k : k + 1] * cell
        c, s = np.cos(heading), np.sin(heading)
        out = np.zeros(da.shape, bool)
        for (ox, oy), r in zip(self.centres, self.radii, strict=True):
            out |= np.hypot(da + c * ox - s * oy, db + s * ox + c * oy) < r + reach + slack
        return out


@dataclass(frozen=True)
class DetourSettings:
    """How the detour is searched. Distances are from the base's centre (m)."""

    # from a base sphere to a person's surface on the detour: Eq. 5's margin
    clearance: float = 0.15
    tight_clearance: float = 0.03  # a second search, when the first finds no way
    # the reference counts as walking into a person where a sphere passes nearer than this
    trigger: float = 0.05
    rejoined: float = 0.1  # a detour ends once the base is this near its reference again
    # each tick's detour keeps to the last one, drawn this share of the way to the reference:
    # the side it passes on holds, and once the way is free it rejoins within about 1 s
    rejoin_share: float = 0.2
    # the centre to the nearest footprint, or as near as the start or the reference comes,
    # but never nearer than ``furniture_floor``: the base is 0.79 m wide
    furniture: float = 0.45
    furniture_floor: float = 0.4
    cell: float = 0.08  # m
    # search steps of 0.15 s at the MPC's 0.05 s stages: a step's reach is about a cell
    stages_per_step: int = 3
    speed_fraction: float = 0.7  # of the action's speed limit: room for the acceleration


def conflicts(base_ref: np.ndarray, people: np.ndarray, body: BaseBody, trigger: float) -> bool:
    """Does the reference's base path (K, 3: x, y, heading) bring a base sphere within
    ``trigger`` (m) of a person's surface, people (K, count, 3) predicted as x, y, radius
    per stage?"""
    return bool(body.gaps(base_ref[:, :2], base_ref[:, 2], people).min() < trigger)


def detour(
    start: np.ndarray,
    base_ref: np.ndarray,
    people: np.ndarray,
    dt: float,
    speed: float,
    grid: ClearanceGrid,
    body: BaseBody,
    settings: DetourSettings,
    previous: np.ndarray | None = None,
) -> np.ndarray:
    """A base path (K, 2) from ``start`` (m) on which the base, at the reference's headings,
    keeps ``settings.clearance`` (or, failing that, ``tight_clearance``) from every
    predicted person (K, count, 3) at every stage, at up to ``speed * speed_fraction``
    (m/s), stages ``dt`` (s) apart, ending as near the reference ``base_ref`` (K, 3: x, y,
    heading) as it can. Where neither clearance leaves a way through the whole horizon, a
    third search for the disc the base covers at any heading (the OCP then turns the base as
    the barriers need); failing all, the path that keeps clear longest, and then stands.

    ``previous``: the last tick's detour, shifted to this tick's stages. The search then
    keeps to it where it can, so that a tie between passing left and right is not decided
    afresh each tick (a detour that flipped sides from tick to tick led the robot into the
    person); and where no search gets a step ahead, it is kept."""
    best, lasted, through = None, -1, None
    searches = [
        (body, settings.clearance),
        (body, settings.tight_clearance),
        (body.inscribed, settings.tight_clearance),
    ]
    for shape, clearance in searches:
        path, survived = _search(
            start, base_ref, people, dt, speed, grid, shape, settings, clearance, previous
        )
        if survived == len(base_ref) - 1:
            # through the horizon: done if it ends at the reference, else a tighter search
            # may end nearer (a person standing by the goal)
            short = float(np.linalg.norm(path[-1] - base_ref[-1, :2]))
            if through is None or short < through[1] - settings.cell:
                through = (path, short)
            if short <= settings.rejoined + settings.cell:
                break
        elif through is None and survived > lasted:
            best, lasted = path, survived
    if through is not None:
        return through[0]
    if lasted <= 0 and previous is not None:
        return previous
    return best


def _search(
    start: np.ndarray,
    base_ref: np.ndarray,
    people: np.ndarray,
    dt: float,
    speed: float,
    grid: ClearanceGrid,
    body: BaseBody,
    s: DetourSettings,
    clearance: float,
    previous: np.ndarray | None,
) -> tuple[np.ndarray, int]:
    """One search at ``clearance`` (m): the path (K, 2), and the last stage up to which some
    cell stayed clear (K - 1: the whole horizon); the path holds still after it."""
    n_stages = len(base_ref)
    steps = list(range(0, n_stages, s.stages_per_step))
    if steps[-1] != n_stages - 1:
        steps.append(n_stages - 1)
    reach = speed * s.speed_fraction * dt * s.stages_per_step  # m per search step
    span = reach * len(steps) + s.cell
    # the window the robot can reach within the horizon, cut from the clearance grid
    lo = np.maximum(np.array(grid.index(start - span)), 0)
    hi = np.minimum(np.array(grid.index(start + span)) + 1, np.array(grid.shape))
    gx, gy = (c[lo[0] : hi[0], lo[1] : hi[1]] for c in grid.centres())
    walls = grid.clearance[lo[0] : hi[0], lo[1] : hi[1]]
    i0, j0 = np.array(grid.index(start)) - lo
    along = float(grid.clearance_at(base_ref).min())
    free_static = walls >= max(s.furniture_floor, min(s.furniture, walls[i0, j0], along))
    if not free_static[i0, j0]:
        # pushed nearer a wall than a detour goes: the search starts at the nearest cell
        # where one may (the path still starts at the robot)
        ii, jj = np.nonzero(free_static)
        if ii.size == 0:
            return np.tile(start[:2], (n_stages, 1)), 0
        nearest = int(np.argmin((ii - i0) ** 2 + (jj - j0) ** 2))
        i0, j0 = ii[nearest], jj[nearest]
    k = int(np.ceil(reach / s.cell))
    disc = np.hypot(*np.mgrid[-k : k + 1, -k : k + 1]) * s.cell <= reach + s.cell / 2
    reached = [np.zeros(walls.shape, bool)]
    reached[0][i0, j0] = True
    for stage in steps[1:]:
        free = free_static.copy()
        heading = round(float(base_ref[stage, 2]), 2)  # the stamp within 0.005 rad
        for px, py, pr in people[stage]:
            if abs(px - start[0]) > span + 2.0 or abs(py - start[1]) > span + 2.0:
                continue  # out of reach this horizon (an unused slot is 1 km away)
            stamp = body.stamp(heading, float(pr) + clearance, s.cell)
            _stamp(free, stamp, (px - gx[0, 0]) / s.cell, (py - gy[0, 0]) / s.cell)
        grown = _grown(reached[-1], disc) & free
        if not grown.any():
            break
        reached.append(grown)
    survived = steps[len(reached) - 1]
    # back from the end: the reachable cell nearest the reference, within a step of the next
    cells = np.empty((len(reached), 2))
    here = None
    box = (slice(None), slice(None))
    for n in range(len(reached) - 1, -1, -1):
        mask = reached[n][box]
        if here is not None:
            mask = mask & (np.hypot(gx[box] - here[0], gy[box] - here[1]) <= reach + s.cell)
        ii, jj = np.nonzero(mask)
        target = base_ref[steps[n], :2]
        if previous is not None:  # drawn back to the reference by a share a tick
            target = previous[steps[n]] + s.rejoin_share * (target - previous[steps[n]])
        bx, by = gx[box][ii, jj], gy[box][ii, jj]
        best = int(np.argmin(np.hypot(bx - target[0], by - target[1])))
        here = np.array([bx[best], by[best]])
        # the previous step's cell is within a step of this one
        ci, cj = box[0].start or 0, box[1].start or 0
        ci, cj = ci + ii[best], cj + jj[best]
        box = (slice(max(ci - k - 1, 0), ci + k + 2), slice(max(cj - k - 1, 0), cj + k + 2))
        cells[n] = here
    cells[0] = start[:2]
    out = np.empty((n_stages, 2))
    for axis in range(2):  # held at the last cell that stays clear
        out[:, axis] = np.interp(np.arange(n_stages), steps[: len(reached)], cells[:, axis])
    return out, survived


def _grown(mask: np.ndarray, disc: np.ndarray) -> np.ndarray:
    """``mask`` dilated by ``disc`` (2k + 1 square, True where a step reaches): the OR of
    its shifts, as many as ``disc`` has cells (a handful at the search's step)."""
    k = disc.shape[0] // 2
    out = mask.copy()
    n, m = mask.shape
    for a, b in zip(*np.nonzero(disc), strict=True):
        da, db = a - k, b - k
        if da == 0 and db == 0:
            continue
        out[max(da, 0) : n + min(da, 0), max(db, 0) : m + min(db, 0)] |= mask[
            max(-da, 0) : n + min(-da, 0), max(-db, 0) : m + min(-db, 0)
        ]
    return out


def _stamp(free: np.ndarray, stamp: np.ndarray, fi: float, fj: float) -> None:
    """Clear ``free`` under ``stamp``, centred on the cell nearest the fractional index
    (fi, fj) (cell centres at whole indices)."""
    k = stamp.shape[0] // 2
    ci, cj = math.floor(fi + 0.5), math.floor(fj + 0.5)
    i0, j0 = ci - k, cj - k
    a0, b0 = max(i0, 0), max(j0, 0)
    a1, b1 = min(i0 + stamp.shape[0], free.shape[0]), min(j0 + stamp.shape[1], free.shape[1])
    if a0 >= a1 or b0 >= b1:
        return
    free[a0:a1, b0:b1] &= ~stamp[a0 - i0 : a1 - i0, b0 - j0 : b1 - j0]
