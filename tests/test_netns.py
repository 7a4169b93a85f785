"""Across machines, for real: the router and the services on three hosts, each a network
namespace joined to the router's by a veth link, as compose would spread them.

- host ``r``: ``smmp router`` with a credentials file (only the stack's sessions get in);
- host ``a``, the robot: the simulator and perception (``smmp up --join``);
- host ``b``, the compute box: the validator, the task and motion planners and the MPC;
- the test joins from this namespace through a third link.

The cabinet is opened in realtime (the handle's pick, then Alg. 1's door place); mid-action
the link to ``b`` is cut for 5 s. (The whole Fig. 6 goal in realtime across hosts failed in
CI for causes other than the link: a door dropped from the hand, a place whose solves all
failed; the closing note of 2026-12-18 gives them. The lockstep e2e tests run Fig. 6.)
The robot must brake (no command reaches the simulator, which zeroes its command after its
timeout and ramps the drives down), stand while the link is down, move again once it is back,
and finish the goal.
A session without the credentials cannot join, so it cannot publish a command.

Needs root and ``ip``; skipped, with the reason, where namespaces cannot be made. Run by
``make test-netns`` (``.ci/run``), not by ``make test``.
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
from pydantic import SecretStr

from schemas import ActionProgress, GoalQuery, GoalRequest, GoalStatus, GroundTruth
from services import topics
from services.bus import Bus, BusError
from services.settings import BusSettings
from services.sim.kinematics import CommandLimits
from tests import REPO_ROOT
from tests.conftest import wait_for

pytestmark = [pytest.mark.netns, pytest.mark.service, pytest.mark.slow]

USER, PASSWORD = "smmp", "netns-test-secret"
SUBNET = "10.231"  # 10.231.<link>.1 on the router's side, .2 on the host's
LINKS = {"a": 1, "b": 2, "t": 3}  # t: the test's own namespace
COMMAND_TIMEOUT = 0.25  # s: the simulator's default (services/sim/node.py)
CUT = 5.0  # s


def _ip(*args: str, ns: str | None = None) -> None:
    cmd = ["ip", *(["netns", "exec", ns, "ip"] if ns else []), *args]
    subprocess.run(cmd, check=True, capture_output=True)


class Hosts:
    """Three namespaces (router, robot, compute) and the veth links that join them."""

    def __init__(self) -> None:
        tag = f"{os.getpid() % 100000}"
        self.ns = {name: f"smmp{tag}{name}" for name in ("r", "a", "b")}
        self.veth = {link: (f"s{tag}{link}r", f"s{tag}{link}h") for link in LINKS}

    def router_endpoint(self, link: str) -> str:
        return f"tcp/{SUBNET}.{LINKS[link]}.1:7447"

    def build(self) -> None:
        for ns in self.ns.values():
            _ip("netns", "add", ns)
            _ip("link", "set", "lo", "up", ns=ns)
        router = self.ns["r"]
        for link, (router_end, host_end) in self.veth.items():
            _ip("link", "add", router_end, "type", "veth", "peer", "name", host_end)
            _ip("link", "set", router_end, "netns", router)
            host = self.ns.get(link)  # the test's end stays in this namespace
            if host is not None:
                _ip("link", "set", host_end, "netns", host)
            _ip("addr", "add", f"{SUBNET}.{LINKS[link]}.1/24", "dev", router_end, ns=router)
            _ip("link", "set", router_end, "up", ns=router)
            _ip("addr", "add", f"{SUBNET}.{LINKS[link]}.2/24", "dev", host_end, ns=host)
            _ip("link", "set", host_end, "up", ns=host)

    def cut(self, link: str, up: bool) -> None:
        _ip("link", "set", self.veth[link][0], "up" if up else "down", ns=self.ns["r"])

    def tear_down(self) -> None:
        for ns in self.ns.values():
            subprocess.run(["ip", "netns", "del", ns], capture_output=True)
        # the test's end of its link is in this namespace: deleting it deletes the pair
        subprocess.run(["ip", "link", "del", self.veth["t"][1]], capture_output=True)


def _why_no_namespaces() -> str | None:
    if os.geteuid() != 0:
        return "network namespaces need root"
    if shutil.which("ip") is None:
        return "no `ip` (iproute2) on this machine"
    probe = f"smmpprobe{os.getpid() % 100000}"
    made = subprocess.run(["ip", "netns", "add", probe], capture_output=True, text=True)
    if made.returncode != 0:
        return f"cannot make a network namespace: {made.stderr.strip()}"
    subprocess.run(["ip", "netns", "del", probe], capture_output=True)
    return None


def _session(endpoint: str, user: str | None, password: str | None) -> Bus:
    settings = BusSettings(
        mode="client",
        connect=[endpoint],
        user=user,
        password=SecretStr(password) if password else None,
    )
    return Bus(settings, "netns-test")


def _try_session(endpoint: str) -> Bus | None:
    try:
        return _session(endpoint, USER, PASSWORD)
    except BusError:
        return None  # the router is still starting


@pytest.fixture(scope="module")
def stack(tmp_path_factory) -> Iterator[tuple[Hosts, Bus, Path]]:
    reason = _why_no_namespaces()
    if reason is not None:
        pytest.skip(reason)
    hosts = Hosts()
    base = tmp_path_factory.mktemp("netns")
    credentials = base / "credentials"
    credentials.write_text(f"{USER}:{PASSWORD}\n")
    credentials.chmod(0o600)
    env = {
        **os.environ,
        "PYTHONPATH": str(REPO_ROOT),
        "SMMP_ZENOH_USER": USER,
        "SMMP_ZENOH_PASSWORD": PASSWORD,
        "PYTHONUNBUFFERED": "1",
    }
    procs: list[subprocess.Popen] = []

    def run(host: str, *args: str, data: str | None = None) -> None:
        log = (base / f"{host}.log").open("ab")
        extra = {"SMMP_DATA_DIR": str(base / data)} if data else {}
        procs.append(
            subprocess.Popen(
                ["ip", "netns", "exec", hosts.ns[host], sys.executable, "-m", "services", *args],
                env={**env, **extra},
                stdout=log,
                stderr=subprocess.STDOUT,
                cwd=REPO_ROOT,
            )
        )

    try:
        hosts.build()
        run("r", "router", "--listen", "tcp/0.0.0.0:7447", "--credentials-file", str(credentials))
        common = ["--clock", "realtime", "--scene", "household", "--timeout", "120"]
        run(
            "a",
            "up",
            "--join",
            hosts.router_endpoint("a"),
            "--services",
            "sim,perception",
            *common,
            data="a",
        )
        run(
            "b",
            "up",
            "--join",
            hosts.router_endpoint("b"),
            "--services",
            "state_validator,task_planner,motion_planner,mpc",
            *common,
            data="b",
        )
        client = wait_for(lambda: _try_session(hosts.router_endpoint("t")), 60, "the router")
        names = {"sim", "perception", "state_validator", "task_planner", "motion_planner", "mpc"}
        wait_for(
            lambda: names <= set(client.alive(timeout=1.0)),
            150,
            "the six services on their two hosts",
        )
        yield hosts, client, base
        client.close()
    finally:
        for proc in procs:
            if proc.poll() is None:
                proc.send_signal(signal.SIGTERM)
        for proc in procs:
            try:
                proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                proc.kill()
        hosts.tear_down()


def _service_logs(base: Path) -> str:
    """Every service's log on every host, without its DEBUG lines, in time order."""
    lines = []
    for path in sorted(base.glob("*/logs/*.log")):
        host = path.parent.parent.name
        logged = path.read_text().splitlines()
        lines += [f"{host} {line}" for line in logged if " DEBUG " not in line]
    return "\n".join(sorted(lines, key=lambda line: line.split(" ", 1)[1]))


def test_a_session_without_the_credentials_cannot_join_so_cannot_command(stack):
    hosts, client, _ = stack
    for user, password in ((None, None), (USER, "guessed")):
        with pytest.raises(BusError):  # refused at connect, across the link
            _session(hosts.router_endpoint("t"), user, password)
    # the stack's own credentials get in from the same place
    assert client.alive("sim", timeout=2.0)


def test_a_5_s_link_cut_mid_action_brakes_the_robot_and_the_goal_still_succeeds(stack):
    hosts, client, base = stack
    truths: list[GroundTruth] = []
    progress: list[ActionProgress] = []
    client.subscribe(topics.GROUND_TRUTH, truths.append)
    client.subscribe(topics.MPC_PROGRESS, progress.append)
    accepted = client.query(topics.GOAL_SUBMIT, GoalRequest(facts=["(open cabinet)"]), timeout=30)
    assert accepted.accepted, accepted.reason

    def speed(truth: GroundTruth) -> float:
        return float(np.abs([*truth.robot.base_velocity, *truth.robot.arm_velocity]).max())

    # mid-action: an action well under way, the robot moving
    wait_for(
        lambda: progress and 0.2 < progress[-1].progress < 0.8 and speed(truths[-1]) > 0.02,
        400,
        "the robot moving mid-action",
    )
    moving_action = progress[-1].action_id
    hosts.cut("b", up=False)
    cut_at = truths[-1].stamp
    time.sleep(CUT)
    restored_at = truths[-1].stamp
    hosts.cut("b", up=True)

    # braked: the simulator's command timeout, then the drives' ramp to zero
    ramp = 0.8 / CommandLimits().linear_acceleration  # full speed to zero at the drives (s)
    settle = cut_at + COMMAND_TIMEOUT + ramp + 0.1
    during = [t for t in truths if settle <= t.stamp <= restored_at]
    assert during, "no ground truth while the link was down"
    assert max(speed(t) for t in during) < 1e-9, "the robot kept moving without its controller"

    def done() -> GoalStatus | None:
        status = client.query(topics.GOAL_QUERY, GoalQuery(id=accepted.id), timeout=10)
        return status if status.status in ("succeeded", "failed", "cancelled") else None

    final = wait_for(done, 600, "the goal to end")
    if final.status != "succeeded":
        print(_service_logs(base))  # pytest shows a failed test's output whole
    assert final.status == "succeeded", final.reason
    after = [t for t in truths if t.stamp > restored_at + 1.0]
    assert max(speed(t) for t in after) > 0.02, "the robot never moved again"
    assert moving_action in {p.action_id for p in progress if p.stamp > restored_at}
