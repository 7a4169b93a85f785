"""What the MPC answers each tick (``TickOutput``), and the commands of the ticks whose solve
is late (``PlanReplay``: the last plan's next inputs, then a brake)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from services.core.robot_model import ROBOT_DOF
from services.mpc.solver import SolveResult

__all__ = ["PlanReplay", "TickOutput"]


@dataclass
class TickOutput:
    """One tick's answer: the base command [vx, vy, wz] (m/s, rad/s, base frame) and the arm's joint
    velocities (rad/s), the mode, and what the node publishes about it (the solve, the nearest
    pedestrian distance (m), progress in [0, 1], the tracking error, whether the action ended and
    how, and the predicted states)."""

    base: np.ndarray
    arm: np.ndarray
    mode: str  # track, hold, brake, safe_stop
    solve: SolveResult | None = None
    fallback: bool = False
    min_distance: float | None = None
    progress: float | None = None
    tracking_error: float = 0.0
    done: bool = False
    success: bool = False
    reason: str | None = None
    position_error: float | None = None
    orientation_error: float | None = None
    prediction: np.ndarray | None = None
    detour: np.ndarray | None = None  # (K, 2) m: the base's path tracked instead of the plan's


@dataclass
class PlanReplay:
    """The commands for ticks whose solve is late: the last plan's next inputs, one per tick,
    within the velocity limits and one tick's acceleration of the last command; braking once
    the plan runs out, or at once without one."""

    inputs: np.ndarray | None  # (n, 9) the plan's inputs from the tick it was solved for
    last: np.ndarray  # the last command sent (9)
    limits: np.ndarray  # velocity limits (9)
    step: np.ndarray  # the largest change per tick (9): acceleration x dt
    # brake every coordinate by the same factor: the hand's twist, linear in the 9 rates at a
    # configuration, keeps its direction (a led door's handle stays on its arc)
    uniform_brake: bool = False
    carried: int = 0  # ticks given from the plan (not braking): the reference advances by them

    def next(self) -> TickOutput:
        """The next late tick's command."""
        if self.inputs is not None and len(self.inputs) > 1:
            self.inputs = self.inputs[1:]
            u, mode = np.clip(self.inputs[0], -self.limits, self.limits), "track"
            self.carried += 1
        elif self.uniform_brake:
            self.inputs = None
            moving = np.abs(self.last) > 1e-12
            ratio = self.step[moving] / np.abs(self.last[moving])
            u, mode = self.last * max(0.0, 1.0 - float(ratio.min(initial=1.0))), "brake"
        else:
            self.inputs = None
            u, mode = np.zeros(ROBOT_DOF), "brake"
        u = np.clip(u, self.last - self.step, self.last + self.step)
        self.last = u
        return TickOutput(u[:3].copy(), u[3:].copy(), mode, fallback=mode == "track")
