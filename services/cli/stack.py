"""``smmp up``, ``smmp demo``, ``smmp bench``: the whole stack on this machine."""

from __future__ import annotations

import importlib
import logging
import os
import signal
import threading
from pathlib import Path
from typing import Annotated, Literal

import typer

from services.bus import Router
from services.launcher import SERVICES, Launcher, StackRunning
from services.settings import DEFAULT_ROUTER, ServiceSettings

__all__ = ["bench", "demo", "router", "up"]

_defaults = ServiceSettings()
Clock = Literal["lockstep", "realtime"]

SceneOption = Annotated[
    str, typer.Option(help="a scene's name (robots/scenes) or a YAML file's path; env SMMP_SCENE")
]
ClockOption = Annotated[
    Clock,
    typer.Option(help="lockstep: deterministic, as fast as it goes; realtime: wall clock"),
]


def _service_names(names: list[str] | None) -> list[str]:
    """``--services a,b --services c`` -> [a, b, c], each checked against the services."""
    chosen = [n for item in names or [] for n in item.split(",") if n] or list(SERVICES)
    unknown = sorted(set(chosen) - set(SERVICES))
    if unknown:
        raise typer.BadParameter(f"unknown {unknown}; the services are {', '.join(SERVICES)}")
    return chosen


def up(
    scene: SceneOption = _defaults.scene,
    clock: ClockOption = _defaults.clock,
    endpoint: Annotated[str, typer.Option(help="the router's listen endpoint")] = DEFAULT_ROUTER,
    join: Annotated[
        str | None,
        typer.Option(
            help="join the router at this endpoint (`smmp router` on another host) instead "
            "of starting one here; with --services, the stack spreads over hosts"
        ),
    ] = None,
    services: Annotated[
        list[str] | None,
        typer.Option(help=f"a subset of {', '.join(SERVICES)} (repeat, or comma-separated)"),
    ] = None,
    log_dir: Annotated[
        Path | None, typer.Option(help="each service's output (default: <data dir>/logs)")
    ] = None,
    timeout: Annotated[float, typer.Option(help="s to wait until every service is up")] = 60.0,
    check: Annotated[bool, typer.Option(help="exit 0 once every service is up")] = False,
) -> None:
    """Start the Zenoh router (or join one) and the services; Ctrl-C or SIGTERM stops them."""
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(levelname)s %(message)s")
    launcher = Launcher(
        services=_service_names(services),
        scene=scene,
        clock=clock,
        endpoint=join or endpoint,
        log_dir=log_dir,
        own_router=join is None,
    )
    stop = threading.Event()
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    signal.signal(signal.SIGINT, lambda *_: stop.set())
    try:
        launcher.start()
    except StackRunning as err:
        logging.error("%s", err)
        raise typer.Exit(1) from None
    try:
        missing = launcher.wait_healthy(timeout)
        if missing:
            logging.error("not healthy after %.0f s: %s", timeout, ", ".join(missing))
            raise typer.Exit(1)
        logging.info("all services healthy: %s", ", ".join(launcher.alive()))
        if not check:
            launcher.supervise(stop)
    finally:
        launcher.shutdown()


def router(
    listen: Annotated[
        list[str], typer.Option(help="endpoints to listen on, e.g. tcp/0.0.0.0:7447 (repeat)")
    ],
    credentials_file: Annotated[
        Path | None,
        typer.Option(
            help="admit only sessions with a user:password listed here; env "
            "SMMP_ZENOH_CREDENTIALS_FILE",
            envvar="SMMP_ZENOH_CREDENTIALS_FILE",
        ),
    ] = None,
) -> None:
    """Run only the Zenoh router, for services spread over several hosts (``smmp up --join
    ENDPOINT --services ...`` on each). Ctrl-C or SIGTERM stops it."""
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(levelname)s %(message)s")
    if credentials_file is not None and not credentials_file.is_file():
        raise typer.BadParameter(f"no credentials file {credentials_file}")
    stop = threading.Event()
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    signal.signal(signal.SIGINT, lambda *_: stop.set())
    running = Router(listen, credentials_file=credentials_file)
    logging.info(
        "zenoh router listening on %s%s",
        ", ".join(listen),
        " (authenticated sessions only)" if credentials_file else "",
    )
    try:
        stop.wait()
    finally:
        running.close()


def demo(
    scene: SceneOption = "household",
    clock: ClockOption = "lockstep",
    output: Annotated[
        Path, typer.Option(help="recording, plots and logs; env SMMP_DEMO_OUTPUT")
    ] = Path(os.environ.get("SMMP_DEMO_OUTPUT", "demo_output")),
    timeout: Annotated[float, typer.Option(help="wall s for the goal")] = 900.0,
    story: Annotated[
        Path | None,
        typer.Option(help="the story file (default: <scene>.story.yaml beside the scene)"),
    ] = None,
) -> None:
    """A scene's story through the REST API: the household's is Fig. 6 (the tea can, two
    interventions), the closet's Fig. 5 (the door, two pedestrians)."""
    from services.core.scene import SceneError
    from services.core.scene_file import SceneFileError
    from services.demo import run_demo

    try:
        code = run_demo(scene, clock, output, timeout, story)
    except (SceneError, SceneFileError) as err:
        typer.echo(f"cannot tell the story: {err}", err=True)
        raise typer.Exit(1) from None
    raise typer.Exit(code)


def bench(
    names: Annotated[
        list[str] | None, typer.Argument(help="bus, sim, motion, task, mpc (default all)")
    ] = None,
) -> None:
    """Run the benchmarks: figures printed and written to .bench/results.json."""
    try:
        runner = importlib.import_module("benchmarks.__main__")
    except ModuleNotFoundError:
        typer.echo("the benchmarks ship with the source checkout: run this from a clone", err=True)
        raise typer.Exit(2) from None
    raise typer.Exit(runner.main(list(names or [])))
