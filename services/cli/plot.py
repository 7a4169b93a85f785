"""``smmp plot RECORDING.mcap``: the run's plots from any recording."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

__all__ = ["plot"]


def plot(
    recording: Annotated[Path, typer.Argument(help="an MCAP file the recorder wrote")],
    output: Annotated[
        Path | None, typer.Option(help="folder for the PNGs (default: beside the recording)")
    ] = None,
    scene: Annotated[
        str | None, typer.Option(help="the scene, where the recording's metadata does not say")
    ] = None,
) -> None:
    """The room from above with the run on it, the commands against Table I, and the distances
    to the people (Fig. 5c-f)."""
    from services.demo.plots import write_run_plots

    if not recording.is_file():
        typer.echo(f"no recording at {recording}", err=True)
        raise typer.Exit(1)
    outdir = output or recording.with_suffix("")
    try:
        written = write_run_plots(recording, outdir, scene)
    except Exception as exc:  # a file that is not an MCAP, or not one of ours
        typer.echo(f"cannot plot {recording}: {exc}", err=True)
        raise typer.Exit(1) from None
    if not written:
        typer.echo(f"{recording} has no ground truth to plot", err=True)
        raise typer.Exit(1)
    for path in written:
        typer.echo(str(path))
