"""A test node (used by tests only): talks to a peer by messages and by queries.

``python -m tests.nodes.echo --name a --peer b`` publishes a Pose every 0.1 s, answers queries
on ``test/<name>/echo`` with the pose doubled, queries its peer, and reports what it saw in its
health detail.
"""

from __future__ import annotations

import argparse
import sys

from schemas import Pose
from services.bus import BusError, Responder
from services.node import Node, on_bus_thread, run_node
from services.topics import Delivery, Service, Topic


def pose_topic(name: str) -> Topic[Pose]:
    return Topic(f"test/{name}/pose", Pose, Delivery.LATEST)


def echo_service(name: str) -> Service[Pose, Pose]:
    return Service(f"test/{name}/echo", Pose, Pose, doc="the pose doubled")


class EchoNode(Node):
    name = "echo"

    @classmethod
    def add_arguments(cls, parser: argparse.ArgumentParser) -> None:
        parser.add_argument("--name", required=True)
        parser.add_argument("--peer", required=True)

    def setup(self) -> None:
        self.name = self.options.name
        self.peer = self.options.peer
        self.seq = 0
        self.detail.update(peer_messages=0, peer_last=None, queries_ok=0, queries_answered=0)
        self.pub = self.publisher(pose_topic(self.name))
        self.subscribe(pose_topic(self.peer), self.on_peer_pose)
        self.queryable(echo_service(self.name), self.on_echo)
        self.every(0.1, self.tick)

    def on_peer_pose(self, pose: Pose) -> None:
        self.detail["peer_messages"] += 1
        self.detail["peer_last"] = pose.position[0]

    @on_bus_thread
    def on_echo(self, request: Pose, responder: Responder) -> None:
        self.detail["queries_answered"] += 1
        responder.reply(Pose(position=[2 * v for v in request.position]))

    def tick(self) -> None:
        self.seq += 1
        self.pub.put(Pose(position=[float(self.seq), 0.0, 0.0]))
        try:
            reply = self.bus.query(
                echo_service(self.peer), Pose(position=[float(self.seq), 1.0, 0.0]), timeout=0.5
            )
            if reply.position == [2.0 * self.seq, 2.0, 0.0]:
                self.detail["queries_ok"] += 1
        except BusError:
            pass


if __name__ == "__main__":
    sys.exit(run_node(EchoNode))
