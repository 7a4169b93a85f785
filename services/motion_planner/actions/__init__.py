"""One builder per action kind: the action on the world -> a :class:`PlanProblem`.

- :func:`pick_problem`: the robot alone reaching a movable object or an articulated handle;
- :func:`place_problem`: a carried rigid object onto a support or into a container;
- :func:`articulated_place_problem`: a held articulated object turned to open or closed.
"""

from services.motion_planner.actions.articulated import DOOR_TARGETS, articulated_place_problem
from services.motion_planner.actions.pick import pick_problem
from services.motion_planner.actions.place import place_problem

__all__ = ["DOOR_TARGETS", "articulated_place_problem", "pick_problem", "place_problem"]
