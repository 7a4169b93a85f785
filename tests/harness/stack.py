"""The whole stack as processes for a test: the router and every service in lockstep over
loopback, supervised, with a gateway on a free port; stopped whatever happens."""

from __future__ import annotations

import contextlib
import threading
from collections.abc import Iterator
from pathlib import Path

from services.launcher import SERVICES, Launcher, free_endpoint

__all__ = ["running_stack"]


@contextlib.contextmanager
def running_stack(
    tmp: Path, scene: str = "household", recorder_args: tuple[str, ...] = ()
) -> Iterator[tuple[Launcher, str]]:
    """(the launcher, the gateway's URL) of a healthy stack; data, logs and the recording
    (``tmp/run.mcap``) under ``tmp``."""
    port = int(free_endpoint().rsplit(":", 1)[1])
    launcher = Launcher(
        services=SERVICES,
        scene=scene,
        clock="lockstep",
        endpoint=free_endpoint(),
        log_dir=tmp / "logs",
        env={"SMMP_DATA_DIR": str(tmp / "data"), "SMMP_GATEWAY_PORT": str(port)},
        extra_args={"recorder": ["--output", str(tmp / "run.mcap"), *recorder_args]},
    )
    launcher.start()
    stop = threading.Event()
    supervisor = threading.Thread(target=launcher.supervise, args=(stop,), daemon=True)
    try:
        assert launcher.wait_healthy(300) == [], "the stack did not come up"
        supervisor.start()
        yield launcher, f"http://127.0.0.1:{port}"
    finally:
        stop.set()
        launcher.shutdown()
