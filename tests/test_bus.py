"""The typed Zenoh bus, in-process and between service processes over loopback."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
import time

import pytest

from schemas import Health, Pose
from services import topics
from services.bus import Bus, BusTimeout, RemoteError
from services.settings import BusSettings
from services.topics import Delivery, Service, Topic
from tests import REPO_ROOT
from tests.conftest import wait_for

POSE = Topic("test/pose", Pose, Delivery.LATEST)
HEALTH_ON_POSE_KEY = Topic("test/h", Health, Delivery.LATEST)


def _service(name: str) -> Service[Pose, Pose]:
    return Service(f"test/{name}", Pose, Pose)


def test_typed_publish_subscribe_in_process(client):
    got: list[Pose] = []
    client.subscribe(POSE, got.append)
    pub = client.publisher(POSE)
    time.sleep(0.2)
    pub.put(Pose(position=[1.0, 2.0, 3.0]))
    wait_for(lambda: got, 5, "the pose")
    assert got[0].position == [1.0, 2.0, 3.0]
    with pytest.raises(TypeError):
        pub.put(Health(service="x", status="ok", pid=1, uptime=0))


def test_invalid_payload_is_counted_and_never_reaches_the_callback(client):
    got: list[Pose] = []
    client.subscribe(POSE, got.append)
    time.sleep(0.2)
    client.session.put("smmp/test/pose", b'{"position": [1, 2], "orientation": [0, 0, 0, 1]}')
    client.session.put("smmp/test/pose", b"not json at all")
    client.publisher(POSE).put(Pose(position=[0.0, 0.0, 1.0]))
    wait_for(lambda: got, 5, "the valid pose")
    wait_for(lambda: client.stats.invalid >= 2, 5, "two invalid payloads counted")
    assert [p.position for p in got] == [[0.0, 0.0, 1.0]]
    assert "Invalid JSON" in (client.stats.last_invalid or "")


def test_a_payload_claiming_another_schema_is_invalid(client):
    got: list[Pose] = []
    client.subscribe(Topic("test/h", Pose, Delivery.LATEST), got.append)
    time.sleep(0.2)
    client.publisher(HEALTH_ON_POSE_KEY).put(Health(service="x", status="ok", pid=1, uptime=0))
    wait_for(lambda: client.stats.invalid >= 1, 5, "schema mismatch counted")
    assert not got
    assert "smmp.events.Health/1" in client.stats.last_invalid


def test_query_reply_error_and_timeout(client):
    def double(req: Pose, responder) -> None:
        if req.position[0] < 0:
            raise ValueError("negative x")
        responder.reply(Pose(position=[2 * v for v in req.position]))

    client.queryable(_service("double"), double)
    time.sleep(0.2)
    assert client.query(_service("double"), Pose(position=[1, 2, 3])).position == [2, 4, 6]
    with pytest.raises(RemoteError, match="negative x"):
        client.query(_service("double"), Pose(position=[-1, 2, 3]))
    health = Health(service="x", status="ok", pid=1, uptime=0)
    with pytest.raises(TypeError):  # the wrong request is refused before it is sent
        client.query(_service("double"), health)
    with pytest.raises(RemoteError, match="invalid"):  # and by the queryable, if sent anyway
        client.query(Service("test/double", Health, Pose), health)
    with pytest.raises(BusTimeout):
        client.query(_service("nobody"), Pose(position=[1, 2, 3]), timeout=0.3)


def test_deferred_reply_does_not_block_other_queries(client):
    def slow(req: Pose, responder) -> None:
        threading.Timer(0.8, responder.reply, args=(req,)).start()

    def fast(req: Pose, responder) -> None:
        responder.reply(req)

    client.queryable(_service("slow"), slow)
    client.queryable(_service("fast"), fast)
    time.sleep(0.2)
    result: dict[str, float] = {}

    def ask_slow() -> None:
        client.query(_service("slow"), Pose(position=[1, 1, 1]), timeout=3)
        result["slow"] = time.monotonic()

    t = threading.Thread(target=ask_slow)
    t.start()
    time.sleep(0.1)
    client.query(_service("fast"), Pose(position=[1, 1, 1]), timeout=3)
    result["fast"] = time.monotonic()
    t.join()
    assert result["fast"] < result["slow"]


def test_close_never_hangs_even_when_the_router_is_gone(router):
    bus = Bus(BusSettings(mode="client", connect=router.listen, close_timeout=2.0), "t")
    bus.subscribe(POSE, lambda m: None)
    bus.declare_token("t")
    router.close()
    start = time.monotonic()
    bus.close()
    assert time.monotonic() - start < 4.0


@pytest.mark.service
def test_two_service_processes_talk_both_ways_and_liveliness_follows_them(router, client, spawn):
    health: dict[str, Health] = {}
    client.subscribe(topics.health("*"), lambda h: health.__setitem__(h.service, h))
    alive: dict[str, bool] = {}
    client.watch_liveliness("*", lambda name, up: alive.__setitem__(name, up))

    a = spawn("tests.nodes.echo", "--name", "a", "--peer", "b")
    spawn("tests.nodes.echo", "--name", "b", "--peer", "a")

    def both_talked() -> bool:
        return all(
            n in health
            and health[n].detail.get("peer_messages", 0) > 2
            and health[n].detail.get("queries_ok", 0) > 2
            for n in ("a", "b")
        )

    wait_for(both_talked, 30, "both nodes to receive messages and query answers")
    assert alive.get("a") and alive.get("b")
    # a liveliness query is answered by the router within its timeout; under load, ask again
    wait_for(lambda: client.alive("*") == ["a", "b"], 10, "both tokens in a liveliness query")

    # a bad payload aimed at b is counted by b, which keeps going
    client.session.put("smmp/test/a/pose", b'{"position": "nowhere"}')
    wait_for(lambda: health["b"].invalid_payloads >= 1, 10, "b to count the bad payload")
    seen = health["b"].detail["peer_messages"]
    wait_for(lambda: health["b"].detail["peer_messages"] > seen, 10, "b to keep receiving")

    os.kill(a.pid, signal.SIGKILL)
    wait_for(lambda: alive.get("a") is False, 10, "a's token to vanish")
    assert alive["b"] is True


@pytest.mark.service
def test_sigterm_stops_a_service_gracefully(router, client, spawn):
    proc = spawn("tests.nodes.echo", "--name", "a", "--peer", "b")
    wait_for(lambda: client.alive("a"), 30, "a's token")
    proc.send_signal(signal.SIGTERM)
    assert proc.wait(timeout=10) == 0


def test_a_stop_signal_takes_no_lock_the_loop_it_interrupts_may_hold():
    """A signal handler runs on the main thread between two bytecodes, possibly inside the
    event queue's ``get`` with its lock held. The handler stopped the node by putting onto
    that queue and waited on the lock for ever (once in a suite run, a sim that did not exit
    within 10 s of SIGTERM). Now it only raises a flag, and the loop stops within its poll."""
    from services.node import Node

    node = Node()
    handled = threading.Event()
    with node._events.mutex:  # where the interrupted main thread may be
        threading.Thread(target=lambda: (node.request_stop(), handled.set()), daemon=True).start()
        assert handled.wait(2.0), "the handler waited on the queue's lock"
    assert node.stopping
    loop = threading.Thread(target=node._loop, daemon=True)
    loop.start()
    loop.join(2.0)
    assert not loop.is_alive(), "the loop did not stop"


@pytest.mark.service
def test_zenoh_cli_shows_the_json_of_a_published_message(router, client):
    """As a user would: ``zenoh subscribe -k 'smmp/**' --decoder json`` (PyPI zenoh-cli)."""
    cli = os.path.join(os.path.dirname(sys.executable), "zenoh")
    proc = subprocess.Popen(
        [
            cli,
            "--mode",
            "client",
            "--connect",
            router.listen[0],
            "subscribe",
            "-k",
            "smmp/**",
            "--decoder",
            "json",
        ],
        cwd=REPO_ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    try:
        pub = client.publisher(Topic("world/test/pose", Pose, Delivery.LATEST))
        lines: list[str] = []
        reader = threading.Thread(
            target=lambda: lines.extend(iter(proc.stdout.readline, "")), daemon=True
        )
        reader.start()

        def shown() -> bool:
            pub.put(Pose(position=[4.25, 1.0, 0.5]))
            return any("4.25" in line for line in lines)

        wait_for(shown, 30, "zenoh subscribe to print the pose")
        line = next(line for line in lines if "4.25" in line)
        payload = json.loads(line[line.index("{") :])
        assert payload["position"] == [4.25, 1.0, 0.5]
    finally:
        proc.terminate()
        proc.wait(timeout=10)


def test_publishers_are_delivered_as_the_topic_table_says(client):
    # read back from zenoh's publisher; a burst to a slow subscriber on loopback did not
    # provoke a drop here (20000 samples), so the setting itself is what is checked
    assert client.publisher(topics.MPC_RESULT).lossless
    assert not client.publisher(topics.MPC_STATS).lossless
    assert client.publisher(topics.MPC_COMMAND, lockstep=True).lossless
    assert not client.publisher(topics.MPC_COMMAND, lockstep=False).lossless


def test_latest_takes_only_the_newest_sample_and_counts_an_invalid_one(client):
    """A consumer slower than its stream reads the newest sample, not the oldest waiting one
    (a 20 Hz controller decoding a 200 Hz stream in order acted on states seconds old)."""
    latest = client.latest(POSE)
    assert latest.take() is None
    pub = client.publisher(POSE)
    time.sleep(0.2)
    for k in range(50):
        pub.put(Pose(position=[float(k), 0.0, 0.0]))
    taken = [wait_for(latest.take, 5, "a pose").position[0]]
    deadline = time.monotonic() + 5
    while taken[-1] != 49.0:  # until the last one sent; each take the newest then waiting
        assert time.monotonic() < deadline, f"the last pose never came: took {taken}"
        time.sleep(0.05)
        if (pose := latest.take()) is not None:
            taken.append(pose.position[0])
    assert taken == sorted(set(taken))  # never an older one after a newer
    assert len(taken) < 10  # the 50 were sent at once: most were skipped, not queued
    assert latest.take() is None  # taken once
    client.session.put("smmp/test/pose", b"not json at all")
    time.sleep(0.2)
    assert latest.take() is None
    assert client.stats.invalid >= 1
