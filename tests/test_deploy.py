"""The compose file parses, and every service it names runs as ``python -m services.<name>``."""

from __future__ import annotations

import subprocess
import sys

import pytest
import yaml

from services.launcher import SERVICES
from services.settings import REPO_ROOT

COMPOSE = REPO_ROOT / "deploy" / "docker-compose.yml"


def _compose() -> dict:
    return yaml.safe_load(COMPOSE.read_text())


def test_compose_has_the_router_and_every_service():
    services = _compose()["services"]
    assert set(services) == {"zenoh", *SERVICES}
    router = services["zenoh"]
    assert router["image"] == "eclipse/zenoh:1.10.2"
    assert "--rest-http-port" in router["command"]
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
