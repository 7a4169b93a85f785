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
from services.node import Node, run_node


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
        self.pub = self.publisher(f"test/{self.name}/pose", Pose)
        self.subscribe(f"test/{self.peer}/pose", Pose, self.on_peer_pose)
        self.queryable(f"test/{self.name}/echo", Pose, self.on_echo, on_loop=False)
        self.every(0.1, self.tick)

    def on_peer_pose(self, pose: Pose) -> None:
        self.detail["peer_messages"] += 1
        self.detail["peer_last"] = pose.position[0]

    def on_echo(self, request: Pose, responder: Responder) -> None:
        self.detail["queries_answered"] += 1
        responder.reply(Pose(position=[2 * v for v in request.position]))

    def tick(self) -> None:
        self.seq += 1
        self.pub.put(Pose(position=[float(self.seq), 0.0, 0.0]))
        try:
            reply = self.bus.query(
                self.key(f"test/{self.peer}/echo"),
                Pose(position=[float(self.seq), 1.0, 0.0]),
                Pose,
                timeout=0.5,
            )
            if reply.position == [2.0 * self.seq, 2.0, 0.0]:
                self.detail["queries_ok"] += 1
        except BusError:
            pass


if __name__ == "__main__":
    sys.exit(run_node(EchoNode))
