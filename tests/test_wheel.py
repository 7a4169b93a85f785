"""Past the clone: the wheel carries its data, installs with the image's own steps into a fresh
venv outside the repository, and from there plans, starts the stack and reaches a goal.

The install steps are ``deploy/install.sh``'s, the same the Dockerfile runs (no Docker
engine runs here, so the image itself cannot be built in the suite).
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
import zipfile
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import pytest

from services.client import Client
from services.launcher import free_endpoint
from services.mpc import blasfeo
from tests import REPO_ROOT
from tests.conftest import wait_for

pytestmark = [pytest.mark.slow, pytest.mark.service]

INSTALL = REPO_ROOT / "deploy" / "install.sh"


@dataclass(frozen=True)
class Installed:
    root: Path  # a temporary folder outside the repository
    venv: Path
    wheel: Path
    env: dict[str, str]  # the venv first on PATH, data and cache under root
    install_seconds: float

    def bin(self, name: str) -> str:
        return str(self.venv / "bin" / name)

    def run(self, *argv: str, timeout: float = 300) -> subprocess.CompletedProcess:
        return subprocess.run(
            argv, cwd=self.root, env=self.env, capture_output=True, text=True, timeout=timeout
        )


@pytest.fixture(scope="module")
def installed(tmp_path_factory) -> Installed:
    root = tmp_path_factory.mktemp("installed")
    assert not root.resolve().is_relative_to(REPO_ROOT)
    venv = root / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    env = {k: v for k, v in os.environ.items() if k not in ("VIRTUAL_ENV", "PYTHONPATH")}
    env |= {
        "PATH": f"{venv / 'bin'}{os.pathsep}{os.environ['PATH']}",
        "SMMP_DATA_DIR": str(root / "data"),
        "SMMP_CACHE_DIR": str(root / "cache"),
    }
    start = time.monotonic()
    for step in (
        ["wheel", str(REPO_ROOT), str(root / "dist")],
        ["install", str(root / "dist"), str(REPO_ROOT / "constraints.txt")],
    ):
        out = subprocess.run(
            ["sh", str(INSTALL), *step], cwd=root, env=env, capture_output=True, text=True
        )
        assert out.returncode == 0, out.stdout[-2000:] + out.stderr[-3000:]
    wheels = sorted((root / "dist").glob("smmp-*.whl"))
    assert len(wheels) == 1, wheels
    return Installed(root, venv, wheels[0], env, time.monotonic() - start)


def test_the_wheel_carries_the_robots_the_scenes_and_the_domain(installed):
    names = set(zipfile.ZipFile(installed.wheel).namelist())
    data = [
        p
        for folder in ("robots", "pddl")
        for p in (REPO_ROOT / folder).rglob("*")
        if p.suffix in (".urdf", ".yaml", ".pddl")
    ]
    assert len(data) >= 10
    missing = [
        str(p.relative_to(REPO_ROOT))
        for p in data
        if f"services/assets/{p.relative_to(REPO_ROOT)}" not in names
    ]
    assert not missing, missing
    console = {p.name for p in (REPO_ROOT / "services" / "gateway" / "console").iterdir()}
    assert {"index.html", "console.js", "console.css"} <= console
    assert {f"services/gateway/console/{n}" for n in console} <= names
    assert not [n for n in names if n.startswith(("tests/", "benchmarks/", "robots/", "pddl/"))]
    metadata = zipfile.ZipFile(installed.wheel).read(
        next(n for n in names if n.endswith(".dist-info/METADATA"))
    )
    assert b"License-Expression: Apache-2.0" in metadata
    assert b"Requires-Dist: osqp" in metadata
    assert b"Requires-Dist: piqp" in metadata


def test_the_installed_package_plans_with_its_defaults_and_with_the_fallback_forced(installed):
    out = installed.run(installed.bin("python"), str(REPO_ROOT / "tests" / "installed_probe.py"))
    assert out.returncode == 0, out.stdout[-2000:] + out.stderr[-3000:]
    seen = json.loads(out.stdout.strip().splitlines()[-1])
    site = str(installed.venv)
    for what in ("package", "robots", "pddl"):
        assert seen[what].startswith(site), (what, seen[what])  # not the checkout's copy
    assert seen["osqp_calls"] > 0


def test_smmp_scene_check_from_the_installed_package(installed):
    ok = installed.run(installed.bin("smmp"), "scene", "check", "household")
    assert ok.returncode == 0, ok.stderr
    assert "tea_can" in ok.stdout and "ok" in ok.stdout
    bad = installed.root / "bad.yaml"
    bad.write_text("name: bad\nrobot: {urdf: ridgeback_ur5e.urdf}\n")
    refused = installed.run(installed.bin("smmp"), "scene", "check", str(bad))
    assert refused.returncode == 1
    # every missing key, by its name (the robot's spheres have a default)
    for key in ("robot.base", "robot.arm", "bounds"):
        assert f"{key}: Field required" in refused.stderr, refused.stderr
    assert str(bad) in refused.stderr


def test_smmp_up_check_from_outside_the_checkout(installed):
    out = installed.run(
        installed.bin("smmp"), "up", "--check", "--endpoint", free_endpoint(), "--timeout", "240"
    )
    assert out.returncode == 0, out.stderr[-3000:]
    assert "all services healthy" in out.stderr
    assert (installed.root / "data" / "logs" / "mpc.log").exists()


@pytest.fixture
def installed_stack(installed) -> Iterator[str]:
    port = int(free_endpoint().rsplit(":", 1)[1])
    env = installed.env | {"SMMP_GATEWAY_PORT": str(port)}
    proc = subprocess.Popen(
        [installed.bin("smmp"), "up", "--endpoint", free_endpoint(), "--timeout", "240"],
        cwd=installed.root,
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    url = f"http://127.0.0.1:{port}"
    try:
        with Client(url) as api:

            def healthy() -> bool:
                assert proc.poll() is None, proc.stderr.read()[-3000:]
                try:
                    return api.health().ok
                except Exception:
                    return False

            wait_for(healthy, 240, "the installed stack to come up")
        yield url
    finally:
        proc.send_signal(signal.SIGTERM)
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()


def test_a_goal_through_the_installed_cli(installed, installed_stack):
    out = installed.run(
        installed.bin("smmp"),
        "--url",
        installed_stack,
        "goal",
        "(open cabinet)",
        "--timeout",
        "600",
        timeout=700,
    )
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-2000:]
    assert "succeeded" in out.stdout
    assert "pick cabinet" in out.stdout  # the plan and the action bars were shown
    with Client(installed_stack) as api:
        assert "(open cabinet)" in api.state().facts
    # the run wrote under the user's directories, never into the installed package
    site = next((installed.venv / "lib").glob("python3.*/site-packages"))
    assert not list(site.glob("**/*.mcap")) and not (site / ".cache").exists()
    assert list((installed.root / "data" / "goals" / "household").glob("*.json"))
    assert list((installed.root / "cache" / "mpc").glob("*.so"))


@pytest.mark.full
@pytest.mark.skipif(not blasfeo.cpu_can_run(), reason="this CPU lacks AVX2 or FMA")
def test_the_image_step_builds_blasfeo_for_the_installed_package(installed):
    source = REPO_ROOT / "third_party" / "blasfeo"
    built = installed.run("sh", str(INSTALL), "blasfeo", str(source), timeout=900)
    assert built.returncode == 0, built.stdout[-2000:] + built.stderr[-3000:]
    assert (installed.venv / "lib" / "smmp" / blasfeo.SONAME).is_file()
    status = installed.run(installed.bin("python"), "-m", "services.mpc.blasfeo", "status")
    assert status.returncode == 0, status.stderr
    assert "BLASFEO: avx2" in status.stdout and str(installed.venv) in status.stdout
