"""The motion planner's settings, one dataclass over the pipeline's stages."""

from __future__ import annotations

from dataclasses import dataclass, field

from services.core.table1 import TABLE_I
from services.motion_planner.collisions import CollisionOptions
from services.motion_planner.sco import ScoOptions
from services.motion_planner.seed_path import SeedOptions

__all__ = ["PlannerOptions"]


@dataclass(frozen=True)
class PlannerOptions:
    """The motion planner's settings: the SCO's and the collision model's, Table I's base speeds
    (m/s), candidates per plan, the seed path's sampling, the retreat before transit (m), the
    dense check's step (m or rad), the trajectory's sample period (s) and how many QP solves
    one candidate's optimization may take."""

    sco: ScoOptions = field(default_factory=ScoOptions)
    collision: CollisionOptions = field(default_factory=CollisionOptions)
    pick_speed: float = TABLE_I.linear_pick  # m/s
    place_speed: float = TABLE_I.linear_place  # m/s
    max_candidates: int = 5
    seed_path: SeedOptions = field(default_factory=SeedOptions)
    retreat: float = 0.08  # m the gripper backs off before transit
    # m, summed over the seed's waypoints: seeds deeper in collision than this are tried
    # last (measured over 200 plans: every seed past 3.9 m failed, costing 2-5 s each)
    defer_violation: float = 3.5
    dense_step: float = 0.015  # m or rad between densely checked configurations
    dt: float = 0.05  # s between trajectory samples (the MPC's period)
    max_refinements: int = 3  # SCO runs per candidate, each with denser continuous checks
    # QP solves a candidate's optimization may take while others wait: one whose seed the SCO
    # cannot get out of collision (an arm swung through a wall from a base beside it) took 25 s
    # and the whole budget, and the candidates after it were never tried. A count, not seconds
    # (a 10 s budget made a slower machine plan another grasp); the stories' plans that
    # converged took at most 38 (household, kitchen, studio, closet; 2026-12-18)
    candidate_qp_solves: int = 50
