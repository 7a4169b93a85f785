"""The motion_planner service: whole-body trajectory optimization on the VKC (Sec. II-B).

The package's API: :class:`MotionPlanner` (``plan`` an action from a world snapshot) with its
:class:`PlannerOptions`, the :class:`PlanOutcome` it returns and the :class:`PlanFailure` it
raises; the :class:`PlanProblem` an action's builder makes and the pipeline runs
(:func:`run_pipeline`); the VKC it plans on (:func:`build_vkc`, :class:`Vkc`) and its
:class:`Kinematics`; and the SCO's result and status (:class:`ScoResult`, :class:`ScoStatus`).
"""

from services.motion_planner.failures import PlanFailure
from services.motion_planner.kinematics import Kinematics, StaleKinematics
from services.motion_planner.options import PlannerOptions
from services.motion_planner.pipeline import PlanOutcome, run_pipeline
from services.motion_planner.planner import MotionPlanner
from services.motion_planner.problem import PlanJob, PlanProblem
from services.motion_planner.sco import ScoOptions, ScoResult, ScoStatus
from services.motion_planner.vkc import Vkc, VkcKind, build_vkc

__all__ = [
    "Kinematics",
    "MotionPlanner",
    "PlanFailure",
    "PlanJob",
    "PlanOutcome",
    "PlanProblem",
    "PlannerOptions",
    "ScoOptions",
    "ScoResult",
    "ScoStatus",
    "StaleKinematics",
    "Vkc",
    "VkcKind",
    "build_vkc",
    "run_pipeline",
]
