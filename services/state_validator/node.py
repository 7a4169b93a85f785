"""The state validator node: tracked poses in, PDDL facts out (on change), and a snapshot
queryable that answers the facts of a state at or after the time the caller names."""

from __future__ import annotations

import threading
import time

from schemas import FactSet, FactsQuery, TrackedState
from services import topics
from services.bus import Responder
from services.core.robot_model import load_robot
from services.core.scene import load_scene
from services.node import Node, on_bus_thread
from services.state_validator.rules import FactRules

__all__ = ["StateValidatorNode"]

SNAPSHOT_TIMEOUT = 5.0  # wall s a snapshot request may wait for a recent enough state


class StateValidatorNode(Node):
    name = "state_validator"
    description = "Geometric rules from tracked poses to PDDL facts."

    def setup(self) -> None:
        scene = load_scene(self.settings.scene)
        robot = load_robot(scene.robot.urdf, scene.robot.spheres)
        self.rules = FactRules(scene, robot=robot)
        self.pub = self.publisher(topics.FACTS)
        self.stamp = 0.0
        self.lock = threading.Lock()
        self.pending: list[tuple[float, float, Responder]] = []
        self.subscribe(topics.TRACKED, self.on_tracked)
        self.queryable(topics.FACTS_SNAPSHOT, self.on_snapshot)
        self.every(1.0, self.republish)
        self.every(0.1, self.expire)
        self.detail.update(version=0)

    def current(self) -> FactSet:
        return FactSet(
            stamp=self.stamp,
            version=self.rules.version,
            facts=sorted(self.rules.facts),
            stale_objects=self.rules.stale,
        )

    @on_bus_thread  # 200 Hz of frames must not queue behind anything; under self.lock
    def on_tracked(self, state: TrackedState) -> None:
        with self.lock:
            self.stamp = self.sim_time = state.stamp
            changed = self.rules.update(state)
            settled = self.rules.settled
            ready = [r for (t, _, r) in self.pending if self.stamp >= t and settled]
            if not changed and not ready:
                return  # most frames: nothing to publish or answer (a FactSet a frame was 10 %)
            snapshot = self.current()
            self.pending = [p for p in self.pending if p[2] not in ready]
        if changed:
            self.detail["version"] = snapshot.version
            self.pub.put(snapshot)
            self.log.info("facts v%d: %s", snapshot.version, " ".join(snapshot.facts))
        for responder in ready:
            responder.reply(snapshot)

    @on_bus_thread  # answers at once or parks the responder, under self.lock
    def on_snapshot(self, query: FactsQuery, responder: Responder) -> None:
        with self.lock:
            if self.rules.version > 0 and self.stamp >= query.min_stamp and self.rules.settled:
                snapshot = self.current()
            else:
                self.pending.append(
                    (query.min_stamp, time.monotonic() + SNAPSHOT_TIMEOUT, responder)
                )
                return
        responder.reply(snapshot)

    def expire(self) -> None:
        now = time.monotonic()
        with self.lock:
            late = [p for p in self.pending if p[1] < now]
            self.pending = [p for p in self.pending if p[1] >= now]
        for min_stamp, _, responder in late:
            responder.error(
                f"no settled tracked state at or after t = {min_stamp:.3f} s "
                f"(latest {self.stamp:.3f} s)"
            )

    def republish(self) -> None:
        if self.rules.version > 0:
            self.pub.put(self.current())
