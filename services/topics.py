"""Every key of the bus, what travels on it, and how it is delivered: the one topic table.

A :class:`Topic` is a key (relative to the root, ``smmp`` by default), the message model it
carries and its :class:`Delivery`; a :class:`Service` is a queryable's key with its request
and reply models. Nodes, ports and clients take these objects, never a key string, so a key
and its model are paired here once. Layout: ``<robot-or-world>/<service>/<topic>``;
liveliness tokens live under ``health/<service>``, health reports under ``status/<service>``.

The README's delivery table is :func:`delivery_table`'s output (a test checks it).
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum
from typing import Generic, TypeVar

from schemas import (
    ActionProgress,
    ActionResult,
    AttachReply,
    AttachRequest,
    ClockTick,
    ContactReport,
    Event,
    ExecuteAction,
    FactSet,
    FactsQuery,
    GoalAccepted,
    GoalQuery,
    GoalRequest,
    GoalStatus,
    GroundTruth,
    Health,
    InterventionCommand,
    InterventionReply,
    Message,
    MotionPlanReply,
    MotionPlanRequest,
    MpcPrediction,
    SolveStats,
    TaskPlan,
    TrackedState,
    VelocityCommand,
)

__all__ = [
    "ALL_SERVICES",
    "ALL_TOPICS",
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
    "SERVICE_NAMES",
    "TASK_PLAN",
    "TRACKED",
    "Delivery",
    "Service",
    "Topic",
    "alive",
    "clock_hold",
    "delivery_table",
    "health",
]

M = TypeVar("M", bound=Message)
Q = TypeVar("Q", bound=Message)
R = TypeVar("R", bound=Message)


class Delivery(StrEnum):
    """What zenoh may do with a sample under congestion."""

    LATEST = "latest"  # may drop it: the next sample supersedes it
    LOSSLESS = "lossless"  # never: the put waits for room (commands, results, plans, events)
    LOCKSTEP = "lockstep"  # lossless in lockstep, where a lost sample stalls the handshake


@dataclass(frozen=True)
class Topic(Generic[M]):
    """A published stream: ``key`` carries ``model``, delivered as ``delivery``."""

    key: str
    model: type[M]
    delivery: Delivery
    express: bool = False  # sent at once, not batched: the control loop's latency path
    doc: str = ""

    def lossless(self, lockstep: bool) -> bool:
        return self.delivery is Delivery.LOSSLESS or (
            self.delivery is Delivery.LOCKSTEP and lockstep
        )


@dataclass(frozen=True)
class Service(Generic[Q, R]):
    """A queryable: ``request`` in, one ``reply`` (or an error) out."""

    key: str
    request: type[Q]
    reply: type[R]
    doc: str = ""


GROUND_TRUTH = Topic(
    "world/sim/ground_truth", GroundTruth, Delivery.LOCKSTEP, doc="the world, 200 Hz"
)
CLOCK = Topic("world/sim/clock", ClockTick, Delivery.LOCKSTEP, doc="each step; control ticks")
CONTACTS = Topic("world/sim/contacts", ContactReport, Delivery.LOSSLESS, doc="contacts, 20 Hz")
TRACKED = Topic(
    "world/perception/tracked",
    TrackedState,
    Delivery.LOCKSTEP,
    express=True,
    doc="tracked poses, 200 Hz",
)
FACTS = Topic("world/state_validator/facts", FactSet, Delivery.LOSSLESS, doc="on change")
GOAL_STATUS = Topic("robot/task_planner/goal_status", GoalStatus, Delivery.LOSSLESS)
TASK_PLAN = Topic("robot/task_planner/plan", TaskPlan, Delivery.LOSSLESS)
EXECUTE = Topic("robot/mpc/execute", ExecuteAction, Delivery.LOSSLESS, doc="start or cancel")
MPC_COMMAND = Topic(
    "robot/mpc/command", VelocityCommand, Delivery.LOCKSTEP, express=True, doc="20 Hz"
)
MPC_PREDICTION = Topic("robot/mpc/prediction", MpcPrediction, Delivery.LATEST, doc="5 Hz")
MPC_PROGRESS = Topic("robot/mpc/progress", ActionProgress, Delivery.LATEST, doc="5 Hz")
MPC_RESULT = Topic("robot/mpc/result", ActionResult, Delivery.LOSSLESS)
MPC_STATS = Topic("robot/mpc/stats", SolveStats, Delivery.LATEST, doc="each solve")
EVENTS = Topic("events", Event, Delivery.LOSSLESS, doc="what a person would want to know")

ATTACH = Service("world/sim/attach", AttachRequest, AttachReply, doc="close or open the gripper")
INTERVENE = Service("world/sim/intervene", InterventionCommand, InterventionReply)
FACTS_SNAPSHOT = Service(
    "world/state_validator/snapshot", FactsQuery, FactSet, doc="facts at or after a time"
)
GOAL_SUBMIT = Service("robot/task_planner/goals/submit", GoalRequest, GoalAccepted)
GOAL_QUERY = Service(
    "robot/task_planner/goals/get",
    GoalQuery,
    GoalStatus,
    doc="one goal by id (without one, a GoalList of the newest)",
)
MOTION_PLAN = Service("robot/motion_planner/plan", MotionPlanRequest, MotionPlanReply)

SERVICE_NAMES = (  # each one's liveliness token is health/<name>
    "sim",
    "perception",
    "state_validator",
    "task_planner",
    "motion_planner",
    "mpc",
    "gateway",
    "recorder",
)

ALL_TOPICS: tuple[Topic, ...] = (
    GROUND_TRUTH,
    CLOCK,
    CONTACTS,
    TRACKED,
    FACTS,
    GOAL_STATUS,
    TASK_PLAN,
    EXECUTE,
    MPC_COMMAND,
    MPC_PREDICTION,
    MPC_PROGRESS,
    MPC_RESULT,
    MPC_STATS,
    EVENTS,
)
ALL_SERVICES: tuple[Service, ...] = (
    ATTACH,
    INTERVENE,
    FACTS_SNAPSHOT,
    GOAL_SUBMIT,
    GOAL_QUERY,
    MOTION_PLAN,
)


def health(service: str = "*") -> Topic[Health]:
    """Health reports of one service (``*``: of all), each ``health_period`` s."""
    return Topic(f"status/{service}", Health, Delivery.LATEST)


def alive(service: str = "*") -> str:
    """The key of a service's liveliness token (``*``: of every service's)."""
    return f"health/{service}"


def clock_hold(holder: str = "*") -> str:
    """The key of a liveliness token that holds the lockstep clock (``*``: any such token).

    While one is up, a lockstep simulator does not step past its next control tick: a motion
    planner holds the clock while it plans, so simulated time (and the pedestrians) wait for
    the plan, the stack idles instead of simulating a robot that stands still, and the plan's
    wall time does not change what happens in the world. A token vanishes with its session,
    so a planner that dies releases the clock."""
    return f"clock/hold/{holder}"


def delivery_table() -> str:
    """The Markdown table of every topic and service, as the README shows it."""
    rows = ["| key | carries | delivery |", "|---|---|---|"]
    for t in ALL_TOPICS:
        how = t.delivery.value + (", express" if t.express else "")
        rows.append(f"| `{t.key}` | `{t.model.__name__}` | {how} |")
    for s in ALL_SERVICES:
        rows.append(
            f"| `{s.key}` (query) | `{s.request.__name__}` -> `{s.reply.__name__}` | reply |"
        )
    rows.append("| `status/<service>` | `Health` | latest |")
    return "\n".join(rows)
