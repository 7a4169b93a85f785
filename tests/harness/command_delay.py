"""The in-process loops' command delay: what the world is given each period when each answer
drives the period after the next, as the stack's pipelined lockstep applies it."""

from __future__ import annotations

import numpy as np

from schemas import TrackedState
from services.mpc.controller import Controller
from services.mpc.tick_output import TickOutput

__all__ = ["CommandDelay"]


class CommandDelay:
    """``periods`` 0: each answer drives the next period (``Controller.tick``); 1: the period
    after (``Controller.tick_ahead``), the first period at rest."""

    def __init__(self, periods: int = 0) -> None:
        self.periods = periods
        self.driving = np.zeros(9)  # the answer that drives the coming period

    def tick(self, controller: Controller, state: TrackedState | None, now: float) -> TickOutput:
        return (controller.tick_ahead if self.periods else controller.tick)(state, now)

    def applied(self, out: TickOutput) -> np.ndarray:
        """The command the world steps the coming period with, given this tick's ``out``."""
        answer = np.concatenate([out.base, out.arm])
        if not self.periods:
            return answer
        command, self.driving = self.driving, answer
        return command
