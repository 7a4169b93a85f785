"""The compose file parses, and every service it names runs as ``python -m services.<name>``."""

from __future__ import annotations

import subprocess
import sys
import time

import pytest
import yaml

from services.launcher import SERVICES
from tests import REPO_ROOT
from tests.conftest import wait_for

COMPOSE = REPO_ROOT / "deploy" / "docker-compose.yml"


def _compose() -> dict:
    return yaml.safe_load(COMPOSE.read_text())


def test_compose_has_the_router_and_every_service():
    services = _compose()["services"]
    assert set(services) == {"zenoh", *SERVICES}
    router = services["zenoh"]
    assert router["image"] == "eclipse/zenoh:1.10.2"
    from importlib.metadata import version

    assert version("eclipse-zenoh").startswith("1.10."), "router image must match the library"


@pytest.mark.parametrize("name", SERVICES)
def test_compose_service_runs_as_python_module_with_a_healthcheck(name):
    spec = _compose()["services"][name]
    assert spec["command"] == ["python", "-m", f"services.{name}"]
    assert spec["healthcheck"]["test"][-1] == name
    assert spec["environment"]["SMMP_ZENOH_CONNECT"] == '["tcp/zenoh:7447"]'
    out = subprocess.run(
        [sys.executable, "-m", f"services.{name}", "--help"],
        cwd=REPO_ROOT,
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert out.returncode == 0, out.stderr
    assert f"python -m services.{name}" in out.stdout
    assert "--connect" in out.stdout


def test_zenoh_configs_parse_as_json5_subset():
    for path in (REPO_ROOT / "deploy" / "zenoh").glob("*.json5"):
        text = "\n".join(
            line for line in path.read_text().splitlines() if not line.strip().startswith("//")
        )
        assert "mode" in text and "endpoints" in text


@pytest.mark.service
def test_the_healthcheck_sees_a_wedged_loop_behind_a_live_token(spawn, client):
    from services.healthcheck import check

    node = spawn("tests.nodes.wedged", "--after", "4")
    wait_for(lambda: client.alive("wedged"), 30, "the node's token")
    assert check(client, "wedged", timeout=3.0) is None  # up, and its loop reports
    time.sleep(5.0)  # past --after: the loop hangs in a handler
    assert client.alive("wedged"), "the token outlives the loop"
    problem = check(client, "wedged", timeout=3.0)
    assert problem is not None and "no health report" in problem
    assert check(client, "nobody", timeout=1.0) == "no liveliness token"
    node.kill()  # a wedged loop cannot honour SIGTERM either


def test_the_image_installs_the_wheel_from_the_lock_and_runs_as_its_own_user():
    dockerfile = (REPO_ROOT / "deploy" / "Dockerfile").read_text()
    assert "sh deploy/install.sh wheel" in dockerfile and "install.sh install" in dockerfile
    # BLASFEO's AVX2 build under the MPC's HPIPM, from the vendored source the image copies
    assert "install.sh blasfeo /tmp/blasfeo" in dockerfile
    assert "COPY third_party/blasfeo /tmp/blasfeo" in dockerfile
    assert (REPO_ROOT / "third_party" / "blasfeo" / "sources.txt").is_file()
    assert "constraints.txt" in dockerfile and "USER smmp" in dockerfile
    assert "COPY tests" not in dockerfile and "WORKDIR /app" not in dockerfile
    ignored = (REPO_ROOT / ".dockerignore").read_text().split()
    assert {".git", ".venv", "tests"} <= set(ignored)
    spec = _compose()
    assert spec["x-service"]["init"] is True
    for name in SERVICES:
        assert spec["services"][name]["init"] is True


def test_compose_keeps_people_out_by_default():
    spec = _compose()
    router, gateway = spec["services"]["zenoh"], spec["services"]["gateway"]
    assert "--rest-http-port" not in router["command"]  # no REST plugin unless asked for
    for published in (*router["ports"], *gateway["ports"]):
        assert published.startswith("${SMMP_") and ":-127.0.0.1}:" in published, published
    router_conf = (REPO_ROOT / "deploy" / "zenoh" / "router.json5").read_text()
    assert 'dictionary_file: "/etc/zenoh/credentials"' in router_conf
    assert router["configs"][0]["target"] == "/etc/zenoh/credentials"
    for name in SERVICES:
        env = spec["services"][name]["environment"]
        assert env["SMMP_ZENOH_PASSWORD"].startswith("${SMMP_ZENOH_PASSWORD:?")


def test_every_required_secret_is_in_the_env_example_and_make_down_needs_none():
    import re

    text = COMPOSE.read_text()
    required = set(re.findall(r"\$\{(\w+):\?", text))
    assert required == {"SMMP_ZENOH_PASSWORD", "SMMP_GATEWAY_TOKEN"}
    example = (REPO_ROOT / "deploy" / ".env.example").read_text()
    assert all(re.search(rf"^{name}=", example, re.M) for name in required)
    down = subprocess.run(
        ["make", "-n", "down"], cwd=REPO_ROOT, capture_output=True, text=True, check=True
    ).stdout
    assert all(f"{name}=" in down for name in required)
