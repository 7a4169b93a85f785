"""The recorder as a process: the bus into an MCAP file, read back with the mcap reader."""

from __future__ import annotations

import json
import signal
import time

import pytest
from mcap.reader import make_reader

from schemas import Event
from services import topics
from services.core.scene import load_scene
from services.sim.world import World
from tests.conftest import wait_for


@pytest.mark.service
def test_recording_has_every_channel_its_schemas_and_counts(router, client, spawn, tmp_path):
    out = tmp_path / "run.mcap"
    proc = spawn("services.recorder", "--output", str(out), "--high-rate", "20")
    wait_for(lambda: client.alive("recorder"), 60, "the recorder")
    truth_pub = client.publisher(topics.GROUND_TRUTH)
    event_pub = client.publisher(topics.EVENTS)
    time.sleep(0.5)
    world = World(load_scene("household"), check_contacts=False)
    for _ in range(100):  # 0.5 s at 200 Hz
        world.step(0.005)
        truth_pub.put(world.ground_truth())
        time.sleep(0.002)
    for k in range(7):
        event_pub.put(Event(kind="plan", source="test", message=f"plan v{k}", wall_time=0.0))
    time.sleep(1.0)
    proc.send_signal(signal.SIGTERM)
    assert proc.wait(timeout=20) == 0
    counts: dict[str, int] = {}
    schemas: dict[str, tuple[str, str]] = {}
    with out.open("rb") as f:
        reader = make_reader(f)
        for schema, channel, message in reader.iter_messages():
            counts[channel.topic] = counts.get(channel.topic, 0) + 1
            schemas[channel.topic] = (schema.name, schema.encoding)
            json.loads(message.data)
    assert counts[client.key(topics.EVENTS.key)] >= 7  # the recorder's own events come on top
    assert schemas[client.key(topics.EVENTS.key)] == ("smmp.events.Event", "jsonschema")
    # 0.5 s of 200 Hz ground truth, kept at 20 Hz
    assert 9 <= counts[client.key(topics.GROUND_TRUTH.key)] <= 11
    assert schemas[client.key(topics.GROUND_TRUTH.key)] == ("smmp.world.GroundTruth", "jsonschema")
    assert counts["foxglove/tf"] == counts[client.key(topics.GROUND_TRUTH.key)]
    assert schemas["foxglove/tf"] == ("foxglove.FrameTransforms", "jsonschema")
    assert schemas["foxglove/scene"] == ("foxglove.SceneUpdate", "jsonschema")
    with out.open("rb") as f:
        _, _, first = next(make_reader(f).iter_messages(topics=["foxglove/scene"]))
    entities = {e["id"] for e in json.loads(first.data)["entities"]}
    assert {"cabinet", "tea_can", "robot", "walls"} <= entities


def test_the_recorder_keeps_recording_when_the_simulators_clock_resumes_earlier():
    """After a simulator restart its clock resumes from the last checkpoint, up to half a
    simulated second back: the 20 Hz downsampling must not drop everything until then."""
    from services.recorder.node import RecorderNode

    node = RecorderNode()
    node.period, node.last_kept = 0.05, {}
    stamps = [round(0.005 * k, 3) for k in range(200)]  # 1 s at 200 Hz
    stamps += [round(0.6 + 0.005 * k, 3) for k in range(100)]  # resumed at 0.6 s
    kept = [t for t in stamps if node.keeps("truth", t)]
    before, after = kept[:20], kept[20:]
    assert before == pytest.approx([0.05 * k for k in range(20)])
    assert after == pytest.approx([0.6 + 0.05 * k for k in range(10)])
