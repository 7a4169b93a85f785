"""An MCAP file of the bus: every message on its own channel with the JSON Schema of its
model, and Foxglove's well-known messages derived from ground truth."""

from __future__ import annotations

import json
import threading
import time
from pathlib import Path

from mcap.writer import CompressionType, Writer

from schemas import MODELS_BY_ID

__all__ = ["McapRecorder"]


class McapRecorder:
    def __init__(self, path: Path) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._file = self.path.open("wb")
        self._writer = Writer(self._file, compression=CompressionType.ZSTD)
        self._writer.start(profile="", library="smmp")
        self._schemas: dict[str, int] = {}
        self._channels: dict[str, int] = {}
        self._lock = threading.Lock()
        self.counts: dict[str, int] = {}
        self.closed = False

    def _schema(self, name: str, schema: dict) -> int:
        if name not in self._schemas:
            self._schemas[name] = self._writer.register_schema(
                name=name, encoding="jsonschema", data=json.dumps(schema).encode()
            )
        return self._schemas[name]

    def _channel(self, topic: str, schema_name: str, schema: dict | None) -> int:
        if topic not in self._channels:
            schema_id = self._schema(schema_name, schema) if schema is not None else 0
            self._channels[topic] = self._writer.register_channel(
                topic=topic, message_encoding="json", schema_id=schema_id
            )
        return self._channels[topic]

    def write(
        self, topic: str, data: bytes, schema_id: str | None, stamp: float | None = None
    ) -> None:
        """A bus message as it came, under the schema its encoding names (if known)."""
        model = MODELS_BY_ID.get(schema_id or "")
        with self._lock:
            if self.closed:
                return
            channel = self._channel(
                topic, model.schema_name if model else "", model.json_schema() if model else None
            )
            now = time.time_ns()
            publish = int(stamp * 1e9) if stamp is not None else now
            self._writer.add_message(
                channel_id=channel, log_time=now, data=data, publish_time=publish
            )
            self.counts[topic] = self.counts.get(topic, 0) + 1

    def write_foxglove(
        self, topic: str, schema_name: str, schema: dict, message: dict, stamp: float
    ) -> None:
        with self._lock:
            if self.closed:
                return
            channel = self._channel(topic, schema_name, schema)
            self._writer.add_message(
                channel_id=channel,
                log_time=time.time_ns(),
                data=json.dumps(message).encode(),
                publish_time=int(stamp * 1e9),
            )
            self.counts[topic] = self.counts.get(topic, 0) + 1

    def close(self) -> None:
        with self._lock:
            if self.closed:
                return
            self.closed = True
            self._writer.finish()
            self._file.close()
