"""The state_validator node (not yet built: it only announces its health)."""

from __future__ import annotations

from services.node import Node


class StateValidatorNode(Node):
    name = "state_validator"
