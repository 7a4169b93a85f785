"""A recording of the bus through the Foxglove SDK: every bus message on its own channel with
the JSON Schema of its model, and Foxglove's well-known messages (official schemas, protobuf)
derived from it. Every channel goes to the MCAP file and, when asked for, to the SDK's live
WebSocket server, so that the Foxglove app shows a running stack with the same channels a
recording has.

``log_time`` is simulation time (integer nanoseconds): a lockstep run plays back at the speed it
was simulated, in line with the plots. A message without a stamp of its own is logged at the
latest simulation time seen.
"""

from __future__ import annotations

import json
import threading
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import foxglove
from foxglove import channels as fc

from schemas import MODELS_BY_ID

__all__ = ["FOXGLOVE_TOPICS", "LiveServer", "McapRecorder"]

FOXGLOVE_TOPICS = {
    "tf": "/tf",
    "scene": "/scene",
    "plan": "/plan",
    "log": "/log",
}


@dataclass(frozen=True)
class LiveServer:
    """Where the live view listens: loopback by default, as the stream is unauthenticated;
    port 0 picks a free one."""

    host: str = "127.0.0.1"
    port: int = 8765


class _Subscribed(foxglove.ServerListener):
    """Calls ``on_scene`` when a viewer subscribes to the scene channel: a viewer that joins
    late has not seen the geometry, which is sent once."""

    def __init__(self, on_scene) -> None:
        self.on_scene = on_scene

    def on_subscribe(self, client, channel) -> None:
        if channel.topic == FOXGLOVE_TOPICS["scene"]:
            self.on_scene()


class McapRecorder:
    def __init__(self, path: Path, live: LiveServer | None = None, on_viewer=None) -> None:
        """``live``: also serve every channel on a Foxglove WebSocket server (``RuntimeError``
        if its port is in use). ``on_viewer``: called (on the server's thread, which must not
        log on a channel) when a viewer subscribes to the scene."""
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.context = foxglove.Context()
        self.server = None
        if live is not None:  # first: a port in use raises before the file is begun
            self.server = foxglove.start_server(
                name="smmp",
                host=live.host,
                port=live.port,
                context=self.context,
                server_listener=_Subscribed(on_viewer or (lambda: None)),
            )
        self._writer = foxglove.open_mcap(self.path, allow_overwrite=True, context=self.context)
        self._channels: dict[str, foxglove.Channel] = {}
        self.tf = fc.FrameTransformsChannel(FOXGLOVE_TOPICS["tf"], context=self.context)
        self.scene = fc.SceneUpdateChannel(FOXGLOVE_TOPICS["scene"], context=self.context)
        self.plan = fc.SceneUpdateChannel(FOXGLOVE_TOPICS["plan"], context=self.context)
        self.log = fc.LogChannel(FOXGLOVE_TOPICS["log"], context=self.context)
        self._lock = threading.Lock()
        self.counts: dict[str, int] = {}
        self.closed = False

    @property
    def live_port(self) -> int | None:
        return self.server.port if self.server is not None else None

    def _channel(self, topic: str, schema_id: str | None) -> foxglove.Channel:
        channel = self._channels.get(topic)
        if channel is None:
            model = MODELS_BY_ID.get(schema_id or "")
            schema = (
                foxglove.Schema(
                    name=model.schema_name,
                    encoding="jsonschema",
                    data=json.dumps(model.json_schema()).encode(),
                )
                if model is not None
                else None
            )
            channel = foxglove.Channel(
                topic, message_encoding="json", schema=schema, context=self.context
            )
            self._channels[topic] = channel
        return channel

    def write(self, topic: str, data: bytes, schema_id: str | None, log_time: int) -> None:
        """A bus message as it came, under the schema its encoding names (if known);
        ``log_time``: simulation time (ns)."""
        with self._lock:
            if self.closed:
                return
            self._channel(topic, schema_id).log(data, log_time=log_time)
            self.counts[topic] = self.counts.get(topic, 0) + 1

    def write_foxglove(self, name: str, message: Any, log_time: int) -> None:
        """A well-known message on the channel ``name`` of :data:`FOXGLOVE_TOPICS`."""
        with self._lock:
            if self.closed:
                return
            getattr(self, name).log(message, log_time=log_time)
            topic = FOXGLOVE_TOPICS[name]
            self.counts[topic] = self.counts.get(topic, 0) + 1

    def metadata(self, name: str, values: dict[str, str]) -> None:
        """A metadata record of the file (what a reader needs to interpret it)."""
        with self._lock:
            if not self.closed:
                self._writer.write_metadata(name, values)

    def close(self) -> None:
        with self._lock:
            if self.closed:
                return
            self.closed = True
            if self.server is not None:
                self.server.stop()
            self._writer.close()
