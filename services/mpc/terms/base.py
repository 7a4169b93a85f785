"""What every OCP term is: a stage parameter width, numeric values from the world, and
casadi residuals over the stage's symbols."""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass
from functools import cached_property

import casadi as ca
import numpy as np
import pinocchio as pin

from schemas import TrackedState
from services.core.clearance_grid import ClearanceGrid
from services.core.robot_model import RobotModel
from services.core.scene import Scene
from services.mpc.detour import BaseBody, base_body
from services.mpc.terms.prediction import predict_pedestrians

__all__ = ["BarrierSlots", "OcpTerm", "StageSymbols", "StageWorld"]


@dataclass(frozen=True)
class StageSymbols:
    """The symbols of one stage that a term's residuals are written in."""

    z: ca.SX  # the state (nz): base [x, y, theta] and, whole-body, the arm's six joints
    u: ca.SX | None  # the input (nz): velocities; None at the terminal stage
    u_prev: ca.SX | None  # the previous input, carried in the state (Eq. 4's smoothness)
    centres: ca.SX  # 3 x n centres of the robot's collision spheres at z (m)
    radii: np.ndarray  # (n,) their radii (m)
    base_columns: list[int]  # the columns of ``centres`` that are the base's spheres
    p: ca.SX  # this term's stage parameters (``width``)


@dataclass
class StageWorld:
    """What the terms' numeric parameters come from, for one solve over K = N + 1 stages."""

    state: TrackedState  # the tracked world
    z: np.ndarray  # the robot's state now (9)
    z_ref: np.ndarray  # (K, >= 9) the reference at each stage (an articulated place adds q_O)
    times: np.ndarray  # (K,) s, the stages' times on the reference
    scene: Scene
    robot: RobotModel
    poses: dict[str, pin.SE3]  # tracked object poses
    joints: dict[str, dict[str, float]]  # tracked joint values
    held: set[str]  # what the gripper holds: not an obstacle
    moving_box: np.ndarray | None = None  # (K, 5) the held door's footprint per stage
    pedestrian_slots: int = 0  # the nearest pedestrians predicted
    walls: ClearanceGrid | None = None  # where the predicted pedestrians stop

    @property
    def stages(self) -> int:
        return len(self.times)

    @cached_property
    def base(self) -> BaseBody:
        """The base's collision spheres in the plane, once per solve for every term."""
        return base_body(self.robot)

    @cached_property
    def people(self) -> np.ndarray:
        """(K, pedestrian_slots, 3): the nearest pedestrians predicted at the stages' times
        (x, y, radius in m; an unused slot far away), once per solve for every term."""
        times = self.times - self.times[0]
        return predict_pedestrians(
            self.state.pedestrians, self.z, times, self.pedestrian_slots, self.walls
        )


class OcpTerm(ABC):
    """One term of the OCP's cost (Eq. 3): ``width`` stage parameters; :meth:`values` fills
    them from the world (a row per stage); :meth:`stage` and :meth:`terminal` are its squared
    residuals' roots, so that J'J is a Gauss-Newton Hessian."""

    name: str = "term"
    width: int = 0

    @abstractmethod
    def stage(self, s: StageSymbols) -> list[ca.SX]:
        """The term's residuals at a stage of the horizon."""

    def terminal(self, s: StageSymbols) -> list[ca.SX]:
        """The term's residuals at the horizon's last stage (a barrier holds there too)."""
        return self.stage(s)

    @abstractmethod
    def values(self, w: StageWorld) -> np.ndarray:
        """(K, width) numeric stage parameters for one solve."""


class BarrierSlots(OcpTerm):
    """A barrier term over ``count`` slots of ``per_slot`` parameters each (pedestrians,
    walls, furniture pieces): ``weight`` Q and the barrier f_d of Eq. 5."""

    per_slot: int = 0

    def __init__(self, count: int, weight: float, barrier) -> None:
        self.count, self.width = count, count * self.per_slot
        self.weight, self.barrier = weight, barrier

    def slots(self, p: ca.SX) -> list[list[ca.SX]]:
        """The stage parameters ``p`` cut into one list per slot."""
        n = self.per_slot
        return [[p[n * j + i] for i in range(n)] for j in range(self.count)]
