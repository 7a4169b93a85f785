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
(Eq. 6), nor the base's box nearer the furniture and walls than ``box_margin`` or than the
reference and the start bring it (``BoxClearance``: the box at the stage's heading, not its
centre, since a 0.96 x 0.79 m box reaches 0.40-0.62 m from its centre as it turns), is carried
forward stage by stage. The detour ends
at the reached cell nearest the reference's last stage and is traced back through the sets,
each stage's cell the reachable one nearest the reference there within a step of the next;
while a detour goes on, nearest the last tick's detour drawn a share of the way back to the
reference (at least a cell a tick, so that it does rejoin), so that the side it passes on
holds from tick to tick.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property, lru_cache

import numpy as np

from services.core.robot_model import RobotModel
from services.mpc.box_clearance import BoxClearance

__all__ = ["BaseBody", "DetourSettings", "base_body", "conflicts", "detour"]

MAX_STAMPS = 8192  # cached stamps (each about a kilobyte); past it, the cache starts over
# a person's place within its cell, per axis, that a stamp is drawn for: a stamp drawn for
# anywhere in the cell gave away half a cell's diagonal (0.057 m at 0.08 m cells), and in a
# corner between two standing people the base's searches then found no room where there was
# 0.1 m (the encounters bench, household seed 8: the disc's search then led it into one)
SUBCELLS = 4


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

    def points(
        self, base: np.ndarray, heading: float | np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """The spheres' centres (m), x and y each (..., spheres), of a base at ``base``
        (..., 2) with ``heading`` (rad, ...)."""
        heading = np.asarray(heading, float)[..., None]
        c, s = np.cos(heading), np.sin(heading)
        ox, oy = self.centres[:, 0], self.centres[:, 1]
        return base[..., 0:1] + c * ox - s * oy, base[..., 1:2] + s * ox + c * oy

    def gaps(self, base: np.ndarray, heading: float | np.ndarray, people: np.ndarray):
        """The nearest sphere-to-person-surface distance (m) of a base at ``base`` (..., 2)
        with ``heading`` (rad, ...) to each person, people (..., count, 3: x, y, radius)
        broadcast against the base's leading axes: shape (..., count)."""
        x, y = self.points(base, heading)  # (..., spheres)
        px, py = people[..., None, :, 0], people[..., None, :, 1]  # (..., 1, count)
        d = np.hypot(x[..., :, None] - px, y[..., :, None] - py) - self.radii[:, None]
        return (d - people[..., None, :, 2]).min(axis=-2)

    def stamp(
        self, heading: float, reach: float, cell: float, offset: tuple[int, int] = (0, 0)
    ) -> np.ndarray:
        """The cells (2K + 1, 2K + 1) about a person's cell where a base centre with
        ``heading`` (rad) brings a sphere within ``reach`` (m, the person's radius and the
        clearance) of the person's centre, the person at ``offset`` (of ``SUBCELLS`` per axis,
        :func:`subcells`) in its cell, anywhere within that sub-cell. Kept for the next ask
        (the caller rounds the heading)."""
        key = (heading, reach, cell, offset)
        if key not in self._stamps:
            if len(self._stamps) >= MAX_STAMPS:
                self._stamps.clear()
            self._stamps[key] = self._stamp(heading, reach, cell, offset)
        return self._stamps[key]

    def _stamp(
        self, heading: float, reach: float, cell: float, offset: tuple[int, int]
    ) -> np.ndarray:
        # the sub-cell's centre, and the slack of a person anywhere in it
        sub = (np.asarray(offset) + 0.5) / SUBCELLS - 0.5
        slack = cell * np.sqrt(0.5) / SUBCELLS
        k = int(np.ceil((np.hypot(*self.centres.T).max() + self.radii.max() + reach) / cell)) + 1
        da, db = np.mgrid[-k : k + 1, -k : k + 1] * cell
        da, db = da - sub[0] * cell, db - sub[1] * cell
        c, s = np.cos(heading), np.sin(heading)
        out = np.zeros(da.shape, bool)
        for (ox, oy), r in zip(self.centres, self.radii, strict=True):
            out |= np.hypot(da + c * ox - s * oy, db + s * ox + c * oy) < r + reach + slack
        return out


def base_body(robot: RobotModel) -> BaseBody:
    """The base's collision spheres in the plane."""
    base = [s for s in robot.spheres if s.link == "base_link"]
    return BaseBody(np.array([s.center[:2] for s in base]), np.array([s.radius for s in base]))


def subcells(fractional: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The nearest cell (a whole index) to each fractional index along an axis in
    ``fractional`` (an array), and the sub-cell (0 .. ``SUBCELLS`` - 1) the point lies in
    within it: two integer arrays of its shape."""
    nearest = np.floor(fractional + 0.5)
    sub = np.minimum(((fractional - nearest + 0.5) * SUBCELLS).astype(int), SUBCELLS - 1)
    return nearest.astype(int), sub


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
    # the base's box to the nearest wall or footprint (on top of half a cell's diagonal that
    # the grid adds), or as near as the start or the reference bring it if nearer
    box_margin: float = 0.05
    cell: float = 0.08  # m
    # search steps of 0.15 s at the MPC's 0.05 s stages: a step's reach is about a cell
    stages_per_step: int = 3
    speed_fraction: float = 0.7  # of the action's speed limit: room for the acceleration
    # the OCP's warm start is moved onto the detour where it strays further than this from
    # it (solver.BaseGuide): one real-time iteration does not change sides
    guide_tolerance: float = 0.25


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
    floor: BoxClearance,
    body: BaseBody,
    settings: DetourSettings,
    previous: np.ndarray | None = None,
) -> np.ndarray:
    """A base path (K, 2) from ``start`` (m) on which the base, at the reference's headings,
    keeps ``settings.clearance`` (or, failing that, ``tight_clearance``) from every
    predicted person (K, count, 3) at every stage, at up to ``speed * speed_fraction``
    (m/s), stages ``dt`` (s) apart, ending as near the reference ``base_ref`` (K, 3: x, y,
    heading) as it can (the tight clearance's path where it ends nearer). Where neither
    clearance leaves a way through the whole horizon, the tight one at the full speed limit
    (the OCP's acceleration bound lags such a path's first steps: tried first, it made more
    robots collide in the encounters bench; as a last resort it got one out from among four
    people converging on it);
    then the disc the base covers at any heading (the OCP then turns the base as the
    barriers need); failing all, the path that keeps clear longest, and then stands.

    ``previous``: the last tick's detour, shifted to this tick's stages. The search then
    keeps to it where it can, so that a tie between passing left and right is not decided
    afresh each tick (a detour that flipped sides from tick to tick led the robot into the
    person); and where no search gets a step ahead, it is kept."""
    best, lasted, through = None, -1, None
    flat_out = speed / settings.speed_fraction  # the search's speed at the speed limit
    searches = [  # (body, clearance, speed, a last resort)
        (body, settings.clearance, speed, False),
        (body, settings.tight_clearance, speed, False),
        (body, settings.tight_clearance, flat_out, True),
        (body.inscribed, settings.tight_clearance, speed, True),
    ]
    for shape, clearance, pace, last_resort in searches:
        if last_resort and through is not None:
            break  # a search got through: no (further) last resort
        path, survived = _search(
            start, base_ref, people, dt, pace, floor, shape, settings, clearance, previous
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
    floor: BoxClearance,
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
    reaches = speed * s.speed_fraction * dt * np.diff(steps)  # m per search step
    span = float(reaches.sum()) + s.cell
    # the window the robot can reach within the horizon, cut from the clearance grid
    grid = floor.grid
    lo = np.maximum(np.array(grid.index(start - span)), 0)
    hi = np.minimum(np.array(grid.index(start + span)) + 1, np.array(grid.shape))
    window = (slice(lo[0], hi[0]), slice(lo[1], hi[1]))
    gx, gy = (c[window] for c in grid.centres())
    i0, j0 = np.array(grid.index(start)) - lo
    free_static = _static_free(floor, window, (i0, j0), base_ref, s.box_margin)
    if not free_static(base_ref[0, 2])[i0, j0]:
        # pushed nearer a wall than a detour goes: the search starts at the nearest cell
        # where one may (the path still starts at the robot)
        ii, jj = np.nonzero(free_static(base_ref[0, 2]))
        if ii.size == 0:
            return np.tile(start[:2], (n_stages, 1)), 0
        nearest = int(np.argmin((ii - i0) ** 2 + (jj - j0) ** 2))
        i0, j0 = ii[nearest], jj[nearest]
    k = int(np.ceil(reaches.max() / s.cell))
    reached = [np.zeros(gx.shape, bool)]
    reached[0][i0, j0] = True
    margins = _escape_margins(start, base_ref[0, 2], people[0], body, clearance, reaches, s.cell)
    # each person's cell and sub-cell at every stage, and who is within reach this horizon
    # (an unused slot is 1 km away): worked out at once, as the loop below ran per person
    cells, subs = subcells((people[..., :2] - [gx[0, 0], gy[0, 0]]) / s.cell)
    near = np.all(np.abs(people[..., :2] - start[:2]) <= span + 2.0, axis=-1)
    for stage, reach, margin in zip(steps[1:], reaches, margins, strict=True):
        heading = round(float(base_ref[stage, 2]), 2)  # the stamp within 0.005 rad
        free = free_static(heading).copy()
        for person in np.flatnonzero(near[stage]):
            (ci, cj), (si, sj) = cells[stage, person].tolist(), subs[stage, person].tolist()
            reach_of = float(people[stage, person, 2]) + margin
            _stamp(free, body.stamp(heading, reach_of, s.cell, (si, sj)), ci, cj)
        grown = _grown(reached[-1], _disc(float(reach), s.cell)) & free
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
            step = reaches[n] + s.cell  # from this step's cell to the next one's
            mask = mask & (np.hypot(gx[box] - here[0], gy[box] - here[1]) <= step)
        ii, jj = np.nonzero(mask)
        target = base_ref[steps[n], :2]
        if previous is not None:
            target = _drawn_back(previous[steps[n]], target, s.rejoin_share, s.cell)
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


def _escape_margins(
    start: np.ndarray,
    heading: float,
    people_now: np.ndarray,
    body: BaseBody,
    clearance: float,
    reaches: np.ndarray,
    cell: float,
) -> np.ndarray:
    """The clearance (m) each search step asks of ``body``: ``clearance``, or, for a base
    already nearer a person than that, a margin that opens from its gap now (less the
    stamp's half-cell slack) by half of each step's reach, leaving the other half for the
    cells' coarseness and a sideways step, until it is ``clearance``. A search asking the
    full clearance from the first step cannot start from inside it: each such tick the
    base's own searches failed, and only the inscribed disc's, which the base's corners
    cannot follow, went on. Rounded down to 1 cm, so that the stamps are reused."""
    gap = float(body.gaps(np.asarray(start[:2]), heading, people_now).min())
    if gap >= clearance:
        return np.full(len(reaches), clearance)
    opening = gap - cell * np.sqrt(0.5) + 0.5 * np.cumsum(reaches)
    return np.floor(np.minimum(clearance, opening) * 100.0) / 100.0


def _static_free(
    floor: BoxClearance,
    window: tuple[slice, slice],
    start: tuple[int, int],
    base_ref: np.ndarray,
    margin: float,
):
    """The cells of ``window`` where the base, at a heading, keeps off the walls and the
    furniture: its box ``margin`` (m) off them, or as near as the start (its cell in the
    window) and the reference (K, 3) bring it. Where the plan itself brings the box onto a
    footprint (the base under a desk's top; the grid's half-cell growth), the cells where
    the box is clear, and those whose centre is as far from the footprints as the plan's
    nearest. Returns the mask for a heading (rad)."""
    along = float(floor.at_points(base_ref).min())
    least = min(margin, float(floor.at(base_ref[0, 2])[window][start]), along)
    if least > 0.0:
        return lambda heading: floor.at(heading)[window] >= least
    centre = floor.grid.clearance[window]
    near = centre >= min(centre[start], float(floor.grid.clearance_at(base_ref).min()))
    return lambda heading: (floor.at(heading)[window] > 0.0) | near


def _drawn_back(previous: np.ndarray, reference: np.ndarray, share: float, cell: float):
    """The point ``share`` of the way from ``previous`` to ``reference`` (m), but at least a
    cell's length (or all the way): a share of a short gap is less than half a cell, and the
    nearest cell to it would then stay the same from tick to tick, the detour with it."""
    gap = reference - previous
    length = float(np.hypot(*gap))
    if length == 0.0:
        return reference
    return previous + gap * max(share, min(1.0, cell / length))


# a step's disc: k (it spans 2k + 1 cells) and its rows as runs, (half-width, row offsets)
DiscRows = tuple[int, tuple[tuple[int, tuple[int, ...]], ...]]


@lru_cache(maxsize=64)
def _disc(reach: float, cell: float) -> DiscRows:
    """The cells a step of ``reach`` (m) reaches from the centre one, those within ``reach``
    and half a cell: ``k`` (the disc spans 2k + 1 cells) and its rows as runs, each a
    half-width w (the row spans -w..w) with the row offsets that have it."""
    k = int(np.ceil(reach / cell))
    disc = np.hypot(*np.mgrid[-k : k + 1, -k : k + 1]) * cell <= reach + cell / 2
    runs: dict[int, list[int]] = {}
    for a in range(-k, k + 1):
        width = int(disc[a + k].sum()) // 2  # a disc's row is one run, centred
        if disc[a + k].any():
            runs.setdefault(width, []).append(a)
    return k, tuple((w, tuple(rows)) for w, rows in runs.items())


def _grown(mask: np.ndarray, disc: DiscRows) -> np.ndarray:
    """``mask`` dilated by ``disc`` (:func:`_disc`): for each run width, the mask dilated
    along its rows by the run, then ORed in at the rows that have that run. A disc of a
    cell's reach is a 3 x 3 square: 4 shifted ORs, where one per cell of the disc took 8
    (the search's step spent 74 us in it, this 28)."""
    k, runs = disc
    n, m = mask.shape
    padded = np.zeros((n + 2 * k, m + 2 * k), bool)
    padded[k : k + n, k : k + m] = mask
    out = np.zeros_like(mask)
    for width, rows in runs:
        along = padded[:, k - width : k - width + m].copy()
        for b in range(-width + 1, width + 1):
            along |= padded[:, k + b : k + b + m]
        for a in rows:
            out |= along[k + a : k + a + n]
    return out


def _stamp(free: np.ndarray, stamp: np.ndarray, ci: int, cj: int) -> None:
    """Clear ``free`` under ``stamp``, centred on cell (ci, cj)."""
    k = stamp.shape[0] // 2
    i0, j0 = ci - k, cj - k
    a0, b0 = max(i0, 0), max(j0, 0)
    a1, b1 = min(i0 + stamp.shape[0], free.shape[0]), min(j0 + stamp.shape[1], free.shape[1])
    if a0 >= a1 or b0 >= b1:
        return
    free[a0:a1, b0:b1] &= ~stamp[a0 - i0 : a1 - i0, b0 - j0 : b1 - j0]
