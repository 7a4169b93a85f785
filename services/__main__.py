"""``python -m services up|demo``: run the whole system on this machine."""

from __future__ import annotations

import argparse
import logging
import signal
import sys
import threading

from services.launcher import SERVICES, Launcher


def _up(args: argparse.Namespace) -> int:
    launcher = Launcher(
        services=args.services or SERVICES,
        scene=args.scene,
        clock=args.clock,
        endpoint=args.endpoint,
        log_dir=args.log_dir,
    )
    stop = threading.Event()
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    signal.signal(signal.SIGINT, lambda *_: stop.set())
    launcher.start()
    try:
        missing = launcher.wait_healthy(args.timeout)
        if missing:
            logging.error("not healthy after %.0f s: %s", args.timeout, ", ".join(missing))
            return 1
        logging.info("all services healthy: %s", ", ".join(launcher.alive()))
        if args.check:
            return 0
        launcher.supervise(stop)
        return 0
    finally:
        launcher.shutdown()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m services", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    up = sub.add_parser("up", help="start the router and every service; Ctrl-C stops all")
    up.add_argument("--scene", default="household")
    up.add_argument("--clock", choices=["lockstep", "realtime"], default="lockstep")
    up.add_argument("--endpoint", default="tcp/127.0.0.1:7447", help="router listen endpoint")
    up.add_argument("--services", nargs="*", help=f"subset of {', '.join(SERVICES)}")
    up.add_argument("--log-dir", type=lambda p: __import__("pathlib").Path(p), default=None)
    up.add_argument("--timeout", type=float, default=60.0, help="s to wait for health")
    up.add_argument("--check", action="store_true", help="exit once all are healthy")
    from services.demo import add_parser, run_demo

    add_parser(sub)
    args = parser.parse_args(argv)
    logging.basicConfig(
        level=logging.INFO if args.command == "up" else logging.WARNING,
        format="%(asctime)s %(name)s %(levelname)s %(message)s",
    )
    if args.command == "up":
        return _up(args)
    if args.command == "demo":
        return run_demo(args.scene, args.clock, args.output, args.timeout)
    return 2


if __name__ == "__main__":
    sys.exit(main())
