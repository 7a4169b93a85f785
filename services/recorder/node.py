"""The recorder node: the whole bus into an MCAP file, and the same channels live.

Ground truth and tracked state arrive at 200 Hz; they are kept at ``--high-rate`` Hz (default
20) so that an hour's run stays a file one can open; everything else is kept whole. Foxglove
FrameTransforms are derived from ground truth at the same rate; the geometry is sent once per
entity (again when people come or go, and to a live viewer that subscribes); the plan's base
path, the MPC's prediction and the events have Foxglove channels of their own.

``--live-port`` serves every channel on the Foxglove SDK's WebSocket server (on
``--live-host``, loopback by default); open ``ws://HOST:PORT`` in the Foxglove app.
"""

from __future__ import annotations

import argparse
import threading
import time
from pathlib import Path

from schemas import Event, ExecuteAction, GroundTruth, MpcPrediction
from services import topics
from services.core.robot_model import load_robot
from services.core.scene import load_scene
from services.node import Node
from services.recorder import foxglove as fx
from services.recorder.writer import LiveServer, McapRecorder

__all__ = ["RecorderNode"]

HIGH_RATE = {topics.GROUND_TRUTH, topics.TRACKED, topics.CLOCK}


class RecorderNode(Node):
    name = "recorder"
    description = "Every bus message into an MCAP file, with Foxglove's 3D messages, and live."

    @classmethod
    def add_arguments(cls, parser: argparse.ArgumentParser) -> None:
        parser.add_argument("--output", type=Path, help="MCAP path (default under data dir)")
        parser.add_argument(
            "--high-rate", type=float, default=20.0, help="Hz kept of the 200 Hz streams"
        )
        parser.add_argument(
            "--live-port",
            type=int,
            default=8765,
            help="Foxglove WebSocket port; 0 picks a free one, -1 serves none",
        )
        parser.add_argument("--live-host", default="127.0.0.1", help="the live view's bind address")

    def setup(self) -> None:
        self.scene = load_scene(self.settings.scene)
        out = getattr(self.options, "output", None)
        if out is None:
            stamp = time.strftime("%Y%m%d-%H%M%S")
            out = self.settings.data_dir / "recordings" / f"{self.scene.name}-{stamp}.mcap"
        self.recorder = self._open(Path(out))
        self.recorder.metadata(
            "smmp",
            {
                "scene": self.scene.name,
                "scene_file": str(self.scene.path),
                "root": self.key("x")[: -len("/x")],
            },
        )
        self.period = 1.0 / getattr(self.options, "high_rate", 20.0)
        self.robot = load_robot(self.scene.robot.urdf, self.scene.robot.spheres)
        self.last_kept: dict[str, float] = {}
        self.sim_ns = 0  # the latest simulation time seen: the log time of unstamped messages
        self.geometry_lock = threading.Lock()
        self.truth: GroundTruth | None = None
        self.people: set[str] | None = None
        self.viewer_waits = False  # a live viewer subscribed and has not had the geometry yet
        self.high = {self.key(t.key) for t in HIGH_RATE}
        self.derived = {
            self.key(topics.GROUND_TRUTH.key): self._on_truth,
            self.key(topics.EXECUTE.key): self._on_execute,
            self.key(topics.MPC_PREDICTION.key): self._on_prediction,
            self.key(topics.EVENTS.key): self._on_event,
        }
        self.bus.subscribe_raw(self.key("**"), self.on_message)
        self.detail.update(path=str(out), messages=0, live_port=self.recorder.live_port)
        self.log.info("recording to %s; live view on port %s", out, self.recorder.live_port)

    def _open(self, out: Path) -> McapRecorder:
        port = getattr(self.options, "live_port", -1)
        if port < 0:
            return McapRecorder(out)
        live = LiveServer(getattr(self.options, "live_host", "127.0.0.1"), port)
        try:
            return McapRecorder(out, live, on_viewer=self._viewer_joined)
        except RuntimeError as exc:  # the port is taken: record all the same
            self.log.warning("no live view on %s:%s (%s); recording only", live.host, port, exc)
            return McapRecorder(out)

    def keeps(self, key: str, stamp: float | None) -> bool:
        """Whether a high-rate message at ``stamp`` is recorded: one per ``period``.

        A stamp before the last one kept is a new epoch (the simulator resumed from a
        checkpoint, a little back in time): it is kept, and the period counts from it."""
        if stamp is None:
            return True
        last = self.last_kept.get(key)
        if last is not None and 0.0 <= stamp - last < self.period - 1e-9:
            return False
        self.last_kept[key] = stamp
        return True

    def on_message(self, key: str, data: bytes, schema_id: str | None) -> None:
        stamp = _stamp(data)
        if key in self.high and not self.keeps(key, stamp):
            return
        if stamp is not None and (stamp > 0 or key in self.high):
            log_time = fx.nanoseconds(stamp)
            if key in self.high:
                self.sim_ns = log_time
        else:  # no simulation time of its own (goal status, health): the latest one seen
            log_time = self.sim_ns
        self.recorder.write(key, data, schema_id, log_time)
        self.detail["messages"] = sum(self.recorder.counts.values())
        derive = self.derived.get(key)
        if derive is not None:
            try:
                derive(data, log_time)
            except ValueError as exc:  # a sample that does not validate is recorded, not drawn
                self.log.debug("not drawn: %s", exc)

    def _on_truth(self, data: bytes, log_time: int) -> None:
        truth = GroundTruth.model_validate_json(data)
        people = {p.id for p in truth.pedestrians}
        with self.geometry_lock:
            self.truth = truth
            gone, changed = (self.people or set()) - people, people != self.people
            self.people = people
        if gone:
            self.recorder.write_foxglove(
                "scene", fx.pedestrians_gone(sorted(gone), truth.stamp), log_time
            )
        if changed or self.viewer_waits:
            self.viewer_waits = False
            self._send_geometry()
        self.recorder.write_foxglove(
            "tf", fx.frame_transforms(truth, self.robot, self.scene), log_time
        )

    def _viewer_joined(self) -> None:
        # on the server's thread, which must not log (it would wait on a writer that may be
        # waiting on it): the next ground truth sends the geometry
        self.viewer_waits = True

    def _send_geometry(self) -> None:
        with self.geometry_lock:
            truth = self.truth
            if truth is None:
                return
            update = fx.scene_geometry(self.scene, self.robot, truth)
        self.recorder.write_foxglove("scene", update, fx.nanoseconds(truth.stamp))

    def _on_execute(self, data: bytes, log_time: int) -> None:
        execute = ExecuteAction.model_validate_json(data)
        if not execute.cancel:
            update = fx.path_update(self.sim_ns / fx.NS, execute.trajectory)
            self.recorder.write_foxglove("plan", update, self.sim_ns)

    def _on_prediction(self, data: bytes, log_time: int) -> None:
        prediction = MpcPrediction.model_validate_json(data)
        if prediction.states:
            self.recorder.write_foxglove("plan", fx.prediction_update(prediction), log_time)

    def _on_event(self, data: bytes, log_time: int) -> None:
        self.recorder.write_foxglove(
            "log", fx.event_log(Event.model_validate_json(data), log_time), log_time
        )

    def teardown(self) -> None:
        self.recorder.close()
        self.log.info("recorded %s", self.recorder.counts)


def _stamp(data: bytes) -> float | None:
    # the stamp is near the front of these payloads; parse only what is needed
    head = data[:200].decode(errors="ignore")
    i = head.find('"stamp":')
    if i < 0:
        return None
    j = i + 8
    k = j
    while k < len(head) and head[k] in "0123456789.eE+-":
        k += 1
    try:
        return float(head[j:k])
    except ValueError:
        return None
