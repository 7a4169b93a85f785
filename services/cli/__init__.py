"""``smmp``: the one command line of the system (``python -m services`` is the same).

    smmp up [--scene S] [--clock C] [--check]   start the router and every service here
    smmp router --listen E; smmp up --join E --services a,b
                                                 one router, the services on several hosts
    smmp demo [--scene S]                        the Fig. 6 story, printed, recorded, plotted
    smmp goal FACT...                            submit a goal and follow it; exit 1 if it fails
    smmp intervene move|joint|add-ped|remove-ped change the world as a person would
    smmp watch                                   live events and goal status
    smmp state                                   facts, tracked objects, robot, pedestrians
    smmp scene check FILE                        validate a scene file
    smmp plot RECORDING.mcap                     the run's plots from a recording
    smmp bench [NAME...]                         the benchmarks (from a source checkout)

Built on typer; the REST commands speak through :class:`services.client.Client`.
"""

from __future__ import annotations

import sys

from services.cli.app import app

__all__ = ["app", "main"]


def main(argv: list[str] | None = None, prog_name: str = "smmp") -> int:
    """Run the CLI; returns the exit code (``smmp`` and ``python -m services`` call this)."""
    try:
        app(args=argv, prog_name=prog_name, standalone_mode=True)
    except SystemExit as exc:
        code = exc.code
        return code if isinstance(code, int) else (0 if code is None else 1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
