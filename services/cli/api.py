"""The commands that speak to a running stack through its REST API."""

from __future__ import annotations

import json
from collections import deque
from typing import Annotated

import typer
from rich.console import Console, Group
from rich.live import Live
from rich.progress import BarColumn, Progress, TaskID, TextColumn, TimeElapsedColumn
from rich.table import Table

from schemas import Event, GoalState, GoalStatusEvent, GoalView, StreamEvent
from services.client import ApiError, Client

__all__ = ["goal", "health", "intervene", "state", "watch"]

console = Console()
errors = Console(stderr=True, soft_wrap=True)


def _client(ctx: typer.Context) -> Client:
    return ctx.obj.client()


def _refused(err: ApiError) -> typer.Exit:
    errors.print(f"[red]refused[/red] ({err.status}): {err.detail}", highlight=False)
    return typer.Exit(1)


# --- goals ---------------------------------------------------------------------------------
class GoalProgress:
    """One bar per action the goal has run (done or running) and one for the whole goal."""

    def __init__(self, progress: Progress) -> None:
        self.progress = progress
        self.whole = progress.add_task("goal", total=1.0)
        self.actions: dict[tuple[int, str], TaskID] = {}
        self.running: TaskID | None = None
        self.plans_seen = 0

    def update(self, view: GoalView) -> None:
        for plan in view.plans[self.plans_seen :]:
            self.progress.console.print(
                f"plan v{plan.version} ({plan.reason}): {', '.join(plan.actions) or '-'}",
                highlight=False,
            )
        self.plans_seen = len(view.plans)
        self.progress.update(self.whole, completed=view.progress, description=view.status)
        if view.current_action and view.status == GoalState.executing:
            key = (view.step, view.current_action)
            if key not in self.actions:
                self._finish_running()
                label = f"{view.step + 1}. {view.current_action}"
                self.actions[key] = self.running = self.progress.add_task(label, total=None)
        if view.status == GoalState.succeeded:
            self._finish_running()

    def _finish_running(self) -> None:
        if self.running is not None:
            self.progress.update(self.running, total=1.0, completed=1.0)
            self.running = None


def goal(
    ctx: typer.Context,
    facts: Annotated[list[str], typer.Argument(help='PDDL facts, e.g. "(on tea_can tea_table)"')],
    follow: Annotated[bool, typer.Option(help="follow the goal until it ends")] = True,
    timeout: Annotated[float | None, typer.Option(help="wall s to follow it")] = None,
) -> None:
    """Submit a goal, print its id, follow its plans and actions; exit 1 if it fails."""
    with _client(ctx) as api:
        try:
            view = api.submit(facts)
        except ApiError as err:
            raise _refused(err) from None
        print(view.id, flush=True)
        if not follow:
            return
        columns = (
            TextColumn("{task.description}"),
            BarColumn(),
            TextColumn("{task.percentage:>3.0f}%"),
            TimeElapsedColumn(),
        )
        with Progress(*columns, console=console, transient=False) as progress:
            bars = GoalProgress(progress)
            try:
                view = api.wait(view.id, timeout=timeout, on_update=bars.update)
            except TimeoutError as err:
                errors.print(str(err))
                raise typer.Exit(1) from None
    console.print(f"{view.status}" + (f": {view.reason}" if view.reason else ""), highlight=False)
    if view.status != GoalState.succeeded:
        raise typer.Exit(1)


# --- the world -----------------------------------------------------------------------------
intervene = typer.Typer(help="Change the world as a person would.", no_args_is_help=True)
# coordinates and velocities are often negative: "-0.45" is a number here, not an option
NUMBERS = {"ignore_unknown_options": True}


def _intervene(ctx: typer.Context, body: dict) -> None:
    with _client(ctx) as api:
        try:
            reply = api.intervene(body)
        except ApiError as err:
            raise _refused(err) from None
    print(reply.model_dump_json())


@intervene.command("move", context_settings=NUMBERS)
def move(ctx: typer.Context, object: str, x: float, y: float, z: float) -> None:
    """Put OBJECT at (X, Y, Z) m in the world frame."""
    _intervene(ctx, {"kind": "move_object", "object": object, "position": [x, y, z]})


@intervene.command("joint", context_settings=NUMBERS)
def joint(
    ctx: typer.Context,
    object: str,
    value: Annotated[float, typer.Argument(help="rad (revolute) or m (prismatic)")],
    name: Annotated[str | None, typer.Option("--joint", help="which joint")] = None,
) -> None:
    """Set an articulated OBJECT's joint (open or close a door)."""
    body = {"kind": "set_joint", "object": object, "value": value}
    _intervene(ctx, body | ({"joint": name} if name else {}))


@intervene.command("add-ped", context_settings=NUMBERS)
def add_pedestrian(
    ctx: typer.Context,
    id: str,
    x: float,
    y: float,
    vx: Annotated[float, typer.Argument()] = 0.0,
    vy: Annotated[float, typer.Argument()] = 0.0,
) -> None:
    """A pedestrian ID at (X, Y) m walking at (VX, VY) m/s."""
    body = {"kind": "add_pedestrian", "id": id, "position": [x, y], "velocity": [vx, vy]}
    _intervene(ctx, body)


@intervene.command("remove-ped", context_settings=NUMBERS)
def remove_pedestrian(ctx: typer.Context, id: str) -> None:
    """Remove the pedestrian ID."""
    _intervene(ctx, {"kind": "remove_pedestrian", "id": id})


def state(
    ctx: typer.Context,
    as_json: Annotated[bool, typer.Option("--json", help="the raw StateView")] = False,
) -> None:
    """Facts, tracked objects, the robot and pedestrians, as the gateway sees them now."""
    with _client(ctx) as api:
        view = api.state()
    if as_json:
        print(view.model_dump_json(indent=1))
        return
    stamp = "-" if view.stamp is None else f"{view.stamp:.2f} s"
    console.print(f"t = {stamp}; facts: {' '.join(view.facts) or '-'}", highlight=False)
    table = Table("object", "x", "y", "z", "stale")
    for obj in view.objects:
        p = obj.pose.position
        table.add_row(obj.name, f"{p[0]:.3f}", f"{p[1]:.3f}", f"{p[2]:.3f}", str(obj.stale))
    for ped in view.pedestrians:
        table.add_row(f"pedestrian {ped.id}", f"{ped.position[0]:.3f}", f"{ped.position[1]:.3f}")
    if view.robot is not None:
        base = view.robot.base
        table.add_row("robot base", f"{base[0]:.3f}", f"{base[1]:.3f}", f"θ {base[2]:.3f}")
    console.print(table)


def health(ctx: typer.Context) -> None:
    """Which services are up; exit 1 if any is not."""
    with _client(ctx) as api:
        view = api.health()
    table = Table("service", "up", "state")
    for name, up in view.services.items():
        state = view.states.get(name, "")
        table.add_row(name, "[green]yes[/green]" if up else "[red]no[/red]", state)
    console.print(table)
    if not view.ok:
        raise typer.Exit(1)


# --- watching ------------------------------------------------------------------------------
class EventBoard:
    """What ``watch`` shows: each goal's status and the newest events."""

    def __init__(self, rows: int) -> None:
        self.goals: dict[str, GoalStatusEvent] = {}
        self.recent: deque[Event] = deque(maxlen=rows)

    def add(self, event: StreamEvent) -> None:
        if isinstance(event, GoalStatusEvent):
            self.goals[event.goal_id] = event
        else:
            self.recent.append(event)

    def render(self) -> Group:
        goals = Table("goal", "status", "action", "progress", title="goals")
        for g in self.goals.values():
            goals.add_row(g.goal_id, g.status, g.current_action or "-", f"{g.progress:.0%}")
        events = Table("t (s)", "kind", "source", "message", title="events")
        for e in self.recent:
            events.add_row(f"{e.stamp:.1f}", e.kind, e.source, e.message)
        return Group(goals, events)


def watch(
    ctx: typer.Context,
    rows: Annotated[int, typer.Option(help="events shown")] = 20,
    count: Annotated[int | None, typer.Option(help="stop after this many events")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="one JSON line per event")] = False,
) -> None:
    """Live goal status and events from /v1/events (Ctrl-C stops)."""
    board, seen = EventBoard(rows), 0
    with _client(ctx) as api:
        live = None if as_json else Live(board.render(), console=console, auto_refresh=False)
        try:
            if live is not None:
                live.start()
            for event in api.events():
                seen += 1
                if as_json:
                    print(json.dumps(event.model_dump(mode="json")), flush=True)
                else:
                    board.add(event)
                    live.update(board.render(), refresh=True)
                if count is not None and seen >= count:
                    break
        except KeyboardInterrupt:
            pass
        finally:
            if live is not None:
                live.stop()
