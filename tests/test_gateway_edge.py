"""The gateway as an attacker sees it: non-finite and absurd numbers, huge bodies, odd headers,
cross-site requests, and tokens off loopback. Each case gets a clear 4xx and reaches nothing;
none is a 5xx. (The simulator and task planner are the doubles of test_gateway.)"""

from __future__ import annotations

import pytest
from fastapi.testclient import TestClient

from services.core.scene import load_scene
from services.gateway.app import create_app
from services.gateway.bridge import GatewayBridge
from services.gateway.settings import GatewaySettings
from tests.test_gateway import doubles  # noqa: F401 - the fixture

NON_FINITE = ["NaN", "Infinity", "-Infinity", "1e308", "-1e308", "1e200"]
# every numeric field of every intervention, as raw JSON with the value spliced in
BODIES = {
    "move.position": '{{"kind": "move_object", "object": "tea_can", "position": [{v}, 2.2, 0.8]}}',
    "move.orientation": '{{"kind": "move_object", "object": "tea_can", "position": [1.8, 2.2, '
    '0.8], "orientation": [0, 0, {v}, 1]}}',
    "joint.value": '{{"kind": "set_joint", "object": "cabinet", "value": {v}}}',
    "ped.position": '{{"kind": "add_pedestrian", "id": "p", "position": [{v}, 0]}}',
    "ped.velocity": '{{"kind": "add_pedestrian", "id": "p", "position": [0, 0], '
    '"velocity": [0, {v}]}}',
    "ped.waypoints": '{{"kind": "add_pedestrian", "id": "p", "position": [0, 0], '
    '"waypoints": [[1, {v}]]}}',
    "ped.speed": '{{"kind": "add_pedestrian", "id": "p", "position": [0, 0], "speed": {v}}}',
}
JSON = {"content-type": "application/json"}
LOOPBACK = "http://127.0.0.1:8080"  # the Host a local client sends


@pytest.fixture
def http(client, doubles):  # noqa: F811
    bridge = GatewayBridge(client, load_scene("household"))
    with TestClient(create_app(bridge, GatewaySettings()), base_url=LOOPBACK) as test_client:
        yield test_client


@pytest.mark.parametrize("value", NON_FINITE)
@pytest.mark.parametrize("field", sorted(BODIES))
def test_non_finite_and_absurd_numbers_are_a_422_that_names_the_field(http, field, value):
    resp = http.post("/v1/interventions", content=BODIES[field].format(v=value), headers=JSON)
    assert resp.status_code == 422, resp.text
    detail = resp.json()["detail"]
    assert detail.startswith("invalid ") and field.split(".")[1] in detail.split(":")[0]
    # the offending value is not echoed back (a NaN could not even be serialized)
    assert all("input" not in error for error in resp.json()["errors"])


def test_a_huge_list_is_refused_without_echoing_it(http):
    points = ", ".join("[1, 1]" for _ in range(100_000))
    body = f'{{"kind": "add_pedestrian", "id": "p", "position": [0, 0], "waypoints": [{points}]}}'
    resp = http.post("/v1/interventions", content=body, headers=JSON)
    assert resp.status_code in (413, 422)
    assert len(resp.content) < 2000


def test_a_10_mb_body_is_a_413_before_anything_is_parsed(http):
    body = '{"facts": ["' + "x" * 10_000_000 + '"]}'
    resp = http.post("/v1/goals", content=body, headers=JSON)
    assert resp.status_code == 413


def test_a_post_without_a_json_content_type_is_a_415(http):
    # a browser page may POST text/plain without a CORS preflight
    body = '{"facts": ["(closed cabinet)"]}'
    for headers in ({}, {"content-type": "text/plain"}):
        assert http.post("/v1/goals", content=body, headers=headers).status_code == 415
    assert http.post("/v1/goals", content=body, headers=JSON).status_code == 202


def test_a_cross_site_origin_cannot_mutate(http):
    body = {"facts": ["(closed cabinet)"]}
    evil = http.post("/v1/goals", json=body, headers={"Origin": "http://evil.example"})
    assert evil.status_code == 403 and "origin" in evil.json()["detail"]
    own = http.post("/v1/goals", json=body, headers={"Origin": "http://127.0.0.1:8080"})
    assert own.status_code == 202


def test_a_rebound_host_name_is_refused_on_loopback(http):
    assert http.get("/v1/state", headers={"Host": "attacker.example"}).status_code == 400
    assert http.get("/v1/state", headers={"Host": "localhost:8080"}).status_code == 200


@pytest.fixture
def remote(client, doubles):  # noqa: F811
    bridge = GatewayBridge(client, load_scene("household"))
    app = create_app(bridge, GatewaySettings(host="0.0.0.0", token="s3cret"))
    with TestClient(app, base_url=LOOPBACK) as test_client:
        yield test_client


@pytest.mark.parametrize(
    "path", ["/v1/state", "/v1/map", "/v1/goals/g1", "/healthz", "/docs", "/openapi.json"]
)
def test_off_loopback_every_route_needs_the_token(remote, path):
    assert remote.get(path).status_code == 401
    assert remote.get(path, headers={"Authorization": "Bearer s3cret"}).status_code != 401


def test_off_loopback_the_console_page_loads_without_the_token_and_its_data_does_not(remote):
    """The page and its scripts hold no data; it asks for the token and sends it itself."""
    for path in ("/", "/console/console.js", "/console/console.css"):
        assert remote.get(path).status_code == 200
    assert remote.get("/console/../routes/state.py").status_code in (401, 404)
    assert remote.get("/v1/state").status_code == 401
    assert remote.post("/", json={}).status_code == 401


def test_a_non_ascii_token_is_a_401_not_a_500(remote):
    headers = {"Authorization": "Bearer s3crét".encode()}  # raw UTF-8 bytes on the wire
    resp = remote.post("/v1/goals", json={"facts": ["(closed cabinet)"]}, headers=headers)
    assert resp.status_code == 401


def test_the_bearer_scheme_is_declared_in_openapi(http):
    schema = http.get("/openapi.json").json()
    assert schema["components"]["securitySchemes"]["HTTPBearer"]["scheme"] == "bearer"
    assert schema["paths"]["/v1/goals"]["post"]["security"] == [{"HTTPBearer": []}]


def test_a_correct_non_ascii_token_is_accepted(client, doubles):  # noqa: F811
    bridge = GatewayBridge(client, load_scene("household"))
    app = create_app(bridge, GatewaySettings(host="0.0.0.0", token="s3crét"))
    with TestClient(app, base_url=LOOPBACK) as http:
        body = {"facts": ["(closed cabinet)"]}
        right = {"Authorization": "Bearer s3crét".encode()}  # its UTF-8 bytes on the wire
        assert http.post("/v1/goals", json=body, headers=right).status_code == 202
        wrong = {"Authorization": b"Bearer s3cret"}
        assert http.post("/v1/goals", json=body, headers=wrong).status_code == 401
