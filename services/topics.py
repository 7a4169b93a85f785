"""Key expressions of the bus, relative to the root (``smmp`` by default).

Layout: ``<robot-or-world>/<service>/<topic>``; liveliness tokens live under ``health/``.
"""

from __future__ import annotations

__all__ = [
    "ALIVE",
    "ATTACH",
    "CLOCK",
    "CONTACTS",
    "EVENTS",
    "EXECUTE",
    "FACTS",
    "FACTS_SNAPSHOT",
    "GOAL_QUERY",
    "GOAL_STATUS",
    "GOAL_SUBMIT",
    "GROUND_TRUTH",
    "INTERVENE",
    "MOTION_PLAN",
    "MPC_COMMAND",
    "MPC_PREDICTION",
    "MPC_PROGRESS",
    "MPC_RESULT",
    "MPC_STATS",
    "STATUS",
    "TASK_PLAN",
    "TRACKED",
]

GROUND_TRUTH = "world/sim/ground_truth"
CLOCK = "world/sim/clock"
CONTACTS = "world/sim/contacts"
ATTACH = "world/sim/attach"  # queryable
INTERVENE = "world/sim/intervene"  # queryable
TRACKED = "world/perception/tracked"
FACTS = "world/state_validator/facts"
FACTS_SNAPSHOT = "world/state_validator/snapshot"  # queryable
GOAL_SUBMIT = "robot/task_planner/goals/submit"  # queryable
GOAL_QUERY = "robot/task_planner/goals/get"  # queryable
GOAL_STATUS = "robot/task_planner/goal_status"
TASK_PLAN = "robot/task_planner/plan"
MOTION_PLAN = "robot/motion_planner/plan"  # queryable
EXECUTE = "robot/mpc/execute"
MPC_COMMAND = "robot/mpc/command"
MPC_PREDICTION = "robot/mpc/prediction"
MPC_PROGRESS = "robot/mpc/progress"
MPC_RESULT = "robot/mpc/result"
MPC_STATS = "robot/mpc/stats"
EVENTS = "events"
ALIVE = "health"  # liveliness tokens: health/<service>
STATUS = "status"  # Health messages: status/<service>
