"""The typer application: global options, and every command in its place."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Annotated

import typer

from services.cli import api, plot, scene, stack
from services.client import DEFAULT_URL, Client

__all__ = ["Gateway", "app"]

app = typer.Typer(
    name="smmp",
    help="Dynamic sequential mobile manipulation on Virtual Kinematic Chains.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    rich_markup_mode="rich",
)


@dataclass(frozen=True)
class Gateway:
    """Where the REST commands go (``--url``, ``--token``)."""

    url: str
    token: str | None

    def client(self) -> Client:
        return Client(self.url, token=self.token)


@app.callback()
def _options(
    ctx: typer.Context,
    url: Annotated[
        str, typer.Option(envvar="SMMP_GATEWAY_URL", help="the gateway's base URL")
    ] = DEFAULT_URL,
    token: Annotated[
        str | None,
        typer.Option(envvar="SMMP_GATEWAY_TOKEN", help="bearer token, where the gateway asks one"),
    ] = None,
) -> None:
    ctx.obj = Gateway(url, token)


# the stack on this machine
app.command("up")(stack.up)
app.command("router")(stack.router)
app.command("demo")(stack.demo)
app.command("bench")(stack.bench)
app.command("plot")(plot.plot)
# the REST API
app.command("goal")(api.goal)
app.command("state")(api.state)
app.command("health")(api.health)
app.command("watch")(api.watch)
app.add_typer(api.intervene, name="intervene")
# scene files
app.add_typer(scene.scene, name="scene")
