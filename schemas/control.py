"""Messages of the reactive MPC (Sec. III) and of the gripper attachment."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field

from schemas.base import Message
from schemas.geometry import Bounded, Finite, Vec3
from schemas.limits import MAX_DOF, MAX_HORIZON, Text
from schemas.motion import Trajectory

__all__ = [
    "ActionProgress",
    "ActionResult",
    "AttachReply",
    "AttachRequest",
    "ExecuteAction",
    "MpcPrediction",
    "SolveStats",
    "VelocityCommand",
]


class ExecuteAction(Message):
    """Track this reference; ``action_id`` ties progress and the result to it."""

    schema_name = "smmp.control.ExecuteAction"
    action_id: str
    trajectory: Trajectory
    cancel: bool = False


class VelocityCommand(Message):
    """Velocities for one control period: base in the base frame (Eq. 1), arm joints."""

    schema_name = "smmp.control.VelocityCommand"
    tick: int = Field(ge=0, description="the clock step this answers (lockstep)")
    epoch: int = Field(
        default=0,
        ge=0,
        description="the simulator's epoch of the state it answers: a "
        "restarted simulator applies only its own epoch's commands",
    )
    stamp: Finite = Field(
        description="simulation time of the tracked state this command answers (s): a "
        "realtime simulator drops a command answering a state older than its max age"
    )
    base: Vec3 = Field(description="[vx, vy, wz] in the base frame (m/s, m/s, rad/s)")
    # finite: one NaN applied once would make the simulated robot NaN for good
    arm: list[Bounded] = Field(min_length=6, max_length=6, description="joint velocities (rad/s)")
    mode: Literal["track", "hold", "brake", "safe_stop"] = "track"
    action_id: str | None = None


class MpcPrediction(Message):
    schema_name = "smmp.control.MpcPrediction"
    stamp: float
    action_id: str | None
    dt: float
    states: list[Annotated[list[Bounded], Field(max_length=MAX_DOF)]] = Field(
        max_length=MAX_HORIZON, description="predicted z over the horizon, 9 columns"
    )


class SolveStats(Message):
    schema_name = "smmp.control.SolveStats"
    stamp: float
    action_id: str | None
    solve_time_ms: float
    iterations: int
    status: str
    cost: float | None = None
    min_distance: float | None = Field(
        default=None, description="smallest predicted sphere-pedestrian clearance (m)"
    )
    fallback: bool = False


class ActionProgress(Message):
    schema_name = "smmp.control.ActionProgress"
    action_id: str
    stamp: float
    progress: float = Field(ge=0.0, le=1.0)
    tracking_error: float = Field(description="|z - z_ref| at the current reference time")


class ActionResult(Message):
    schema_name = "smmp.control.ActionResult"
    action_id: str
    stamp: float
    success: bool
    reason: Text | None = None
    position_error: float | None = Field(default=None, description="final end-effector error (m)")
    orientation_error: float | None = Field(default=None, description="final error (rad)")


class AttachRequest(Message):
    """Attach ``object``'s ``link`` to the gripper (pick), or detach (place)."""

    schema_name = "smmp.control.AttachRequest"
    op: Literal["attach", "detach"]
    object: str
    link: str | None = None
    tolerance: float = Field(default=0.03, gt=0, le=0.2, description="m")


class AttachReply(Message):
    schema_name = "smmp.control.AttachReply"
    ok: bool
    reason: Text | None = None
    distance: float | None = Field(default=None, description="gripper-to-link distance (m)")
    stamp: float | None = Field(default=None, description="simulation time it took effect (s)")
