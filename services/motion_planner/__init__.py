"""The motion_planner service: whole-body trajectory optimization on the VKC (Sec. II-B).

The package's API: :class:`MotionPlanner` (``plan`` an action from a world snapshot) with its
:class:`PlannerOptions`, the :class:`PlanOutcome` it returns and the :class:`PlanFailure` it
raises; the VKC it plans on (:func:`build_vkc`, :class:`Vkc`); and the SCO's result and status
(:class:`ScoResult`, :class:`ScoStatus`).
"""

from services.motion_planner.planner import MotionPlanner, PlanFailure, PlannerOptions, PlanOutcome
from services.motion_planner.sco import ScoOptions, ScoResult, ScoStatus
from services.motion_planner.vkc import Vkc, VkcKind, build_vkc

__all__ = [
    "MotionPlanner",
    "PlanFailure",
    "PlanOutcome",
    "PlannerOptions",
    "ScoOptions",
    "ScoResult",
    "ScoStatus",
    "Vkc",
    "VkcKind",
    "build_vkc",
]
