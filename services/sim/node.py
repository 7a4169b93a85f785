"""The sim node (not yet built: it only announces its health)."""

from __future__ import annotations

from services.node import Node


class SimNode(Node):
    name = "sim"
