"""``smmp scene check FILE``: load a scene file as every service would, or say what is wrong;
``smmp scene generate SEED FILE``: write a generated household and its story."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from rich.console import Console
from rich.table import Table

__all__ = ["scene"]

scene = typer.Typer(
    help="Scene files: check one before the stack runs it, or generate one.", no_args_is_help=True
)


@scene.command("check")
def check(
    file: Annotated[Path, typer.Argument(help="a scene YAML file, or a scene's name")],
) -> None:
    """Load FILE (its URDFs, joints, links and affordances); exit 1 with the reason if it fails."""
    from services.core.scene import SceneError, load_scene

    console = Console()
    try:
        loaded = load_scene(file)
    except SceneError as err:
        errors = Console(stderr=True, soft_wrap=True)
        errors.print(f"[red]invalid scene[/red] {err}", highlight=False)
        raise typer.Exit(1) from None
    table = Table(title=f"scene {loaded.name!r} ({loaded.path})")
    for column in ("object", "urdf", "affords"):
        table.add_column(column)
    for name, obj in loaded.objects.items():
        table.add_row(name, obj.urdf.name, ", ".join(obj.affordances) or "-")
    console.print(table)
    lo, hi = loaded.bounds_min, loaded.bounds_max
    console.print(
        f"room [{lo[0]:.2f}, {hi[0]:.2f}] x [{lo[1]:.2f}, {hi[1]:.2f}] m, "
        f"{len(loaded.walls)} walls: ok"
    )


@scene.command("generate")
def generate(
    seed: Annotated[int, typer.Argument(help="the household's seed")],
    file: Annotated[Path, typer.Argument(help="the scene file to write (NAME.yaml)")],
) -> None:
    """Write the generated household of SEED to FILE, and its rearrangement goal beside it as
    a story (NAME.story.yaml) that ``smmp demo --scene FILE`` runs."""
    import yaml

    from services.core.household_generator import generate_household

    household = generate_household(seed)
    household.write(file)
    story = file.with_name(file.stem + ".story.yaml")
    story.write_text(yaml.safe_dump({"goal": household.goal, "interventions": []}))
    Console().print(f"{file}: {household.scene.name}; goal {' '.join(household.goal)} ({story})")
