"""The planning pipeline, the same for every action: candidates -> SCO -> time
parameterization -> dense check.

1. **Candidates.** Each goal candidate of the :class:`PlanProblem`, best first, gets a seed path
   (goal IK, the base path, interpolation; or the problem's own, e.g. the door's arc); seeds
   deeper in collision than ``defer_violation`` wait until the shallow ones have been tried,
   shallowest first.
2. **SCO** on the VKC from the seed (``sco.optimize``).
3. **Time parameterization** of the optimized waypoints under Table I's limits (``timing``):
   the spline and the shape-preserving interpolant, the faster of those that pass step 4.
4. **Dense check** of the timed path with coal (``dense_check``); a contact between the SCO's
   samples sends the candidate back to step 2 with denser continuous checks.

The first candidate through every step is the plan; a :class:`PlanFailure` says why none was.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Iterator
from dataclasses import dataclass, replace

import numpy as np
import pinocchio as pin

from schemas import Trajectory
from services.core.ik import IkOptions, solve_ik
from services.core.robot_model import ARM_JOINTS, BASE_JOINTS, ROBOT_DOF
from services.motion_planner.collisions import CollisionModel
from services.motion_planner.dense_check import first_contact
from services.motion_planner.failures import PlanFailure
from services.motion_planner.goals import GoalSet
from services.motion_planner.options import PlannerOptions
from services.motion_planner.problem import PlanJob, PlanProblem
from services.motion_planner.sco import ScoResult, ScoStatus, optimize
from services.motion_planner.seed_path import seed_path
from services.motion_planner.timing import TimedPath, TimingLimits, time_parameterize
from services.motion_planner.vkc import Vkc

__all__ = ["Candidate", "PlanOutcome", "optimize_and_time", "run_pipeline", "seeded_candidates"]

log = logging.getLogger("smmp.motion_planner")

RETREAT_WAYPOINTS = 3  # waypoints of the back-off before transit
RETREAT_MIN_CLEARANCE = -0.005  # m: a retreat deeper in contact than this is not used


@dataclass
class PlanOutcome:
    """A plan and what made it: the timed trajectory (message and arrays), the SCO's waypoints and
    result, the chain and collision model it was planned on, the candidates tried and the wall
    time (s)."""

    trajectory: Trajectory
    timed: TimedPath
    waypoints: np.ndarray
    vkc: Vkc
    collisions: CollisionModel
    sco: ScoResult
    attempts: int
    planning_time: float


@dataclass(frozen=True)
class Candidate:
    """A goal candidate (``attempt``: its rank, from 1) with its seed path (T x nq) and the
    other seeds to start the SCO from if it fails from that one, in order."""

    attempt: int
    goal: GoalSet
    seed: np.ndarray
    alternates: tuple[np.ndarray, ...] = ()


def run_pipeline(
    problem: PlanProblem,
    bounds: tuple[np.ndarray, np.ndarray],
    options: PlannerOptions,
    rng: np.random.Generator,
    deadline: float | None,
) -> PlanOutcome:
    """The first candidate of ``problem`` through SCO, timing and the dense check; ``bounds``:
    the room (m), ``deadline``: a ``time.monotonic()`` by which to give up.

    Each candidate from its own seed first; where none gets through, the candidates again
    from their other seeds, in order (so a plan that the first seeds find is the same as
    without them, and a seed the SCO stays in collision from is not the end of its goal)."""
    failures: list[str] = []
    others: list[tuple[Candidate, int, np.ndarray]] = []
    for candidate in seeded_candidates(problem, bounds, options, rng, failures):
        others += [(candidate, n, s) for n, s in enumerate(candidate.alternates, start=2)]
        outcome = _try_seed(problem, candidate, candidate.seed, options, deadline, failures)
        if outcome is not None:
            return outcome
    for candidate, number, seed in others:
        outcome = _try_seed(problem, candidate, seed, options, deadline, failures, number)
        if outcome is not None:
            return outcome
    raise PlanFailure("infeasible", "; ".join(failures) or "no goal candidate")


def _try_seed(
    problem: PlanProblem,
    candidate: Candidate,
    seed: np.ndarray,
    options: PlannerOptions,
    deadline: float | None,
    failures: list[str],
    number: int = 1,
) -> PlanOutcome | None:
    """The candidate's plan from ``seed`` (its ``number``-th), or None with the reason told in
    ``failures``; raises if the budget ran out."""
    if deadline is not None and time.monotonic() > deadline:
        raise PlanFailure("timed_out", "the planning budget ran out")
    try:
        return optimize_and_time(problem, candidate, seed, options, deadline)
    except PlanFailure as failure:
        if failure.kind == "timed_out":
            raise
        which = f"candidate {candidate.attempt}" + (f" seed {number}" if number > 1 else "")
        log.info("%s failed: %s", which, failure.reason)
        failures.append(f"{which}: {failure.reason}")
        return None


def seeded_candidates(
    problem: PlanProblem,
    bounds: tuple[np.ndarray, np.ndarray],
    options: PlannerOptions,
    rng: np.random.Generator,
    failures: list[str],
) -> Iterator[Candidate]:
    """The problem's candidates with their seed paths, best first; seeds deep in collision
    last, shallowest first. A candidate without a collision-free goal IK is told in
    ``failures`` and skipped."""
    if problem.seed_path is not None:
        yield Candidate(1, problem.goals[0], problem.seed_path)
        return
    keys0, counts0 = [problem.x0], []
    if problem.retreat_lift is not None:
        # backed off along the approach and raised; else straight up (what stands beside the
        # object, e.g. another box on the same table, may be in the way back)
        for distance, lift in (
            (options.retreat, problem.retreat_lift),
            (0.0, problem.retreat_lift + options.retreat / 2),
        ):
            back = _retreat(problem.vkc, problem.x0, distance, lift)
            if back is not None and problem.collisions.clearance(back)[0] > RETREAT_MIN_CLEARANCE:
                keys0.append(back)
                counts0.append(RETREAT_WAYPOINTS)
                break
    deferred = []
    for attempt, (goal, approach) in enumerate(
        zip(problem.goals, problem.approach, strict=True), start=1
    ):
        seeded = seed_path(
            problem.vkc,
            problem.collisions,
            goal,
            keys0,
            counts0,
            approach,
            bounds,
            options.seed_path,
            rng,
            problem.reach,
            problem.nearest_turns,
        )
        if seeded is None:
            failures.append(f"candidate {attempt}: no collision-free IK of the goal")
        elif seeded.violation > options.defer_violation:
            deferred.append((seeded.violation, attempt, goal, seeded))
        else:
            yield Candidate(attempt, goal, seeded.waypoints, seeded.alternates)
    for _violation, attempt, goal, seeded in sorted(deferred, key=lambda d: d[0]):
        yield Candidate(attempt, goal, seeded.waypoints, seeded.alternates)


def _retreat(vkc: Vkc, x0: np.ndarray, distance: float, lift: float) -> np.ndarray | None:
    """The arm backed ``distance`` m along the TCP's approach axis and raised ``lift`` m, the
    base fixed; None if the IK does not get there."""
    back = vkc.frame_pose(x0, vkc.tcp_frame) * pin.SE3(np.eye(3), np.array([0, 0, -distance]))
    back.translation[2] += lift
    active = np.ones(vkc.nq, bool)
    active[:3] = False
    options = IkOptions(max_iterations=80, damping=1e-4)
    res = solve_ik(vkc.model, vkc.ik_data, vkc.tcp_frame, back, x0, options, active)
    return res.q if res.success else None


def optimize_and_time(
    problem: PlanProblem,
    candidate: Candidate,
    seed: np.ndarray,
    options: PlannerOptions,
    deadline: float | None,
) -> PlanOutcome:
    """SCO from ``seed`` (T x nq, one of the candidate's), then timing and the dense check; a
    contact between the SCO's samples re-optimizes from that solution with twice as dense
    continuous checks."""
    vkc, collisions, job = problem.vkc, problem.collisions, problem.job
    X, bad = seed, "not checked"
    sco = replace(options.sco, max_qp_solves=options.candidate_qp_solves)
    for _refine in range(options.max_refinements):
        result = optimize(vkc, collisions, candidate.goal, X, sco, deadline)
        if result.status is ScoStatus.timed_out:
            raise PlanFailure("timed_out", "the planning budget ran out while optimizing")
        if result.status is ScoStatus.over_budget and not result.success:
            raise PlanFailure("infeasible", f"not done in {sco.max_qp_solves} QP solves")
        if not result.success:
            raise PlanFailure("infeasible", f"trajectory optimization: {result.describe()}")
        timed, problem_found = _fastest_clear_timing(result.X, job, vkc, collisions, options)
        if timed is not None:
            traj = _trajectory(job, vkc, timed)
            return PlanOutcome(
                traj, timed, result.X, vkc, collisions, result, candidate.attempt, 0.0
            )
        bad = problem_found
        log.info("dense check: %s; re-optimizing with denser continuous checks", bad)
        # the continuous path grazes something between the optimizer's samples: sample
        # segments twice as densely and go on from this solution
        X = result.X
        sco = replace(sco, sweep_step=sco.sweep_step / 2, max_interior=2 * sco.max_interior)
    raise PlanFailure("infeasible", f"the timed path stays in collision: {bad}")


def _fastest_clear_timing(
    X: np.ndarray, job: PlanJob, vkc: Vkc, collisions: CollisionModel, options: PlannerOptions
) -> tuple[TimedPath | None, str]:
    """The spline through the waypoints, and PCHIP: the faster of those that pass the dense
    check (toppra can crawl along a spline that bends sharply), or None and the contact."""
    limits = TimingLimits(base_speed=job.speed)
    if vkc.nq > ROBOT_DOF:  # the object's joint no faster than its own URDF says (a drawer)
        limits = replace(limits, object_speed=min(limits.object_speed, vkc.velocity_limit[-1]))
    steps = np.abs(np.diff(X, axis=0)).sum(axis=0)
    bound = float(np.max(steps / limits.velocity(X.shape[1])))
    bad, timed = "not checked", None
    for shape_preserving in (False, True):
        candidate = time_parameterize(
            X, limits, options.dt, bounds=(vkc.lower, vkc.upper), shape_preserving=shape_preserving
        )
        contact = first_contact(collisions, candidate.positions, options.dense_step)
        if contact is not None:
            bad = contact
            continue
        if timed is None or candidate.duration < timed.duration:
            timed = candidate
        if timed.duration < 3.0 * bound + 3.0:
            break
    return timed, bad


def _trajectory(job: PlanJob, vkc: Vkc, timed: TimedPath) -> Trajectory:
    names = list(BASE_JOINTS + ARM_JOINTS)
    if vkc.nq > ROBOT_DOF:
        names.append(f"{job.name}/{vkc.object_joint}")
    return Trajectory(
        joint_names=names,
        times=timed.times.tolist(),
        positions=timed.positions.tolist(),
        velocities=timed.velocities.tolist(),
        accelerations=timed.accelerations.tolist(),
        action=job.action,
        object=job.name,
        link=job.link,
        target=job.target,
        articulated=vkc.nq > ROBOT_DOF,
        base_speed_limit=job.speed,
    )
