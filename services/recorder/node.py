"""The recorder node: the whole bus into an MCAP file.

Ground truth and tracked state arrive at 200 Hz; they are kept at ``--high-rate`` Hz (default
20) so that an hour's run stays a file one can open; everything else is kept whole. Foxglove
FrameTransforms and SceneUpdate are derived from ground truth at the same rate.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from schemas import GroundTruth
from services import topics
from services.core.robot_model import load_robot
from services.core.scene import load_scene
from services.node import Node
from services.recorder.foxglove import (
    FRAME_TRANSFORMS_SCHEMA,
    SCENE_UPDATE_SCHEMA,
    frame_transforms,
    scene_update,
)
from services.recorder.writer import McapRecorder

__all__ = ["RecorderNode"]

HIGH_RATE = {topics.GROUND_TRUTH, topics.TRACKED, topics.CLOCK}


class RecorderNode(Node):
    name = "recorder"
    description = "Every bus message into an MCAP file, with Foxglove's 3D messages."

    @classmethod
    def add_arguments(cls, parser: argparse.ArgumentParser) -> None:
        parser.add_argument("--output", type=Path, help="MCAP path (default under data dir)")
        parser.add_argument(
            "--high-rate", type=float, default=20.0, help="Hz kept of the 200 Hz streams"
        )

    def setup(self) -> None:
        self.scene = load_scene(self.settings.scene)
        out = getattr(self.options, "output", None)
        if out is None:
            stamp = time.strftime("%Y%m%d-%H%M%S")
            out = self.settings.data_dir / "recordings" / f"{self.scene.name}-{stamp}.mcap"
        self.recorder = McapRecorder(out)
        self.period = 1.0 / getattr(self.options, "high_rate", 20.0)
        self.robot = load_robot(self.scene.robot.urdf, self.scene.robot.spheres)
        self.last_kept: dict[str, float] = {}
        self.high = {self.key(t.key) for t in HIGH_RATE}
        self.truth_key = self.key(topics.GROUND_TRUTH.key)
        self.bus.subscribe_raw(self.key("**"), self.on_message)
        self.detail.update(path=str(out), messages=0)
        self.log.info("recording to %s", out)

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
        if key in self.high and not self.keeps(key, _stamp(data)):
            return
        self.recorder.write(key, data, schema_id)
        self.detail["messages"] = sum(self.recorder.counts.values())
        if key == self.truth_key:
            try:
                truth = GroundTruth.model_validate_json(data)
            except ValueError:
                return
            self.recorder.write_foxglove(
                "foxglove/tf",
                "foxglove.FrameTransforms",
                FRAME_TRANSFORMS_SCHEMA,
                frame_transforms(truth, self.robot),
                truth.stamp,
            )
            self.recorder.write_foxglove(
                "foxglove/scene",
                "foxglove.SceneUpdate",
                SCENE_UPDATE_SCHEMA,
                scene_update(truth, self.scene, self.robot),
                truth.stamp,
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
