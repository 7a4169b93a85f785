"""A motion-capture-like tracker over the simulator's ground truth.

Every rigid body the room's cameras see (objects, the robot's base, pedestrians) comes out as
a tracked pose with measurement noise; a marker can be occluded for a frame (dropout), in
which case the track keeps its last value and ages; a track older than ``stale_after`` is
marked stale. Pedestrian velocities are estimated by an alpha-beta filter, as a tracker
downstream of a motion-capture system would, started as a growing-memory least-squares fit
(`_initiation_gains`) so that a person who just walked in is not predicted to stand still.
Arm joints and the gripper come from the robot itself (encoders), without noise.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from schemas import GroundTruth, Pose, RobotState, TrackedObject, TrackedPedestrian, TrackedState

__all__ = ["Tracker", "TrackerOptions"]


@dataclass(frozen=True)
class TrackerOptions:
    position_noise: float = 0.0005  # m, standard deviation
    yaw_noise: float = 0.001  # rad
    joint_noise: float = 0.0005  # rad, articulated joints seen by the cameras
    dropout: float = 0.0  # probability that a body is not seen in a frame
    stale_after: float = 0.2  # s without a measurement
    rate: float = 200.0  # Hz
    alpha: float = 0.3  # alpha-beta filter gains for pedestrians
    beta: float = 0.03
    seed: int = 0


@dataclass
class _Track:
    pose: Pose
    joints: dict[str, float]
    last_seen: float


@dataclass
class _PedTrack:
    position: np.ndarray
    velocity: np.ndarray
    last_seen: float
    radius: float
    height: float
    updates: int = 0  # measurements folded in after the first one


def _initiation_gains(n: int, alpha: float, beta: float) -> tuple[float, float]:
    """The gains for a track's n-th update (n >= 1): a growing-memory fit, then alpha-beta.

    The degree-1 expanding-memory polynomial filter (Brookner, *Tracking and Kalman Filtering
    Made Easy*, 1998),

        g_n = 2 (2n + 1) / ((n + 2)(n + 1)),    h_n = 6 / ((n + 2)(n + 1)),

    is the least-squares line through the n + 1 measurements so far (n = 1 gives the
    two-point difference). Its gains fall as 1/n; once they reach the steady ones (alpha,
    beta: about n = 12 for 0.3 and 0.03) the filter keeps those, to follow a person who turns.
    """
    k = (n + 2) * (n + 1)
    return max(alpha, 2.0 * (2 * n + 1) / k), max(beta, 6.0 / k)


@dataclass
class Tracker:
    options: TrackerOptions = field(default_factory=TrackerOptions)

    def __post_init__(self) -> None:
        self.rng = np.random.default_rng(self.options.seed)
        self.epoch = 0
        self._forget()

    def _forget(self) -> None:
        """No tracks: a new epoch's stamps are not comparable with the old ones."""
        self.objects: dict[str, _Track] = {}
        self.base: tuple[np.ndarray, float] | None = None
        self.peds: dict[str, _PedTrack] = {}
        self.last_published = -np.inf
        self.last_truth_stamp = -np.inf

    def _seen(self) -> bool:
        return self.options.dropout <= 0 or self.rng.random() >= self.options.dropout

    def _noisy_pose(self, pose: Pose) -> Pose:
        """``pose`` measured: Gaussian noise on the position (m), and a yaw error e (rad) about
        the world's z applied to the orientation, R_z(e) R, as the quaternion product
        q_z(e) q (x, y, z, w). Through rotation matrices it took a quarter of perception's
        time (every object, every frame at 200 Hz)."""
        o = self.options
        p = np.asarray(pose.position) + self.rng.normal(0, o.position_noise, 3)
        half = 0.5 * float(self.rng.normal(0, o.yaw_noise))
        s, c = math.sin(half), math.cos(half)
        x, y, z, w = pose.orientation
        q = [c * x - s * y, c * y + s * x, c * z + s * w, c * w - s * z]
        return Pose(position=p.tolist(), orientation=q)

    def update(self, truth: GroundTruth, due: bool | None = None) -> TrackedState | None:
        """Take a ground-truth frame; return a tracked state when one is due: at ``rate`` Hz,
        or when ``due`` says (True: now; False: not for this frame)."""
        o = self.options
        t = truth.stamp
        if truth.epoch != self.epoch:  # the simulator restarted and resumed: start afresh
            self._forget()
            self.epoch = truth.epoch
        self.last_truth_stamp = t
        for obj in truth.objects:
            if self._seen() or obj.name not in self.objects:
                joints = {k: v + self.rng.normal(0, o.joint_noise) for k, v in obj.joints.items()}
                self.objects[obj.name] = _Track(self._noisy_pose(obj.pose), joints, t)
        if self._seen() or self.base is None:
            base = np.asarray(truth.robot.base, float)
            base = base + np.array(
                [*self.rng.normal(0, o.position_noise, 2), self.rng.normal(0, o.yaw_noise)]
            )
            self.base = (base, t)
        present = set()
        for ped in truth.pedestrians:
            present.add(ped.id)
            z = np.asarray(ped.position, float) + self.rng.normal(0, o.position_noise, 2)
            track = self.peds.get(ped.id)
            if track is None:
                self.peds[ped.id] = _PedTrack(z, np.zeros(2), t, ped.radius, ped.height)
                continue
            if not self._seen():
                continue
            dt = max(t - track.last_seen, 1e-6)
            track.updates += 1
            gain_position, gain_velocity = _initiation_gains(track.updates, o.alpha, o.beta)
            predicted = track.position + track.velocity * dt
            residual = z - predicted
            track.position = predicted + gain_position * residual
            track.velocity = track.velocity + (gain_velocity / dt) * residual
            track.last_seen = t
        for gone in set(self.peds) - present:
            del self.peds[gone]  # people who left the room (removed) are no longer tracked
        if due is False or (due is None and t - self.last_published < 1.0 / o.rate - 1e-9):
            return None
        self.last_published = t
        return self.state(t, truth.step, truth.robot)

    def state(self, now: float, step: int, robot: RobotState) -> TrackedState:
        o = self.options
        base, base_seen = self.base if self.base is not None else (np.zeros(3), -np.inf)
        tracked_robot = RobotState(
            base=base.tolist(),
            arm=list(robot.arm),
            base_velocity=list(robot.base_velocity),
            arm_velocity=list(robot.arm_velocity),
            holding=robot.holding,
        )
        objects = [
            TrackedObject(
                name=n,
                pose=tr.pose,
                joints=tr.joints,
                last_seen=tr.last_seen,
                stale=now - tr.last_seen > o.stale_after,
            )
            for n, tr in self.objects.items()
        ]
        peds = [
            TrackedPedestrian(
                id=i,
                position=tr.position.tolist(),
                velocity=tr.velocity.tolist(),
                radius=tr.radius,
                height=tr.height,
                last_seen=tr.last_seen,
                stale=now - tr.last_seen > o.stale_after,
            )
            for i, tr in self.peds.items()
        ]
        return TrackedState(
            stamp=now,
            step=step,
            epoch=self.epoch,
            robot=tracked_robot,
            robot_stale=now - base_seen > o.stale_after,
            objects=objects,
            pedestrians=peds,
        )
