"""The motion planner: an action on the world -> a collision-free, time-parameterized VKC
trajectory, or a typed failure (Sec. II-B).

An action's builder (``actions/``: pick, place of a rigid object, place of an articulated one)
makes its :class:`PlanProblem`; the pipeline (``pipeline.py``: candidates -> SCO -> timing ->
dense check) is the same for all of them.
"""

from __future__ import annotations

import time

import numpy as np

from schemas import GroundTruth
from services.core.robot_model import RobotModel, load_robot
from services.core.scene import Scene
from services.motion_planner.actions import (
    articulated_place_problem,
    pick_problem,
    place_problem,
)
from services.motion_planner.failures import PlanFailure
from services.motion_planner.options import PlannerOptions
from services.motion_planner.pipeline import PlanOutcome, run_pipeline
from services.motion_planner.problem import PlanProblem
from services.motion_planner.world import WorldSnapshot

__all__ = ["MotionPlanner", "PlanFailure", "PlanOutcome", "PlannerOptions"]


class MotionPlanner:
    """Whole-body plans on the VKC for ``pick`` and ``place`` (Sec. II-B) in one scene."""

    def __init__(
        self, scene: Scene, robot: RobotModel | None = None, options: PlannerOptions | None = None
    ) -> None:
        self.scene = scene
        self.robot = robot or load_robot(scene.robot.urdf, scene.robot.spheres)
        self.options = options or PlannerOptions()

    def problem(
        self,
        action: str,
        name: str,
        target: str | None,
        world: GroundTruth,
        then_target: str | None = None,
    ) -> PlanProblem:
        """The planning problem of ``action`` on ``name`` (to ``target``) from ``world``, built by
        the action's builder (a pick's grasps suited to its place at ``then_target`` first);
        raises :class:`PlanFailure` for a request that cannot be one."""
        if name not in self.scene.objects:
            raise PlanFailure(
                "unknown_object",
                f"unknown object {name!r}; the scene has {sorted(self.scene.objects)}",
            )
        snap = WorldSnapshot.of(world)
        scene, robot, options = self.scene, self.robot, self.options
        if action == "pick":
            return pick_problem(scene, robot, options, name, snap, then_target)
        if action == "place" and scene.objects[name].articulated is not None:
            return articulated_place_problem(scene, robot, options, name, target, snap)
        if action == "place":
            return place_problem(scene, robot, options, name, target, snap)
        raise PlanFailure("invalid_request", f"unknown action {action!r}")

    def plan(
        self,
        action: str,
        name: str,
        target: str | None,
        world: GroundTruth,
        deadline: float | None = None,
        rng_seed: int = 0,
        then_target: str | None = None,
    ) -> PlanOutcome:
        """Plan ``action`` (``pick`` or ``place``) of object ``name`` (to ``target`` for a place: a
        support, a container, or ``open``/``closed`` for an articulated object) from the tracked
        ``world``.

        ``deadline`` is a ``time.monotonic()`` by which to give up; ``rng_seed`` fixes the random
        base placements; ``then_target``: for a pick, where the object is placed next. Returns
        the :class:`PlanOutcome` of the first candidate whose trajectory passes the dense check;
        raises :class:`PlanFailure` with its kind (unknown object, invalid request, infeasible,
        timed out) otherwise."""
        start = time.monotonic()
        problem = self.problem(action, name, target, world, then_target)
        bounds = (self.scene.bounds_min, self.scene.bounds_max)
        rng = np.random.default_rng(rng_seed)
        outcome = run_pipeline(problem, bounds, self.options, rng, deadline)
        outcome.planning_time = time.monotonic() - start
        return outcome
