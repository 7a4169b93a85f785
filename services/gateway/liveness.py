"""Which services are up, and which only flicker up between crashes.

A liveliness token says a process is alive now; a process that crashes in a loop has its
token up for a moment after each restart, and a probe that asks at that moment sees it up.
:class:`LivenessTracker` follows the tokens' changes and calls a service healthy only while
its token is up and, if it was ever lost, has stayed up for ``stable_after`` seconds since it
came back: a crash loop reads as restarting (503), and a service that restarted once reads
as up again once it has proved it stays.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass

__all__ = ["LivenessTracker", "ServiceLiveness"]


@dataclass(frozen=True)
class ServiceLiveness:
    """One service as the tracker sees it: ``healthy``, its token ``up``, how many times the
    token was ``lost``, and the state in words (``up``, ``down``, ``restarting ...``)."""

    healthy: bool
    up: bool
    lost: int
    state: str


class LivenessTracker:
    """Token changes in, per-service health out; safe to feed from the bus's thread."""

    def __init__(self, stable_after: float = 10.0, clock: Callable[[], float] = time.monotonic):
        self.stable_after, self.clock = stable_after, clock
        self._lock = threading.Lock()
        self._up_since: dict[str, float] = {}
        self._lost: dict[str, int] = {}

    def on_change(self, name: str, up: bool) -> None:
        """The token of ``name`` appeared (``up``) or vanished."""
        with self._lock:
            if up:
                self._up_since.setdefault(name, self.clock())
            elif self._up_since.pop(name, None) is not None:
                self._lost[name] = self._lost.get(name, 0) + 1

    def status(self, names: Iterable[str]) -> dict[str, ServiceLiveness]:
        """The liveness of each of ``names``."""
        now = self.clock()
        out = {}
        with self._lock:
            for name in names:
                since, lost = self._up_since.get(name), self._lost.get(name, 0)
                if since is None:
                    state = f"down (token lost {lost} times)" if lost else "down"
                    out[name] = ServiceLiveness(False, False, lost, state)
                elif lost and now - since < self.stable_after:
                    state = (
                        f"restarting: token lost {lost} times, up {now - since:.1f} s "
                        f"of the {self.stable_after:.0f} s that prove it stays"
                    )
                    out[name] = ServiceLiveness(False, True, lost, state)
                else:
                    out[name] = ServiceLiveness(True, True, lost, "up")
        return out
