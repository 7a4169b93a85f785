"""The recorder as a process: the bus into an MCAP file, read back with the mcap reader."""

from __future__ import annotations

import asyncio
import concurrent.futures
import json
import signal
import socket
import struct
import time

import numpy as np
import pytest
from mcap.reader import make_reader

from schemas import AddPedestrian, Event
from services import topics
from services.core.scene import load_scene
from services.sim.interventions import apply_intervention
from services.sim.world import World
from tests.conftest import wait_for


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


async def _watch_live(port: int, want: set[str], seconds: float) -> dict[str, int]:
    """A Foxglove WebSocket client: subscribes to every advertised channel named in ``want``
    and counts the messages it receives on each, as the Foxglove app would."""
    import websockets

    received: dict[str, int] = {}
    names: dict[int, str] = {}
    async with websockets.connect(f"ws://127.0.0.1:{port}", subprotocols=["foxglove.sdk.v1"]) as ws:
        deadline = asyncio.get_running_loop().time() + seconds
        while asyncio.get_running_loop().time() < deadline:
            try:
                frame = await asyncio.wait_for(ws.recv(), 0.5)
            except TimeoutError:
                continue
            if isinstance(frame, str):
                op = json.loads(frame)
                if op["op"] == "advertise":
                    subs = [
                        {"id": ch["id"], "channelId": ch["id"]}
                        for ch in op["channels"]
                        if ch["schemaName"] in want
                    ]
                    names.update({ch["id"]: ch["schemaName"] for ch in op["channels"]})
                    await ws.send(json.dumps({"op": "subscribe", "subscriptions": subs}))
            elif frame[0] == 1:  # message data: opcode, subscription id, log time, payload
                (sub,) = struct.unpack_from("<I", frame, 1)
                received[names[sub]] = received.get(names[sub], 0) + 1
    return received


@pytest.mark.service
def test_recording_has_every_channel_official_schemas_sim_time_and_a_live_view(
    router, client, spawn, tmp_path
):
    from foxglove_schemas_protobuf.FrameTransforms_pb2 import FrameTransforms
    from foxglove_schemas_protobuf.Log_pb2 import Log
    from foxglove_schemas_protobuf.SceneUpdate_pb2 import SceneUpdate

    official = {
        "foxglove.FrameTransforms": FrameTransforms,
        "foxglove.SceneUpdate": SceneUpdate,
        "foxglove.Log": Log,
    }
    out, port = tmp_path / "run.mcap", _free_port()
    proc = spawn(
        "services.recorder", "--output", str(out), "--high-rate", "1000", "--live-port", str(port)
    )
    wait_for(lambda: client.alive("recorder"), 60, "the recorder")
    truth_pub = client.publisher(topics.GROUND_TRUTH)
    event_pub = client.publisher(topics.EVENTS)
    world = World(load_scene("household"), check_contacts=False)
    pool = concurrent.futures.ThreadPoolExecutor(1)
    live = pool.submit(
        asyncio.run, _watch_live(port, {"foxglove.FrameTransforms", "foxglove.SceneUpdate"}, 4.0)
    )
    time.sleep(1.0)
    stamps = []
    for k in range(120):
        world.step(0.005)
        truth = world.ground_truth()
        if k == 60:  # a person walks in; a stamp summed as the simulator's are, just under 3 s
            apply_intervention(
                world, AddPedestrian(kind="add_pedestrian", id="p1", position=[3.0, 1.5])
            )
            truth = world.ground_truth().model_copy(update={"stamp": 2.9999999999999996})
        stamps.append(truth.stamp)
        truth_pub.put(truth)
        time.sleep(0.004)
    for k in range(7):
        event_pub.put(
            Event(kind="plan", source="test", message=f"plan v{k}", stamp=0.3, wall_time=0.0)
        )
    received = live.result(timeout=30)
    proc.send_signal(signal.SIGTERM)
    assert proc.wait(timeout=20) == 0
    # the live view: channel advertisements, then transforms and geometry as they happen
    assert received.get("foxglove.FrameTransforms", 0) >= 20
    assert received.get("foxglove.SceneUpdate", 0) >= 1

    counts: dict[str, int] = {}
    schemas: dict[str, tuple[str, str]] = {}
    truth_times, scene_updates = [], []
    with out.open("rb") as f:
        for schema, channel, message in make_reader(f).iter_messages():
            counts[channel.topic] = counts.get(channel.topic, 0) + 1
            schemas[channel.topic] = (schema.name, schema.encoding)
            if schema.name in official:  # decodes with the official schema, and is valid by it
                decoded = official[schema.name].FromString(message.data)
                stamps_in = [t.timestamp for t in getattr(decoded, "transforms", [])]
                stamps_in += [e.timestamp for e in getattr(decoded, "entities", [])]
                stamps_in += [decoded.timestamp] if schema.name == "foxglove.Log" else []
                assert all(0 <= t.nanos < 1_000_000_000 for t in stamps_in)
                if schema.name == "foxglove.FrameTransforms":
                    t = decoded.transforms[0].timestamp
                    assert message.log_time == t.seconds * 1_000_000_000 + t.nanos
                if schema.name == "foxglove.SceneUpdate" and channel.topic == "/scene":
                    scene_updates.append(decoded)
            else:
                body = json.loads(message.data)
            if channel.topic == client.key(topics.GROUND_TRUTH.key):
                truth_times.append((message.log_time, body["stamp"]))
    # log_time is simulation time, in integer nanoseconds
    assert [lt for lt, _ in truth_times] == [round(s * 1e9) for _, s in truth_times]
    assert sorted(round(s * 1e9) for s in stamps) == sorted(lt for lt, _ in truth_times)
    assert counts[client.key(topics.EVENTS.key)] >= 7
    assert schemas[client.key(topics.EVENTS.key)] == ("smmp.events.Event", "jsonschema")
    assert schemas[client.key(topics.GROUND_TRUTH.key)] == ("smmp.world.GroundTruth", "jsonschema")
    assert counts["/tf"] == counts[client.key(topics.GROUND_TRUTH.key)] == 120
    assert schemas["/tf"] == ("foxglove.FrameTransforms", "protobuf")
    assert schemas["/scene"] == ("foxglove.SceneUpdate", "protobuf")
    assert schemas["/log"] == ("foxglove.Log", "protobuf") and counts["/log"] >= 7
    # geometry once per entity, locked to its frame: at the start, again when the person came
    # (and once more for the live viewer), never at the recording rate
    assert 2 <= len(scene_updates) <= 4
    first = {e.id: e for e in scene_updates[0].entities}
    owners = {i.split("/")[0] for i in first}
    assert set(world.scene.objects) | {"robot", "walls"} <= owners
    assert all(e.frame_locked and e.frame_id == e.id for i, e in first.items() if i != "walls")
    assert any(i.startswith("robot/") for i in first)
    last = {e.id for e in scene_updates[-1].entities}
    assert "pedestrian/p1" in last and "pedestrian/p1" not in first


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


def test_timestamps_are_integer_nanoseconds_below_a_second():
    from services.recorder.foxglove import nanoseconds, timestamp

    stamp = sum([0.005] * 600)  # 3 s summed step by step: 2.9999999999999587
    ts = timestamp(nanoseconds(stamp))
    assert (ts.sec, ts.nsec) == (3, 0)
    assert (
        timestamp(nanoseconds(12.3456789012)).sec,
        timestamp(nanoseconds(12.3456789012)).nsec,
    ) == (
        12,
        345678901,
    )


def test_geometry_locked_to_its_frames_lands_where_the_world_has_it():
    """Each primitive, composed with its frame's transform, is where the scene's own shapes
    are: geometry sent once in link frames draws the world as it is."""
    import pinocchio as pin
    from foxglove_schemas_protobuf.FrameTransforms_pb2 import FrameTransforms
    from foxglove_schemas_protobuf.SceneUpdate_pb2 import SceneUpdate

    from schemas import SetJoint
    from services.core.robot_model import load_robot
    from services.core.se3 import pose_to_se3
    from services.recorder.foxglove import frame_transforms, scene_geometry
    from services.sim.interventions import apply_intervention as apply

    scene = load_scene("household")
    world = World(scene, check_contacts=False)
    apply(world, SetJoint(kind="set_joint", object="cabinet", value=1.0))  # a door ajar
    truth = world.ground_truth()
    robot = load_robot(scene.robot.urdf, scene.robot.spheres)

    def se3(t, r):
        return pose_to_se3([t.x, t.y, t.z], [r.x, r.y, r.z, r.w])

    tf = FrameTransforms.FromString(frame_transforms(truth, robot, scene).encode())
    frames = {t.child_frame_id: se3(t.translation, t.rotation) for t in tf.transforms}
    update = SceneUpdate.FromString(scene_geometry(scene, robot, truth).encode())
    drawn: dict[str, list[pin.SE3]] = {}
    for entity in update.entities:
        if entity.frame_id == "world":
            continue
        for prim in [*entity.cubes, *entity.cylinders, *entity.spheres]:
            pose = frames[entity.frame_id] * se3(prim.pose.position, prim.pose.orientation)
            drawn.setdefault(entity.frame_id.split("/")[0], []).append(pose)
    for state in truth.objects:
        obj = scene.objects[state.name]
        pose = pose_to_se3(state.pose.position, state.pose.orientation)
        for shape in obj.shapes(pose, state.joints):
            nearest = min(
                float(np.linalg.norm(pin.log6(shape.placement.inverse() * d).vector))
                for d in drawn[state.name]
            )
            assert nearest < 1e-6, (state.name, shape.name)


def test_a_live_port_in_use_records_all_the_same(tmp_path):
    import argparse

    from services.recorder.node import RecorderNode

    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        node = RecorderNode(options=argparse.Namespace(live_port=taken.getsockname()[1]))
        recorder = node._open(tmp_path / "run.mcap")
    assert recorder.live_port is None
    recorder.write("smmp/x", b"{}", None, 5)
    recorder.close()
    with (tmp_path / "run.mcap").open("rb") as f:
        (message,) = [m for _, _, m in make_reader(f).iter_messages()]
    assert message.log_time == 5
