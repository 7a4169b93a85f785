"""The MPC's parameters: Table I of the paper, and the few the paper leaves open."""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from services.core.table1 import TABLE_I
from services.mpc.barrier import Barrier
from services.mpc.detour import DetourSettings
from services.mpc.scene_shield import ShieldSettings

__all__ = ["MpcOptions"]


@dataclass(frozen=True)
class MpcOptions:
    """The MPC's parameters: Table I's horizon (s), period (s), iterations, velocity limits and
    weights, the barriers of Eqs. 5-9, how many pedestrians, walls and furniture pieces the OCP
    models, acceleration limits, and the staleness after which the robot stops."""

    horizon: float = 5.0  # s (Table I)
    dt: float = 0.05  # s (Table I); also the control period, 20 Hz
    max_iterations: int = 30  # Ipopt's limit (Table I); the RTI does one step per tick
    linear_pick: float = TABLE_I.linear_pick  # m/s
    linear_place: float = TABLE_I.linear_place  # m/s
    angular: float = TABLE_I.angular  # rad/s, heading and arm joints
    q_position: float = 10.0  # Q_z(1,2)
    q_heading: float = 15.0  # Q_z(3)
    q_arm: float = 20.0  # Q_z(4:9)
    q_du_linear: float = 2.0  # Q_du(1,2)
    q_du_angular: float = 5.0  # Q_du(3:9)
    q_terminal: float = 1e5  # Q_N
    q_pedestrian: float = 15.0  # Q_p
    q_planar: float = 9.0  # Q_pi
    q_attachment: float = 7.5  # Q_a
    pedestrian_barrier: Barrier = field(default_factory=lambda: Barrier(0.1, 30.0, 0.15))
    wall_barrier: Barrier = field(default_factory=lambda: Barrier(0.1, 40.0, 0.05))
    # furniture faces guard only against deviations: the planner keeps its own clearance.
    # Steep (150/m) so that at the plan's margin below it pushes nothing: at 50/m with a
    # 0.12 m margin the Fig. 5a pick stopped 2 cm short of its goal
    furniture_barrier: Barrier = field(default_factory=lambda: Barrier(0.1, 150.0, 0.0))
    # m: where the plan's base comes nearer a piece than this, the furniture barrier moves
    # with the plan (terms/furniture.py): the robot may come as near as its plan, not nearer
    furniture_plan_margin: float = 0.08
    # Q (1/m^2) of a base sphere's penetration squared into a wall or a piece of furniture
    # (beyond the plan's own overlap; 0: no such term): Eq. 5's barriers are flat a few
    # centimetres in, so a person walking at a robot pressed against a wall pushes it on
    # through the wall. With ``scene_shield``: see there
    q_penetration: float = 1e4
    attachment_barrier: Barrier = field(default_factory=lambda: Barrier(0.1, 60.0, 0.01))
    # the base's path around people the reference walks into, searched before the solve
    # (detour.py; None: the reference as planned, the barriers alone)
    detour: DetourSettings | None = field(default_factory=DetourSettings)
    max_pedestrians: int = 8  # the nearest, predicted (Eq. 6); more are left to the next ticks
    max_walls: int = 4
    max_furniture: int = 3
    # the paper gives no acceleration limits. Every command, braking included, changes by at
    # most these per tick. Fig. 5's whole-body pick never asks for more than 0.6 m/s^2 and
    # 1.0 rad/s^2; Alg. 1's arm reversed at up to 20 rad/s^2 between ticks. Tighter bounds
    # (1 m/s^2, 1.5 and 2 rad/s^2) bound that too, but then 1 in 3 runs of the Fig. 6 story
    # ended with the fingers 3 mm into the door or a pick that no longer plans (see the note)
    linear_acceleration: float = 2.5  # m/s^2, base x and y
    angular_acceleration: float = 4.0  # rad/s^2, base heading
    arm_acceleration: float = 8.0  # rad/s^2, each arm joint
    stale_after: float = 0.2  # s without a fresh tracked state: safe stop
    # the fraction of its Gauss-Newton step Alg. 1's base OCP takes each tick (the
    # whole-body OCP takes the full step of the real-time iteration). With full steps the
    # base's command alternates a little from tick to tick while it leads a door; the
    # follower's rates, drawn towards the last period's (follower.FOLLOW_SMOOTHING), no
    # longer pass that on to the arm (test_mpc). Half steps also removed it, but with them
    # CI's run across hosts dropped the door from the hand within 2 s of two door openings
    base_step_fraction: float = 1.0
    # Alg. 1's arm held off the object it leads by velocity dampers (arm_clearance.py): in
    # Fig. 5b the forearm went 11 cm into the door where the base dodged. (Off until
    # 2026-12-21: across hosts in realtime the door slipped out of the hand in 3 runs of 3
    # with them. That was the late ticks' replay of the base's plan, since fixed; with the
    # dampers on, `make test-netns` passed 4 runs of 4, one beside a busy loop)
    arm_dampers: bool = True
    # every link held off the walls and the furniture, and every sphere off the people, by
    # velocity dampers on each tick's command (scene_shield.py; None: the OCP's barriers
    # alone). Without it, 11 of 16 encounters of the bench's household and kitchen seeds
    # 0-9 drove a link into a wall or the furniture (the base up to 0.33 m) to keep off the
    # people. With it (and q_penetration), 3 touched anything. Its first form, walls alone,
    # turned the wall contacts into people's: it pushed the base off a wall into a person
    scene_shield: ShieldSettings | None = field(default_factory=ShieldSettings)

    @property
    def steps(self) -> int:
        """Stages of the horizon: horizon / dt."""
        return round(self.horizon / self.dt)

    def limits(self, linear: float) -> np.ndarray:
        """Per-coordinate input bounds [vx, vy, wz, qdot x 6] at base speed ``linear``."""
        return np.array([linear, linear] + [self.angular] * 7)

    def acceleration_limits(self) -> np.ndarray:
        """Per-DoF acceleration bound [ax, ay, alpha, arm x 6] (m/s^2, rad/s^2)."""
        return np.array(
            [self.linear_acceleration] * 2
            + [self.angular_acceleration]
            + [self.arm_acceleration] * 6
        )

    def key(self) -> str:
        """A text that changes with any option the OCP is built from: part of the compiled
        linearization's cache key (the detour is searched outside the OCP)."""
        return repr(replace(self, detour=None))
