"""The world as the simulator knows it and as perception tracks it.

Units: metres, radians, seconds. Base velocities are in the base frame (Eq. 1 of the paper):
[vx, vy, wz]. Times are simulation seconds unless a field says wall time.
"""

from __future__ import annotations

from pydantic import Field

from schemas.base import Message
from schemas.geometry import Bounded, Pose, Vec2, Vec3
from schemas.limits import (
    MAX_CONTACTS,
    MAX_JOINTS,
    MAX_OBJECTS,
    MAX_PEDESTRIANS,
    MAX_WAYPOINTS,
)

__all__ = [
    "ClockTick",
    "Contact",
    "ContactReport",
    "GroundTruth",
    "JointState",
    "ObjectState",
    "PedestrianState",
    "RobotState",
    "TrackedObject",
    "TrackedPedestrian",
    "TrackedState",
]


class JointState(Message):
    """Named joint positions (rad or m) and velocities (rad/s or m/s)."""

    schema_name = "smmp.world.JointState"
    names: list[str] = Field(max_length=MAX_JOINTS)
    positions: list[Bounded] = Field(max_length=MAX_JOINTS)
    velocities: list[Bounded] = Field(default_factory=list, max_length=MAX_JOINTS)


class RobotState(Message):
    """The 9-DoF robot: planar base pose in the world and the six UR5e joints."""

    schema_name = "smmp.world.RobotState"
    base: Vec3 = Field(description="[x, y, theta] of the base in the world (m, m, rad)")
    arm: list[Bounded] = Field(min_length=6, max_length=6, description="UR5e joints (rad)")
    base_velocity: Vec3 = Field(
        default_factory=lambda: [0.0, 0.0, 0.0], description="[vx, vy, wz] in the base frame"
    )
    arm_velocity: list[Bounded] = Field(
        default_factory=lambda: [0.0] * 6, min_length=6, max_length=6
    )
    holding: str | None = Field(
        default=None, description="'<object>/<link>' attached to the gripper, if any"
    )


class ObjectState(Message):
    """A scene object's root pose and the values of its articulated joints."""

    schema_name = "smmp.world.ObjectState"
    name: str
    pose: Pose
    joints: dict[str, Bounded] = Field(default_factory=dict, max_length=MAX_JOINTS)


class PedestrianState(Message):
    """A pedestrian: a vertical cylinder (r, h) moving in the plane."""

    schema_name = "smmp.world.PedestrianState"
    id: str
    position: Vec2
    velocity: Vec2 = Field(default_factory=lambda: [0.0, 0.0])
    radius: float = Field(default=0.25, gt=0)
    height: float = Field(default=2.0, gt=0)
    waypoints: list[Vec2] = Field(default_factory=list, max_length=MAX_WAYPOINTS)


class GroundTruth(Message):
    """The simulator's exact world state after a step."""

    schema_name = "smmp.world.GroundTruth"
    schema_version = 2  # 2: control
    step: int = Field(ge=0)
    epoch: int = Field(
        default=0, ge=0, description="the simulator's run: a restart that resumed increments it"
    )
    stamp: float = Field(ge=0, description="simulation time (s)")
    robot: RobotState
    objects: list[ObjectState] = Field(max_length=MAX_OBJECTS)
    pedestrians: list[PedestrianState] = Field(default_factory=list, max_length=MAX_PEDESTRIANS)
    clamped: list[str] = Field(
        default_factory=list,
        max_length=MAX_JOINTS,
        description="command components clamped to a limit this step",
    )
    control: bool = Field(
        default=False,
        description="lockstep: a control tick's state, which perception publishes tracked "
        "(between ticks it tracks without publishing)",
    )


class ClockTick(Message):
    """The simulator's clock; in lockstep a tick with ``control=True`` waits for a command."""

    schema_name = "smmp.world.ClockTick"
    schema_version = 2  # 2: command_delay
    step: int = Field(ge=0)
    epoch: int = Field(
        default=0, ge=0, description="the simulator's run: a restart that resumed increments it"
    )
    stamp: float = Field(ge=0)
    dt: float = Field(gt=0)
    lockstep: bool = False
    control: bool = Field(default=False, description="a controller answer is awaited")
    command_delay: int = Field(
        default=0,
        ge=0,
        le=1,
        description="control periods from this tick's state to the period its answer drives: "
        "0, the next; 1, the one after (lockstep pipelined: the world steps the next period "
        "with the last answer while the controller solves)",
    )


class TrackedObject(Message):
    schema_name = "smmp.world.TrackedObject"
    name: str
    pose: Pose
    joints: dict[str, Bounded] = Field(default_factory=dict, max_length=MAX_JOINTS)
    last_seen: float = Field(description="simulation time of the last measurement (s)")
    stale: bool = False


class TrackedPedestrian(Message):
    schema_name = "smmp.world.TrackedPedestrian"
    id: str
    position: Vec2
    velocity: Vec2 = Field(description="estimated velocity (m/s)")
    radius: float = 0.25
    height: float = 2.0
    last_seen: float
    stale: bool = False


class TrackedState(Message):
    """What the motion-capture-like perception reports, at 200 Hz."""

    schema_name = "smmp.world.TrackedState"
    stamp: float = Field(ge=0, description="simulation time of the measurement (s)")
    step: int = Field(default=0, ge=0)
    epoch: int = Field(
        default=0, ge=0, description="the simulator's run: a restart that resumed increments it"
    )
    robot: RobotState
    robot_stale: bool = False
    objects: list[TrackedObject] = Field(max_length=MAX_OBJECTS)
    pedestrians: list[TrackedPedestrian] = Field(default_factory=list, max_length=MAX_PEDESTRIANS)


class Contact(Message):
    """A robot collision sphere closer to something than the contact threshold."""

    schema_name = "smmp.world.Contact"
    a: str = Field(description="robot collision sphere, '<link>#<index>'")
    b: str = Field(description="obstacle: '<object>/<geometry>' or 'pedestrian:<id>'")
    distance: float = Field(description="signed distance (m); negative is penetration")


class ContactReport(Message):
    schema_name = "smmp.world.ContactReport"
    step: int
    stamp: float
    contacts: list[Contact] = Field(max_length=MAX_CONTACTS)
    min_distance: float = Field(description="smallest robot-obstacle distance this step (m)")
