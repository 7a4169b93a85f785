"""Delay compensation: the tracked state one control period on, as the command already given
moves it.

In pipelined lockstep (``ClockTick.command_delay`` 1) the answer to the tick at t_k drives the
period from t_{k+1}; over [t_k, t_{k+1}] the robot runs on the answer to the tick before,
u_{k-1}, which this tick can no longer change. So the tick is solved from the state predicted
at t_{k+1} with the OCP's own model (Eq. 1 for the base, integrators for the arm):

    base_{k+1} = integrate_base(base_k, u_base, dt),    arm_{k+1} = clip(arm_k + u_arm dt),

each tracked person walks on at the estimated velocity for the period, and each
articulated object's joints move on at the rate measured since the state before (``previous``):
a door Alg. 1 leads turns with the hand, and left where it was measured the arm's dampers
saw it a period behind the arm (the forearm touched Fig. 5b's door 61 steps in a row). The
drives reach a command within half a period (their acceleration bounds are twice the MPC's),
so the prediction is off by at most |du| dt / 4 per DoF: 1.6 mm for the largest change the MPC
commands in a tick (2.5 m/s^2 x 0.05 s). Object poses stay as measured: the one held moves
with the hand, which the OCP models.
"""

from __future__ import annotations

import numpy as np

from schemas import TrackedState
from services.core.base_motion import integrate_base

__all__ = ["predict_tracked"]


def predict_tracked(
    state: TrackedState,
    command: np.ndarray,
    dt: float,
    arm_lower: np.ndarray,
    arm_upper: np.ndarray,
    previous: TrackedState | None = None,
) -> TrackedState:
    """``state`` advanced by ``dt`` s (s) under the 9-DoF velocity ``command`` [vx, vy, wz
    (base frame, m/s, rad/s), six arm rates (rad/s)], the arm kept within its joint limits
    (rad); stamped ``dt`` later. A stale robot is left as measured (it brakes anyway). The
    objects' joints move on at their rate from ``previous`` (an earlier state of the same
    run), if given."""
    u = np.asarray(command, dtype=float)
    robot = state.robot
    if not state.robot_stale:
        base = integrate_base(np.asarray(robot.base, dtype=float), u[:3], dt)
        arm = np.clip(np.asarray(robot.arm, dtype=float) + u[3:] * dt, arm_lower, arm_upper)
        robot = robot.model_copy(
            update={
                "base": base.tolist(),
                "arm": arm.tolist(),
                "base_velocity": u[:3].tolist(),
                "arm_velocity": u[3:].tolist(),
            }
        )
    people = [
        p
        if p.stale
        else p.model_copy(
            update={
                "position": [p.position[0] + p.velocity[0] * dt, p.position[1] + p.velocity[1] * dt]
            }
        )
        for p in state.pedestrians
    ]
    return state.model_copy(
        update={
            "stamp": state.stamp + dt,
            "robot": robot,
            "pedestrians": people,
            "objects": _objects_ahead(state, previous, dt),
        }
    )


def _objects_ahead(state: TrackedState, previous: TrackedState | None, dt: float) -> list:
    """The objects with their joints moved on for ``dt`` at the rate since ``previous``."""
    elapsed = state.stamp - previous.stamp if previous is not None else 0.0
    if previous is None or previous.epoch != state.epoch or elapsed <= 0.0:
        return state.objects
    before = {o.name: o.joints for o in previous.objects}
    ahead = []
    for obj in state.objects:
        was = before.get(obj.name)
        if not obj.joints or not was or obj.stale:
            ahead.append(obj)
            continue
        joints = {
            name: value + (value - was.get(name, value)) * dt / elapsed
            for name, value in obj.joints.items()
        }
        ahead.append(obj.model_copy(update={"joints": joints}))
    return ahead
