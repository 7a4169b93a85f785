"""The motion planner's one exception: a typed failure the bus reply carries as it is."""

from __future__ import annotations

from schemas.motion import PlanFailureKind

__all__ = ["PlanFailure"]


class PlanFailure(Exception):
    """No plan: ``kind`` (the bus's :data:`schemas.PlanFailureKind`) says which failure, and
    ``reason`` says why in words."""

    def __init__(self, kind: PlanFailureKind, reason: str) -> None:
        super().__init__(f"{kind}: {reason}")
        self.kind, self.reason = kind, reason
