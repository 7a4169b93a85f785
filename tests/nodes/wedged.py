"""A test node (tests only) whose loop wedges ``--after`` s after it starts: its Zenoh session
and liveliness token live on, as a real node's would when a handler hangs."""

from __future__ import annotations

import argparse
import sys
import threading

from services.node import Node, run_node


class WedgedNode(Node):
    name = "wedged"

    @classmethod
    def add_arguments(cls, parser: argparse.ArgumentParser) -> None:
        parser.add_argument("--after", type=float, default=3.0, help="s before the loop hangs")

    def setup(self) -> None:
        self.every(self.options.after, self.hang)

    def hang(self) -> None:
        threading.Event().wait()  # never set: the loop is stuck here for good


if __name__ == "__main__":
    sys.exit(run_node(WedgedNode))
