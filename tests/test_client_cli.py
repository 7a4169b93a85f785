"""The typed client and the ``smmp`` CLI against a real gateway (uvicorn on loopback, over a
real bus) whose task planner is a scripted double (tests only): typed answers and refusals,
server-sent events with ids and ``Last-Event-ID`` resume, and the CLI's exit codes."""

from __future__ import annotations

import os
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
import uvicorn
from typer.testing import CliRunner

from schemas import (
    Action,
    Event,
    GoalAccepted,
    GoalQuery,
    GoalRequest,
    GoalState,
    GoalStatus,
    GoalStatusEvent,
    InterventionCommand,
    InterventionReply,
    TaskPlan,
)
from services import topics
from services.cli import app
from services.client import ApiError, Client
from services.core.scene import load_scene
from services.gateway.app import create_app
from services.gateway.bridge import GatewayBridge
from services.gateway.settings import GatewaySettings
from tests import REPO_ROOT
from tests.conftest import wait_for

FAILING_FACT = "(on tea_can desk)"  # the scripted planner fails this goal, with a reason
WHY = "no collision-free grasp"


class ScriptedPlanner:
    """Answers like the task planner; each look at a goal moves it one step along a script:
    queued -> executing ``pick cabinet`` -> executing ``place cabinet open_pose`` -> done."""

    def __init__(self, bus) -> None:
        self.bus, self.goals, self.looks = bus, {}, {}
        self.status_pub = bus.publisher(topics.GOAL_STATUS)
        bus.queryable(topics.GOAL_SUBMIT, self.submit)
        bus.queryable(topics.GOAL_QUERY, self.get)
        bus.queryable(topics.INTERVENE, self.intervene)

    def submit(self, req: GoalRequest, responder) -> None:
        goal_id = f"g{len(self.goals) + 1}"
        now = time.time()
        self.goals[goal_id] = GoalStatus(
            id=goal_id, facts=req.facts, status=GoalState.queued, created=now, updated=now
        )
        self.looks[goal_id] = 0
        responder.reply(GoalAccepted(id=goal_id, status=GoalState.queued))

    def get(self, q: GoalQuery, responder) -> None:
        goal = self.goals.get(q.id)
        if goal is None:
            responder.error(f"unknown goal {q.id!r}")
            return
        self.looks[q.id] += 1
        self._advance(goal, self.looks[q.id])
        self.status_pub.put(goal)
        responder.reply(goal)

    def _advance(self, goal: GoalStatus, look: int) -> None:
        actions = [
            Action(name="pick", args=["cabinet"]),
            Action(name="place", args=["cabinet", "open_pose"]),
        ]
        if look == 2:
            goal.plans = [
                TaskPlan(
                    goal_id=goal.id,
                    version=1,
                    actions=actions,
                    reason="initial plan",
                    planning_time=0.01,
                )
            ]
        if 2 <= look <= 3:
            goal.status, goal.action_index = GoalState.executing, look - 2
            goal.current_action = str(actions[look - 2])
            goal.progress = 0.5 * (look - 2) + 0.25
        if look == 4:
            failing = FAILING_FACT in goal.facts
            goal.status = GoalState.failed if failing else GoalState.succeeded
            goal.reason = f"pick tea_can failed 3 times: {WHY}" if failing else None
            goal.progress, goal.current_action = (goal.progress if failing else 1.0), None

    def intervene(self, cmd: InterventionCommand, responder) -> None:
        ok = cmd.intervention.kind != "move_object" or cmd.intervention.position[2] >= 0
        responder.reply(InterventionReply(accepted=ok, reason=None if ok else "under the floor"))


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def gateway(client) -> Iterator[tuple[str, GatewayBridge, ScriptedPlanner]]:
    planner = ScriptedPlanner(client)
    bridge = GatewayBridge(client, load_scene("household"))
    port = _free_port()
    server = uvicorn.Server(
        uvicorn.Config(create_app(bridge, GatewaySettings()), port=port, log_level="warning")
    )
    thread = threading.Thread(target=server.run, daemon=True)
    thread.start()
    wait_for(lambda: server.started, 10, "uvicorn")
    yield f"http://127.0.0.1:{port}", bridge, planner
    server.should_exit = True
    thread.join(10)


def _event(message: str) -> Event:
    return Event(kind="plan", source="test", message=message, wall_time=time.time())


# --- the client ----------------------------------------------------------------------------
def test_the_client_answers_with_typed_views_and_raises_typed_refusals(gateway):
    url, _, _ = gateway
    with Client(url) as api:
        view = api.submit(["(open cabinet)"])
        assert view.id == "g1" and view.status == GoalState.queued
        done = api.wait(view.id, timeout=20, poll=0.01)
        assert done.status == GoalState.succeeded and done.plans[0].actions[0] == "pick cabinet"
        assert api.intervene({"kind": "set_joint", "object": "cabinet", "value": 1.0}).accepted
        with pytest.raises(ApiError) as refused:
            api.intervene({"kind": "move_object", "object": "tea_can", "position": [1, 1, -1]})
        assert refused.value.status == 409 and "floor" in refused.value.detail
        with pytest.raises(ApiError) as unknown:
            api.submit(["(on teapot desk)"])
        assert unknown.value.status == 422 and "teapot" in unknown.value.detail
        with pytest.raises(ApiError) as missing:
            api.goal("nope")
        assert missing.value.status == 404
        assert api.health().services["mpc"] is False


def _collect(api: Client, n: int, last_event_id: str | None = None) -> list:
    got: list = []
    connected = threading.Event()

    def read() -> None:
        for event in api.events(last_event_id=last_event_id, on_connect=connected.set):
            got.append(event)
            if len(got) >= n:
                return

    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    return got, connected, reader


def test_events_carry_ids_and_a_reconnect_with_last_event_id_misses_nothing(gateway, client):
    url, bridge, _ = gateway
    pub = client.publisher(topics.EVENTS)
    first = Client(url)
    got, connected, reader = _collect(first, 3)
    assert connected.wait(10)
    for i in range(3):
        pub.put(_event(f"before {i}"))
    reader.join(10)
    assert [e.message for e in got] == ["before 0", "before 1", "before 2"]
    seen_id = first.last_event_id
    assert seen_id is not None and seen_id.startswith(bridge.run_token + "-")
    # the client is away while two more events happen
    wait_for(lambda: not bridge.listeners, 10, "the first stream to close")
    for i in range(2):
        pub.put(_event(f"while away {i}"))
    wait_for(lambda: len(bridge.history) >= 5, 10, "the gateway to have seen them")
    resumed, connected, reader = _collect(Client(url), 3, last_event_id=seen_id)
    assert connected.wait(10)
    wait_for(lambda: len(resumed) >= 2, 10, "the missed events")
    pub.put(_event("live"))
    reader.join(10)
    assert [e.message for e in resumed] == ["while away 0", "while away 1", "live"]
    # an id from another gateway run: everything the gateway remembers
    other_run, connected, reader = _collect(Client(url), 6, last_event_id="0000-3")
    reader.join(10)
    assert [e.message for e in other_run][:3] == ["before 0", "before 1", "before 2"]


def test_goal_status_is_a_typed_event_on_the_stream(gateway):
    url, _, _ = gateway
    with Client(url) as api:
        got, connected, reader = _collect(api, 2)
        assert connected.wait(10)
        goal = api.submit(["(open cabinet)"])
        api.goal(goal.id)
        reader.join(10)
    statuses = [e for e in got if isinstance(e, GoalStatusEvent)]
    assert statuses and statuses[0].goal_id == goal.id


# --- the CLI -------------------------------------------------------------------------------
def test_smmp_goal_follows_a_goal_and_exits_zero_when_it_succeeds(gateway):
    url, _, _ = gateway
    out = CliRunner().invoke(app, ["--url", url, "goal", "(open cabinet)"])
    assert out.exit_code == 0, out.output
    assert "plan v1 (initial plan): pick cabinet, place cabinet open_pose" in out.output
    assert "1. pick cabinet" in out.output and "2. place cabinet open_pose" in out.output
    assert "succeeded" in out.output


def test_smmp_goal_exits_non_zero_and_says_why_when_the_goal_fails(gateway):
    url, _, _ = gateway
    out = CliRunner().invoke(app, ["--url", url, "goal", FAILING_FACT])
    assert out.exit_code == 1, out.output
    assert "failed: pick tea_can failed 3 times: no collision-free grasp" in out.output
    refused = CliRunner().invoke(app, ["--url", url, "goal", "(on teapot desk)"])
    assert refused.exit_code == 1 and "unknown object 'teapot'" in refused.output


def test_smmp_intervene_state_and_health(gateway):
    url, _, _ = gateway
    runner = CliRunner()
    ok = runner.invoke(app, ["--url", url, "intervene", "joint", "cabinet", "1.2"])
    assert ok.exit_code == 0 and '"accepted":true' in ok.output
    refused = runner.invoke(app, ["--url", url, "intervene", "move", "tea_can", "1", "1", "-1"])
    assert refused.exit_code == 1 and "409" in refused.output
    walker = runner.invoke(
        app, ["--url", url, "intervene", "add-ped", "p1", "2.6", "2.2", "0", "-0.45"]
    )
    assert walker.exit_code == 0, walker.output
    assert runner.invoke(app, ["--url", url, "state", "--json"]).exit_code == 0
    health = runner.invoke(app, ["--url", url, "health"])
    assert health.exit_code == 1 and "mpc" in health.output


def test_smmp_watch_shows_the_events(gateway, client):
    url, bridge, _ = gateway
    pub = client.publisher(topics.EVENTS)

    def publish_when_connected() -> None:
        wait_for(lambda: bridge.listeners, 10, "watch to connect")
        pub.put(_event("plan v1 for the watcher"))

    threading.Thread(target=publish_when_connected, daemon=True).start()
    out = CliRunner().invoke(app, ["--url", url, "watch", "--count", "1", "--json"])
    assert out.exit_code == 0, out.output
    assert "plan v1 for the watcher" in out.output


def test_python_m_services_is_the_same_cli_with_the_same_defaults():
    def help_of(*argv: str) -> str:
        out = subprocess.run(
            [*argv, "up", "--help"],
            capture_output=True,
            text=True,
            timeout=60,
            cwd=REPO_ROOT,
            env={**os.environ, "COLUMNS": "200", "SMMP_CLOCK": "lockstep"},
        )
        assert out.returncode == 0, out.stderr
        return " ".join(out.stdout.replace("python -m services", "smmp").split())

    script = Path(sys.executable).parent / "smmp"  # the console script pyproject.toml declares
    via_module = help_of(sys.executable, "-m", "services")
    assert via_module == help_of(str(script))
    for flag in ("--scene", "--clock", "--log-dir", "--services", "--check", "--timeout"):
        assert flag in via_module
    assert "default: lockstep" in via_module


def test_an_event_the_client_cannot_read_is_skipped_not_fatal():
    lines = iter(
        [
            "id: r-1",
            'data: {"kind": "something_newer", "what": 1}',
            "",
            "id: r-2",
            'data: {"kind": "plan", "source": "t", "message": "after it", "wall_time": 1.0}',
            "",
        ]
    )
    api = Client()
    got = list(api._parse(lines, threading.Event()))
    assert [e.message for e in got] == ["after it"]
    assert api.last_event_id == "r-2" and api.unreadable_events == 1
