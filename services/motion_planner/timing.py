"""Time parameterization with toppra (time-optimal under velocity and acceleration limits).

Velocity limits per coordinate: the base's Table I linear speed applies in the base frame;
a world-frame box of v/sqrt(2) per axis keeps both base-frame components within v at any
heading. Heading and arm joints: Table I's 0.5 rad/s.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import toppra as ta
import toppra.algorithm as algo
import toppra.constraint as constraint
from scipy.interpolate import PchipInterpolator
from toppra.interpolator import AbstractGeometricPath

from services.core.robot_model import ROBOT_DOF
from services.core.table1 import TABLE_I

__all__ = ["TimedPath", "TimingLimits", "time_parameterize"]

ta.setup_logging("WARNING")


@dataclass(frozen=True)
class TimingLimits:
    """The time parameterization's limits: Table I's speeds (m/s in the base frame, rad/s), the
    articulated joint's speed (rad/s), accelerations (m/s^2, rad/s^2), and the fraction of each
    limit used."""

    base_speed: float = TABLE_I.linear_pick  # m/s in the base frame (the place's is lower)
    angular: float = TABLE_I.angular  # rad/s, heading and arm joints
    object_speed: float = 0.3  # rad/s, the articulated joint: leaves the arm headroom to correct
    base_acceleration: float = 0.5  # m/s^2
    angular_acceleration: float = 0.8  # rad/s^2
    safety: float = 0.97  # fraction of each limit used

    def velocity(self, n: int) -> np.ndarray:
        """Per-coordinate speed limits of an n-coordinate path (x and y each get the base speed over
        sqrt 2, so the planar speed stays within it)."""
        v = np.full(n, self.angular)
        v[:2] = self.base_speed / np.sqrt(2)
        v[ROBOT_DOF:] = self.object_speed
        return v * self.safety

    def acceleration(self, n: int) -> np.ndarray:
        """Per-coordinate acceleration limits of an n-coordinate path."""
        a = np.full(n, self.angular_acceleration)
        a[:2] = self.base_acceleration / np.sqrt(2)
        return a * self.safety


@dataclass
class TimedPath:
    """A time-parameterized path: times (s); positions, velocities, accelerations per sample."""

    times: np.ndarray
    positions: np.ndarray
    velocities: np.ndarray
    accelerations: np.ndarray

    @property
    def duration(self) -> float:
        """The path's duration (s)."""
        return float(self.times[-1])


def _distinct(X: np.ndarray, tol: float = 1e-5) -> np.ndarray:
    """Drop waypoints that repeat their predecessor: a stretch of path that does not move
    would still take a share of the path parameter, and toppra crawls along it."""
    keep = [0]
    for i in range(1, len(X)):
        if np.abs(X[i] - X[keep[-1]]).max() > tol:
            keep.append(i)
    if keep[-1] != len(X) - 1:
        keep[-1] = len(X) - 1
    return X[keep]


def _path_parameter(X: np.ndarray) -> np.ndarray:
    steps = np.abs(np.diff(X, axis=0)).max(axis=1)
    s = np.concatenate([[0.0], np.cumsum(steps)])
    return s / s[-1]


class PchipPath(AbstractGeometricPath):
    """A shape-preserving cubic (PCHIP) through the waypoints, coordinate by coordinate.

    A natural cubic spline swings wide of its waypoints where the path turns (at a
    pre-grasp, say) and may graze what the optimizer kept clear; PCHIP never overshoots a
    coordinate between two waypoints, so the timed path stays in the box of each segment.
    """

    def __init__(self, ss: np.ndarray, waypoints: np.ndarray) -> None:
        self._ss = np.asarray(ss, float)
        self._q = np.asarray(waypoints, float)
        self._f = PchipInterpolator(self._ss, self._q, axis=0)
        self._d = (self._f, self._f.derivative(1), self._f.derivative(2))

    def __call__(self, path_positions, order: int = 0):
        return self._d[order](np.asarray(path_positions, float))

    @property
    def dof(self) -> int:
        """Coordinates of the path."""
        return self._q.shape[1]

    @property
    def path_interval(self) -> np.ndarray:
        """The path parameter's range [s_0, s_end]."""
        return np.array([self._ss[0], self._ss[-1]])

    @property
    def waypoints(self):
        """The path parameter's samples and the waypoints at them."""
        return self._ss, self._q


def _toppra(cons: list, path: AbstractGeometricPath, count: int):
    """toppra's time-optimal trajectory on ``count`` evenly spaced grid points, or None."""
    grid = np.linspace(0, 1, count)
    instance = algo.TOPPRA(cons, path, gridpoints=grid, parametrizer="ParametrizeConstAccel")
    return instance.compute_trajectory(0.0, 0.0)


def _duration_floor(X: np.ndarray, vlim: np.ndarray, alim: np.ndarray) -> float:
    """A lower bound (s) on any timing of the waypoints ``X`` within the limits: the slowest
    coordinate of each segment at its speed limit, or the largest displacement at its
    acceleration limit from rest to rest (2 sqrt(d / a))."""
    steps = np.abs(np.diff(X, axis=0))
    by_speed = float((steps / vlim).max(axis=1).sum())
    by_acceleration = float((2.0 * np.sqrt(np.abs(X[-1] - X[0]) / alim)).max())
    return max(by_speed, by_acceleration)


def time_parameterize(
    X: np.ndarray,
    limits: TimingLimits,
    dt: float = 0.05,
    bounds: tuple[np.ndarray, np.ndarray] | None = None,
    shape_preserving: bool = False,
) -> TimedPath:
    """Sample the time-optimal trajectory through the waypoints ``X`` every ``dt`` s, along a
    cubic spline, or a shape-preserving PCHIP where the spline would graze something."""
    n = X.shape[1]
    X = _distinct(X)
    ss = _path_parameter(X)
    path = PchipPath(ss, X) if shape_preserving else ta.SplineInterpolator(ss, X, bc_type="clamped")
    vlim = limits.velocity(n)
    alim = limits.acceleration(n)
    cons = [
        constraint.JointVelocityConstraint(np.column_stack([-vlim, vlim])),
        constraint.JointAccelerationConstraint(np.column_stack([-alim, alim])),
    ]
    count = int(np.clip(2 * X.shape[0], 100, 400))
    traj = _toppra(cons, path, count)
    # toppra's grid can put a point where the path turns sharply into its end, its speed
    # there near 0, and the last stretch crawl (112 s for the last 1 % of a handle pick):
    # far past what the limits allow, other grids are tried and the fastest kept
    floor = _duration_floor(X, vlim, alim)
    for other in (count + count // 2, 2 * count):
        if traj is not None and traj.duration <= 2.0 * floor:
            break
        retry = _toppra(cons, path, other)
        if retry is not None and (traj is None or retry.duration < traj.duration):
            traj = retry
    if traj is None:
        raise RuntimeError("toppra found no feasible parameterization")
    duration = float(traj.duration)
    times = np.arange(0.0, duration, dt)
    times = np.append(times, duration) if duration - times[-1] > 1e-6 else times
    pos = np.asarray(traj(times))
    vel = np.asarray(traj(times, 1))
    acc = np.asarray(traj(times, 2))
    if bounds is not None:  # the spline may overshoot a waypoint at a limit by a hair
        pos = np.clip(pos, bounds[0], bounds[1])
    pos[0], pos[-1] = X[0], X[-1]
    vel[0] = vel[-1] = 0.0
    return TimedPath(times, pos, vel, acc)
