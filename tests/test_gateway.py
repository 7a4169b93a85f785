"""The REST front door in-process, over a real bus: the task planner and the simulator are
played by honest doubles at their bus contracts (tests only); validation, errors, auth,
state, events, health; then schemathesis against /openapi.json with the real services."""

from __future__ import annotations

import json
import math
import threading
import time

import pytest
from fastapi.testclient import TestClient

from schemas import (
    Event,
    FactSet,
    GoalAccepted,
    GoalQuery,
    GoalRequest,
    GoalState,
    GoalStatus,
    InterventionCommand,
    InterventionReply,
    MoveObject,
)
from services import topics
from services.core.scene import load_scene
from services.gateway.app import create_app
from services.gateway.bridge import GatewayBridge
from services.gateway.settings import GatewaySettings
from tests.conftest import wait_for

LOOPBACK = "http://127.0.0.1:8080"  # the Host a local client sends


@pytest.fixture
def doubles(client):
    """A task planner and a simulator that answer like the real ones (tests only)."""
    goals: dict[str, GoalStatus] = {}

    def submit(req: GoalRequest, responder) -> None:
        now = time.time()
        goals["g1"] = GoalStatus(
            id="g1", facts=req.facts, status=GoalState.queued, created=now, updated=now
        )
        responder.reply(GoalAccepted(id="g1", status=GoalState.queued))

    def get(q: GoalQuery, responder) -> None:
        if q.id in goals:
            responder.reply(goals[q.id])
        else:
            responder.error(f"unknown goal {q.id!r}")

    def intervene(cmd: InterventionCommand, responder) -> None:
        if isinstance(cmd.intervention, MoveObject) and cmd.intervention.position[2] < 0:
            responder.reply(
                InterventionReply(accepted=False, reason="tea_can would be inside the floor")
            )
        else:
            responder.reply(InterventionReply(accepted=True, reason="done"))

    client.queryable(topics.GOAL_SUBMIT, submit)
    client.queryable(topics.GOAL_QUERY, get)
    client.queryable(topics.INTERVENE, intervene)
    client.declare_token("task_planner")
    time.sleep(0.2)
    return goals


@pytest.fixture
def api(client):
    bridge = GatewayBridge(client, load_scene("household"))
    with TestClient(create_app(bridge, GatewaySettings()), base_url=LOOPBACK) as test_client:
        yield test_client, client


def test_goal_is_accepted_and_followed(api, doubles):
    http, _ = api
    resp = http.post("/v1/goals", json={"facts": ["(on tea_can tea_table)", "(closed cabinet)"]})
    assert resp.status_code == 202 and resp.json() == {
        "id": "g1",
        "status": "queued",
        "accepted": True,
        "reason": None,
    }
    goal = http.get("/v1/goals/g1").json()
    assert goal["status"] == "queued" and goal["plans"] == []
    assert http.get("/v1/goals/nope").status_code == 404


@pytest.mark.parametrize(
    ("body", "named"),
    [
        ({"facts": ["(on teapot desk)"]}, "unknown object 'teapot'"),
        ({"facts": ["(levitate tea_can)"]}, "unknown predicate 'levitate'"),
        ({"facts": ["on tea_can desk"]}, "not a ground PDDL fact"),
        ({"facts": "(on tea_can desk)"}, "facts"),
        ({"fact": ["(on tea_can desk)"]}, "facts"),
        ({"facts": []}, "facts"),
    ],
)
def test_bad_goals_get_a_4xx_that_names_the_problem(api, doubles, body, named):
    http, _ = api
    resp = http.post("/v1/goals", json=body)
    assert 400 <= resp.status_code < 500
    assert named in json.dumps(resp.json())


def test_interventions_validate_and_relay(api, doubles):
    http, _ = api
    ok = http.post(
        "/v1/interventions",
        json={"kind": "move_object", "object": "tea_can", "position": [1.8, 2.2, 0.8]},
    )
    assert ok.status_code == 200 and ok.json()["accepted"]
    assert (
        http.post(
            "/v1/interventions", json={"kind": "set_joint", "object": "sofa", "value": 1}
        ).status_code
        == 404
    )
    refused = http.post(
        "/v1/interventions",
        json={"kind": "move_object", "object": "tea_can", "position": [1, 1, -1]},
    )
    assert refused.status_code == 409 and "inside" in refused.json()["detail"]
    bad = http.post("/v1/interventions", json={"kind": "teleport", "object": "tea_can"})
    assert bad.status_code == 422
    bad = http.post(
        "/v1/interventions", json={"kind": "add_pedestrian", "id": "p", "position": [0, "x"]}
    )
    assert bad.status_code == 422 and "position" in bad.json()["detail"]


def test_mutating_endpoints_need_a_token_off_loopback(client, doubles):
    bridge = GatewayBridge(client, load_scene("household"))
    app = create_app(bridge, GatewaySettings(host="0.0.0.0", token="s3cret"))
    with TestClient(app, base_url=LOOPBACK) as http:
        body = {"facts": ["(closed cabinet)"]}
        assert http.post("/v1/goals", json=body).status_code == 401
        wrong = {"Authorization": "Bearer nope"}
        assert http.post("/v1/goals", json=body, headers=wrong).status_code == 401
        right = {"Authorization": "Bearer s3cret"}
        assert http.post("/v1/goals", json=body, headers=right).status_code == 202
        assert http.get("/v1/state").status_code == 401  # off loopback reading needs it too
        assert http.get("/v1/state", headers=right).status_code == 200


def test_state_health_and_events(api, doubles):
    http, bus = api
    bus.publisher(topics.FACTS).put(
        FactSet(stamp=1.0, version=1, facts=["(closed cabinet)", "(handempty)"])
    )
    wait_for(lambda: http.get("/v1/state").json()["facts"], 5, "the facts")
    assert http.get("/v1/state").json()["facts"] == ["(closed cabinet)", "(handempty)"]
    health = http.get("/healthz").json()
    assert health["services"]["task_planner"] is True and health["services"]["mpc"] is False
    assert health["ok"] is False
    got: list[str] = []

    def read() -> None:
        with http.stream("GET", "/v1/events") as resp:
            for line in resp.iter_lines():
                if line.startswith("data:"):
                    got.append(line)
                    return

    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    pub = bus.publisher(topics.EVENTS)
    wait_for(
        lambda: (
            pub.put(Event(kind="plan", source="t", message="plan v1", wall_time=time.time())),
            got,
        )[1],
        10,
        "an SSE event",
    )
    assert json.loads(got[0][5:])["message"] == "plan v1"


def test_the_map_draws_the_scene_at_the_tracked_state_and_state_shows_the_plan(api, doubles):
    from schemas import (
        ActionResult,
        ExecuteAction,
        MpcPrediction,
        SetJoint,
        TrackedObject,
        TrackedState,
    )
    from services.sim.interventions import apply_intervention
    from services.sim.world import World
    from tests.samples import TRAJECTORY

    http, bus = api
    scene = load_scene("household")
    world = World(scene, check_contacts=False)
    apply_intervention(world, SetJoint(kind="set_joint", object="cabinet", value=1.2))
    apply_intervention(
        world, MoveObject(kind="move_object", object="tea_can", position=[0.4, 0.1, 0.5])
    )
    truth = world.ground_truth()
    bus.publisher(topics.TRACKED).put(
        TrackedState(
            stamp=truth.stamp,
            robot=truth.robot,
            objects=[
                TrackedObject(name=o.name, pose=o.pose, joints=o.joints, last_seen=truth.stamp)
                for o in truth.objects
            ],
            pedestrians=[],
        )
    )
    wait_for(lambda: http.get("/v1/map").json()["stamp"] is not None, 5, "the tracked state")
    view = http.get("/v1/map").json()
    assert view["scene"] == "household" and view["bounds"] == [-1.5, -3.0, 5.0, 3.0]
    roles = {(f["owner"], f["role"]) for f in view["footprints"]}
    assert {("cabinet", "articulated"), ("cabinet", "furniture"), ("tea_can", "movable")} <= roles
    assert ("robot", "robot") in roles and ("walls", "wall") in roles
    (can,) = [f for f in view["footprints"] if f["owner"] == "tea_can"]
    assert can["circle"][:2] == pytest.approx([0.4, 0.1], abs=1e-6)  # where it was moved
    (swing,) = view["swings"]
    assert swing["object"] == "cabinet" and swing["value"] == pytest.approx(1.2)
    tops = {(s["owner"], s["name"]): s["height"] for s in view["surfaces"]}
    assert tops[("desk", "top")] > tops[("tea_table", "top")] > 0.3
    kinds = {o["name"]: o["kinds"] for o in view["objects"]}
    assert kinds["tea_can"] == ["movable"] and "articulated" in kinds["cabinet"]
    assert {"on", "open"} <= {p["name"] for p in view["predicates"]}

    bus.publisher(topics.EXECUTE).put(ExecuteAction(action_id="a1", trajectory=TRAJECTORY))
    bus.publisher(topics.MPC_PREDICTION).put(
        MpcPrediction(stamp=1.0, action_id="a1", dt=0.1, states=[[1.0, 2.0, 0.0] + [0.0] * 6] * 3)
    )
    bus.publisher(topics.GOAL_STATUS).put(
        GoalStatus(
            id="g7", facts=["(open cabinet)"], status=GoalState.executing, created=0.0, updated=0.0
        )
    )
    wait_for(lambda: http.get("/v1/state").json()["prediction"], 5, "the prediction")
    state = http.get("/v1/state").json()
    assert state["action_id"] == "a1" and state["goal"]["id"] == "g7"
    assert state["plan_path"][0] == TRAJECTORY.positions[0][:2]
    assert state["plan_path"][-1] == TRAJECTORY.positions[-1][:2]
    assert state["prediction"] == [[1.0, 2.0]] * 3
    bus.publisher(topics.EXECUTE).put(
        ExecuteAction(action_id="a1", trajectory=TRAJECTORY, cancel=True)
    )
    wait_for(lambda: not http.get("/v1/state").json()["plan_path"], 5, "the cancel")
    assert http.get("/v1/state").json()["prediction"] == []
    bus.publisher(topics.EXECUTE).put(ExecuteAction(action_id="a2", trajectory=TRAJECTORY))
    wait_for(lambda: http.get("/v1/state").json()["plan_path"], 5, "the next action")
    bus.publisher(topics.MPC_RESULT).put(ActionResult(action_id="a2", stamp=2.0, success=True))
    wait_for(lambda: not http.get("/v1/state").json()["plan_path"], 5, "the action's end")


def test_the_console_is_served_at_the_root(api):
    http, _ = api
    page = http.get("/")
    assert page.status_code == 200 and "text/html" in page.headers["content-type"]
    assert 'src="/console/console.js"' in page.text
    assert "smmpConsole" in http.get("/console/console.js").text
    assert "/" not in http.get("/openapi.json").json()["paths"]


EXTREMES = [math.nan, math.inf, -math.inf, 1e308, -1e308, 1e200, -0.0, 5e-324, 2**63]


def _extremes(body, rng):
    """``body`` with each of its numbers replaced, at random, by a non-finite or extreme one."""
    if isinstance(body, dict):
        return {k: _extremes(v, rng) for k, v in body.items()}
    if isinstance(body, list):
        return [_extremes(v, rng) for v in body]
    if isinstance(body, int | float) and not isinstance(body, bool) and rng.random() < 0.7:
        return rng.choice(EXTREMES)
    return body


@pytest.mark.service
@pytest.mark.slow
def test_schemathesis_finds_no_5xx(router, client, spawn, tmp_path):
    import schemathesis
    from hypothesis import HealthCheck, settings
    from hypothesis import strategies as st

    for module in ("services.sim", "services.task_planner"):
        spawn(module, "--clock", "realtime", "--data-dir", str(tmp_path))
    wait_for(lambda: len(client.alive()) == 2, 60, "the sim and the planner")
    bridge = GatewayBridge(client, load_scene("household"))
    # schemathesis's ASGI transport sends Host: testserver
    app = create_app(bridge, GatewaySettings(allowed_hosts=["testserver"]))
    schema = schemathesis.openapi.from_asgi("/openapi.json", app).exclude(path="/v1/events")
    from hypothesis import given

    raw = TestClient(app)  # Host: testserver, like schemathesis's own calls
    failures: list[tuple] = []
    calls = {"n": 0, "extreme": 0}
    for operation in schema.get_all_operations():
        strategy = operation.ok().as_strategy()

        @settings(
            max_examples=40,
            deadline=None,
            derandomize=True,
            suppress_health_check=list(HealthCheck),
        )
        @given(strategy, st.randoms(use_true_random=False))
        def check(case, rng):
            # JSON Schema has no NaN: half the cases get non-finite and extreme numbers
            # spliced into their bodies (sent as the NaN/Infinity literals JSON parsers take)
            if isinstance(case.body, dict | list) and rng.random() < 0.5:
                calls["extreme"] += 1
                response = raw.request(  # requests' encoder refuses NaN: encode it ourselves
                    case.method,
                    case.formatted_path,
                    content=json.dumps(_extremes(case.body, rng)),
                    headers={"content-type": "application/json"},
                )
            else:
                response = case.call()
            calls["n"] += 1
            down = case.path == "/healthz" and response.status_code == 503  # documented
            if response.status_code >= 500 and not down:
                failures.append(
                    (case.method, case.formatted_path, response.status_code, response.text[:200])
                )

        check()
    assert calls["n"] > 50 and calls["extreme"] > 10
    assert not failures, failures


def test_a_service_that_does_not_answer_is_a_503(client):
    bridge = GatewayBridge(client, load_scene("household"), query_timeout=0.3)
    with TestClient(create_app(bridge, GatewaySettings()), base_url=LOOPBACK) as http:
        for resp in (
            http.post("/v1/goals", json={"facts": ["(closed cabinet)"]}),
            http.get("/v1/goals/g1"),
            http.post(
                "/v1/interventions",
                json={"kind": "set_joint", "object": "cabinet", "value": 0.0},
            ),
        ):
            assert resp.status_code == 503, resp.text
            assert "no reply" in resp.json()["detail"]
