"""Motion-plan requests and replies, and the time-parameterized whole-body trajectory."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, model_validator

from schemas.base import Message
from schemas.geometry import Bounded
from schemas.limits import MAX_DOF, MAX_TRAJECTORY_POINTS, Text
from schemas.world import GroundTruth

__all__ = [
    "MotionPlanError",
    "MotionPlanReply",
    "MotionPlanRequest",
    "PlanFailureKind",
    "Trajectory",
]

Row = Annotated[list[Bounded], Field(max_length=MAX_DOF)]  # one time step's columns
PlanFailureKind = Literal[
    "infeasible", "unknown_object", "invalid_request", "timed_out", "internal"
]
"""Why a motion plan failed: no feasible plan, an unknown object, a request that cannot be
planned as asked, the budget ran out, or the planner's own error."""


class Trajectory(Message):
    """A time-parameterized VKC trajectory x(t) = [q_B, q_M, q_O].

    ``joint_names`` names the columns: ``base_x``, ``base_y``, ``base_theta``, the six arm joints,
    then the manipulated object's joints (for an articulated place). Base coordinates are in the
    world frame; velocities and accelerations are time derivatives of the columns.
    """

    schema_name = "smmp.motion.Trajectory"
    joint_names: list[str] = Field(min_length=9, max_length=MAX_DOF)
    times: list[float] = Field(min_length=2, max_length=MAX_TRAJECTORY_POINTS)
    positions: list[Row] = Field(max_length=MAX_TRAJECTORY_POINTS)
    velocities: list[Row] = Field(max_length=MAX_TRAJECTORY_POINTS)
    accelerations: list[Row] = Field(max_length=MAX_TRAJECTORY_POINTS)
    action: Literal["pick", "place"]
    object: str
    link: str = Field(description="the attachable link the gripper grasps or holds")
    target: str | None = None
    articulated: bool = False
    base_speed_limit: float = Field(gt=0, description="m/s, Table I: 0.8 pick, 0.5 place")

    @model_validator(mode="after")
    def _consistent(self) -> Trajectory:
        n, m = len(self.times), len(self.joint_names)
        for name in ("positions", "velocities", "accelerations"):
            rows = getattr(self, name)
            if len(rows) != n or any(len(r) != m for r in rows):
                raise ValueError(f"{name} must be {n} rows of {m} values")
        if any(b <= a for a, b in zip(self.times, self.times[1:], strict=False)):
            raise ValueError("times must increase strictly")
        return self


class MotionPlanRequest(Message):
    """Plan one action from the given world state."""

    schema_name = "smmp.motion.MotionPlanRequest"
    schema_version = 2  # 2: then_target
    request_id: str
    action: Literal["pick", "place"]
    object: str
    target: str | None = Field(
        default=None,
        description="place: a support or container (rigid object), or 'open'/'closed' (door)",
    )
    then_target: str | None = Field(
        default=None,
        description="pick: where the task plan puts the object next, so that the grasp suits "
        "that place (from above into a drawer, from the side into a cabinet)",
    )
    world: GroundTruth
    timeout: float = Field(default=20.0, gt=0, le=600, description="wall-clock budget (s)")
    seed: int = 0


class MotionPlanError(Message):
    schema_name = "smmp.motion.MotionPlanError"
    kind: PlanFailureKind
    reason: Text


class MotionPlanReply(Message):
    schema_name = "smmp.motion.MotionPlanReply"
    request_id: str
    ok: bool
    trajectory: Trajectory | None = None
    error: MotionPlanError | None = None
    planning_time: float = Field(default=0.0, ge=0, description="wall time (s)")
    iterations: int = 0
    attempts: int = 0

    @model_validator(mode="after")
    def _exactly_one(self) -> MotionPlanReply:
        if self.ok != (self.trajectory is not None) or self.ok == (self.error is not None):
            raise ValueError("a reply carries a trajectory when ok, an error otherwise")
        return self
