"""The seed path: the optimizer's initial trajectory for one goal candidate.

For a pick or a rigid place: IK of the goal and its pre-pose (``goal_ik.find_goal``), the grid
base path to the pre-pose, and interpolation along it; where straight joint-space
interpolation folds the arm into the base, the arm is carried tucked instead (tuck, drive,
unfold). For an articulated object: the handle followed along the door's arc by IK, a step
of the door's joint per waypoint.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, replace
from functools import partial

import numpy as np
import pinocchio as pin

from services.core.ik import IkOptions, solve_ik
from services.core.robot_model import BASE_DOF, ROBOT_DOF
from services.motion_planner.base_path import plan_base_path
from services.motion_planner.collisions import CollisionModel
from services.motion_planner.goal_ik import (
    DEFAULT_ANNULUS,
    approach_pitch,
    base_placements,
    find_goal,
)
from services.motion_planner.goals import FrameGoal, GoalSet
from services.motion_planner.reachability import ReachabilityMap
from services.motion_planner.turns import nearest_turns
from services.motion_planner.vkc import Vkc

__all__ = [
    "TUCK",
    "ArcUnreachable",
    "SeedOptions",
    "SeedPath",
    "articulated_seed_path",
    "interpolate",
    "seed_path",
    "seed_violation",
]

TUCK = np.array([0.0, -2.0, 2.2, -1.77, -1.57, 0.0])  # rad: the arm folded over the base
MAX_ARM_WAYPOINTS = 16  # waypoints of an arm-only segment at most


@dataclass(frozen=True)
class SeedOptions:
    """How finely the seed path is sampled, when the tucked-arm path is tried, and the door's
    step along its arc."""

    transit_spacing: float = 0.15  # m of base path per waypoint
    joint_spacing: float = 0.25  # rad of the largest joint motion per waypoint
    max_transit: int = 26  # waypoints of the transit segment at most
    tuck_above: float = 0.05  # m of summed violation past which the tucked seed is tried
    # other seeds of the same goal kept for the SCO if it ends in collision from the least
    # colliding one (the studio's place after a desk pick: the straight seed, at 0.125 m
    # summed, converges; the tucked one, at 0.040 m, holds the can in the forearm)
    alternates: int = 2
    door_step: float = 0.06  # rad of door per waypoint
    door_waypoints: tuple[int, int] = (8, 40)  # at least, at most along the door's arc
    wall_backoff: float = 0.3  # m the base steps away from the nearest wall before tucking
    # where no base placement of the first draw has a clear goal IK: a second, wider draw, out
    # to the arm's whole reach and with the base turned further from the target (the shoulder
    # reaches sideways: square to a desk's end, beside its corner, where facing the object
    # would put the base's corner into the desk)
    wide_reach: tuple[float, float] = (0.3, 1.0)  # m from the arm's base, cut by the map
    wide_heading_spread: float = 0.9  # rad off the direction of the target
    wide_samples: int = 800  # 0.3 ms each: a spot in a corner has about 1 free in 200
    wide_keep: int = 24


@dataclass(frozen=True)
class SeedPath:
    """An initial path for the SCO: T x nq waypoints, and its summed violation (m); and the
    other seeds made for the same goal, least colliding first, for the SCO to start from if
    it does not converge from this one (the summed violation does not tell a contact the SCO
    slides out of from one it is held in)."""

    waypoints: np.ndarray  # T x nq
    violation: float  # m, summed over the waypoints after the start (``seed_violation``)
    alternates: tuple[np.ndarray, ...] = ()  # each T' x nq


def seed_violation(collisions: CollisionModel, seed: np.ndarray) -> float:
    """Summed constraint violation (m) of the waypoints after the fixed start."""
    return float(collisions.violations(seed[1:]).sum())


def _tcp_goal(vkc: Vkc, final: FrameGoal) -> pin.SE3 | None:
    """Where the TCP is at ``final``: the goal itself for a TCP goal; for a carried object
    placed upright, the TCP by the grasp (its height and pitch do not depend on the yaw the
    goal leaves free, and they are what the reachability map is indexed by)."""
    if final.frame == vkc.tcp_frame:
        return final.target
    if final.frame == vkc.object_frame and vkc.grasp is not None:
        return final.target * vkc.grasp.inverse()
    return None


def seed_path(
    vkc: Vkc,
    collisions: CollisionModel,
    goal: GoalSet,
    keys0: list[np.ndarray],
    counts0: list[int],
    approach: np.ndarray,
    bounds: tuple[np.ndarray, np.ndarray],
    options: SeedOptions,
    rng: np.random.Generator,
    reach: ReachabilityMap | None = None,
    unwind: bool = True,
) -> SeedPath | None:
    """Waypoints from ``keys0`` (the start, and a retreat if any, ``counts0`` apart) through
    the pre-goal to the goal, with their violation; None if the goal has no collision-free IK.

    ``approach``: the direction the goal is approached along; ``bounds``: the room; ``reach``:
    the arm's reachability map, for the distances to place the base at for a TCP goal;
    ``unwind``: the goal at the arm's turns nearest the start (else the IK's own).
    """
    final, pre = goal.final[0], goal.pre[0]
    assert isinstance(final, FrameGoal) and isinstance(pre, FrameGoal)
    annulus, wide = DEFAULT_ANNULUS, options.wide_reach
    tcp_goal = _tcp_goal(vkc, final)
    if reach is not None and tcp_goal is not None:
        pitch, height = approach_pitch(tcp_goal.rotation[:, 2]), float(tcp_goal.translation[2])
        annulus = reach.annulus(pitch, height)
        wide = reach.annulus(pitch, height, within=options.wide_reach)
    bases = base_placements(final.target, approach, keys0[-1], collisions, rng, reach=annulus)
    found = find_goal(vkc, final, pre, keys0[-1], collisions, bases, unwind=unwind)
    if found is None:
        bases = base_placements(
            final.target,
            approach,
            keys0[-1],
            collisions,
            rng,
            samples=options.wide_samples,
            keep=options.wide_keep,
            reach=wide,
            heading_spread=options.wide_heading_spread,
        )
        found = find_goal(
            vkc,
            final,
            pre,
            keys0[-1],
            collisions,
            bases,
            max_tries=2 * len(bases),
            unwind=unwind,
        )
    if found is None:
        return None
    path = plan_base_path(collisions.scene, bounds, keys0[-1][:2], found.x_pre[:2])
    length = float(sum(np.linalg.norm(b - a) for a, b in itertools.pairwise(path)))
    x_pre, x_goal = found.x_pre, found.x_goal
    route = _Route(keys0, counts0, path, length, goal, options)
    seed = route.direct(x_pre, x_goal)
    violation = seed_violation(collisions, seed)
    others: list[tuple[float, np.ndarray]] = []
    if violation > options.tuck_above:
        # the arm tucked before the transit, or kept as it is until the base has arrived (an
        # arm reaching along a wall swings through it on the way to either posture, and the
        # SCO cannot take it back out of the wall with the base standing beside it)
        limits = (vkc.lower, vkc.upper)
        variants = []
        # the same goal at the turns nearest the joints' mid-range: a straight line in joint
        # space sweeps other poses on the way to another turn of the same goal
        middle = (vkc.lower + vkc.upper) / 2
        x_pre_mid, x_goal_mid = (nearest_turns(x, middle, *limits) for x in (x_pre, x_goal))
        # (not where the goal keeps the IK's own turns: those are the ones it was asked for)
        other_turns = unwind and not np.array_equal(x_goal_mid, x_goal)
        if other_turns:
            variants.append(partial(route.direct, x_pre_mid, x_goal_mid))
        tuck = _nearest_tuck(keys0[-1], x_pre, limits)
        variants.append(partial(route.tucked, x_pre, x_goal, tuck))
        if other_turns and not np.array_equal(tuck, TUCK):
            # the tuck as written, to the goal at mid-range turns: the wrist's turn decides
            # where the carried object swings while the arm folds
            variants.append(partial(route.tucked, x_pre_mid, x_goal_mid, TUCK))
        away = _away_from_walls(collisions, keys0[-1], options.wall_backoff)
        if away is not None:  # the base first steps away from the nearest wall, then tucks
            stepped = replace(route, keys0=[*keys0, away], counts0=[*counts0, 3])
            variants.append(partial(stepped.tucked, x_pre, x_goal, tuck))
        variants.append(partial(route.base_first, x_pre, x_goal))
        for make in variants:  # in order, until one is clear enough
            other = make()
            other_violation = seed_violation(collisions, other)
            if other_violation < violation:
                others.append((violation, seed))
                seed, violation = other, other_violation
            else:
                others.append((other_violation, other))
            if violation <= options.tuck_above:
                break
    others.sort(key=lambda vs: vs[0])
    return SeedPath(seed, violation, tuple(s for _v, s in others[: options.alternates]))


def _away_from_walls(
    collisions: CollisionModel, x: np.ndarray, distance: float
) -> np.ndarray | None:
    """``x`` with its base moved ``distance`` (m) straight away from the nearest wall, the arm
    as it is; None without walls."""
    import coal

    from services.core.collision import pair_distance

    probe = coal.Sphere(0.01)
    at = pin.SE3(np.eye(3), np.array([x[0], x[1], 0.3]))
    nearest = None
    for shape in collisions.scene:
        if shape.owner != "walls":
            continue
        res = pair_distance(probe, at, shape.shape, shape.placement)
        if nearest is None or res.distance < nearest.distance:
            nearest = res
    if nearest is None:
        return None
    away = np.asarray(at.translation - nearest.point_b)[:2]
    norm = float(np.linalg.norm(away))
    if norm < 1e-9:
        return None
    out = x.copy()
    out[:2] += distance * away / norm
    return out


def _nearest_tuck(
    start: np.ndarray, end: np.ndarray, limits: tuple[np.ndarray, np.ndarray]
) -> np.ndarray:
    """:data:`TUCK` at the turns nearest the way from ``start``'s posture to ``end``'s."""
    tuck = start.copy()
    tuck[BASE_DOF:ROBOT_DOF] = TUCK
    return nearest_turns(tuck, (start + end) / 2, *limits)[BASE_DOF:ROBOT_DOF]


@dataclass(frozen=True)
class _Route:
    """What a goal candidate's seeds share: the start (``keys0``, the retreat if any,
    ``counts0`` waypoints apart), the base path (xy) and its length (m), the goal and the
    seed options. Each method is one shape of seed to the pre-goal ``x_pre`` and the goal
    ``x_goal`` (T x nq)."""

    keys0: list[np.ndarray]
    counts0: list[int]
    path: list[np.ndarray]
    length: float
    goal: GoalSet
    options: SeedOptions

    def transit_waypoints(self, x_pre: np.ndarray) -> int:
        """Waypoints of a transit along the base path that also moves every joint from the
        start to ``x_pre``."""
        o = self.options
        joint_span = float(np.abs(x_pre[2:ROBOT_DOF] - self.keys0[-1][2:ROBOT_DOF]).max())
        count = np.ceil(max(self.length / o.transit_spacing, joint_span / o.joint_spacing))
        return int(np.clip(count, 6, o.max_transit))

    def direct(self, x_pre: np.ndarray, x_goal: np.ndarray) -> np.ndarray:
        """Straight from the start along the base path to the pre-goal, every joint at once,
        then to the goal."""
        keys = [*self.keys0, x_pre, x_goal]
        counts = [*self.counts0, self.transit_waypoints(x_pre), self.goal.pre_index]
        return interpolate(keys, counts, self.path, base_segment=len(self.counts0))

    def base_first(self, x_pre: np.ndarray, x_goal: np.ndarray) -> np.ndarray:
        """The base to the pre-goal's pose with the arm as it starts, then the arm to the
        pre-goal's posture (the seed's joint spacing per waypoint at most), then the goal."""
        n_transit = self.transit_waypoints(x_pre)
        arrived = self.keys0[-1].copy()
        arrived[:BASE_DOF] = x_pre[:BASE_DOF]
        # the arm's own segment within the step limits: no joint further than the spacing
        span = float(np.abs(x_pre[BASE_DOF:ROBOT_DOF] - arrived[BASE_DOF:ROBOT_DOF]).max())
        n_arm = int(
            np.clip(
                np.ceil(span / self.options.joint_spacing),
                max(4, n_transit // 3),
                MAX_ARM_WAYPOINTS,
            )
        )
        keys = [*self.keys0, arrived, x_pre, x_goal]
        counts = [*self.counts0, n_transit, n_arm, self.goal.pre_index]
        return interpolate(keys, counts, self.path, base_segment=len(self.counts0))

    def tucked(self, x_pre: np.ndarray, x_goal: np.ndarray, tuck: np.ndarray) -> np.ndarray:
        """The arm folded to ``tuck`` (rad, its six joints) with the base standing, carried so
        along the base path, unfolded to the pre-goal, then the goal."""
        o = self.options
        start, end = self.keys0[-1].copy(), x_pre.copy()
        tuck_start, tuck_end = start.copy(), end.copy()
        tuck_start[BASE_DOF:ROBOT_DOF] = tuck
        tuck_end[BASE_DOF:ROBOT_DOF] = tuck
        spacing = o.joint_spacing

        def n_arm(a: np.ndarray, b: np.ndarray) -> int:
            span = np.abs(b[BASE_DOF:ROBOT_DOF] - a[BASE_DOF:ROBOT_DOF]).max()
            return int(np.clip(np.ceil(span / spacing), 2, 8))

        turn = abs(end[2] - start[2])
        n_transit = int(
            np.clip(
                np.ceil(max(self.length / o.transit_spacing, turn / spacing)),
                4,
                o.max_transit - 8,
            )
        )
        keys = [*self.keys0, tuck_start, tuck_end, x_pre, x_goal]
        counts = [
            *self.counts0,
            n_arm(start, tuck_start),
            n_transit,
            n_arm(tuck_end, end),
            self.goal.pre_index,
        ]
        return interpolate(keys, counts, self.path, base_segment=len(self.counts0) + 1)


def interpolate(
    keys: list[np.ndarray],
    counts: list[int],
    base_path: list[np.ndarray] | None = None,
    base_segment: int = -1,
) -> np.ndarray:
    """Waypoints through ``keys``; segment ``base_segment`` follows ``base_path`` (xy)."""
    rows = [keys[0]]
    for k, (a, b) in enumerate(itertools.pairwise(keys)):
        n = counts[k]
        if k == (base_segment % len(counts)) and base_path is not None and len(base_path) > 2:
            pts = np.array(base_path)
            seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
            s = np.concatenate([[0], np.cumsum(seg)]) / max(seg.sum(), 1e-9)
            for t in np.linspace(0, 1, n + 1)[1:]:
                x = a + t * (b - a)
                x[0] = np.interp(t, s, pts[:, 0])
                x[1] = np.interp(t, s, pts[:, 1])
                rows.append(x)
        else:
            for t in np.linspace(0, 1, n + 1)[1:]:
                rows.append(a + t * (b - a))
    return np.array(rows)


class ArcUnreachable(Exception):
    """The arm cannot follow the held object's handle past ``value`` (rad or m of its joint)."""

    def __init__(self, value: float) -> None:
        super().__init__(f"the arm cannot follow the handle to {value:.2f}")
        self.value = value


# the arm follows the handle exactly: no posture term to pull it off the arc
_ARC_IK = IkOptions(
    max_iterations=100,
    damping=1e-4,
    position_tolerance=1e-4,
    rotation_tolerance=1e-3,
    posture_weight=0.0,
)


def articulated_seed_path(
    vkc: Vkc, x0: np.ndarray, value: float, options: SeedOptions
) -> np.ndarray:
    """Waypoints (T x nq) that turn the held object's joint from ``x0[-1]`` to ``value`` (rad or
    m) with the closure held, the robot solved by IK at each step from the one before.

    Raises :class:`ArcUnreachable` with the joint value where the IK fails."""
    q0 = float(x0[-1])
    lo, hi = options.door_waypoints
    n = int(np.clip(np.ceil(abs(value - q0) / options.door_step), lo, hi))
    active = np.ones(vkc.nq, bool)
    active[-1] = False  # the object's joint is set; the robot follows it
    rows, x = [x0], x0.copy()
    for q in np.linspace(q0, value, n + 1)[1:]:
        guess = x.copy()
        guess[-1] = q
        res = solve_ik(
            vkc.model, vkc.ik_data, vkc.object_frame, vkc.closure_target, guess, _ARC_IK, active
        )
        if not res.success:
            raise ArcUnreachable(float(q))
        x = res.q
        rows.append(x)
    return np.array(rows)
