"""``python -m services.healthcheck NAME``: exit 0 when NAME is up and its loop turns.

A liveliness token only says that the process holds a Zenoh session; a node whose loop is
wedged keeps it. So the check also waits for one of the node's own health reports, which
its loop publishes every ``SMMP_HEALTH_PERIOD`` s, with the status ``ok``.
"""

from __future__ import annotations

import argparse
import sys
import threading

from schemas import Health
from services import topics
from services.bus import Bus
from services.settings import BusSettings

__all__ = ["check", "main"]


def check(bus: Bus, service: str, timeout: float) -> str | None:
    """None when ``service`` is healthy, else why not."""
    if not bus.alive(service, timeout=timeout):
        return "no liveliness token"
    report: list[Health] = []
    arrived = threading.Event()

    def on_health(health: Health) -> None:
        report.append(health)
        arrived.set()

    subscriber = bus.subscribe(topics.health(service), on_health)
    try:
        if not arrived.wait(timeout):
            return f"no health report from its loop within {timeout:.1f} s"
    finally:
        subscriber.undeclare()
    if report[-1].status != "ok":
        return f"status {report[-1].status}"
    return None


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m services.healthcheck", description=__doc__)
    parser.add_argument("service")
    parser.add_argument("--connect", action="append", help="router endpoint")
    parser.add_argument("--timeout", type=float, default=3.0, help="s to wait for each sign")
    args = parser.parse_args(argv)
    settings = BusSettings(**({"connect": args.connect} if args.connect else {}))
    with Bus(settings, "healthcheck") as bus:
        problem = check(bus, args.service, args.timeout)
    print("up" if problem is None else f"down: {problem}")
    return 0 if problem is None else 1


if __name__ == "__main__":
    sys.exit(main())
