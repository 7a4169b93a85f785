"""``python -m services.healthcheck NAME``: exit 0 when NAME's liveliness token is up."""

from __future__ import annotations

import argparse
import sys

from services import topics
from services.bus import Bus
from services.settings import BusSettings


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m services.healthcheck", description=__doc__)
    parser.add_argument("service")
    parser.add_argument("--connect", action="append", help="router endpoint")
    parser.add_argument("--timeout", type=float, default=2.0)
    args = parser.parse_args(argv)
    settings = BusSettings(**({"connect": args.connect} if args.connect else {}))
    with Bus(settings, "healthcheck") as bus:
        up = bus.alive(bus.key(topics.ALIVE, args.service), timeout=args.timeout)
    print("up" if up else "down")
    return 0 if up else 1


if __name__ == "__main__":
    sys.exit(main())
