"""The data the services read: robot and object URDFs, scenes (``robots/``) and PDDL (``pddl/``).

In a built wheel these travel as the package data ``services.assets.robots`` and
``services.assets.pddl`` (``pyproject.toml`` maps the repository's top-level ``robots/`` and
``pddl/`` there). In a source checkout, editable or not, the same names resolve to the
checkout's folders: this package's search path is extended to the checkout root, so the
layout of the repository stays as the product's card names it and no file is copied.
"""

from __future__ import annotations

from importlib.resources import as_file, files
from pathlib import Path

__all__ = ["AssetError", "asset_dir", "pddl_dir", "robots_dir"]

_checkout = Path(__file__).resolve().parents[2]
if (_checkout / "pyproject.toml").is_file() and (_checkout / "robots" / "__init__.py").is_file():
    __path__.append(str(_checkout))


class AssetError(FileNotFoundError):
    """The package's data is not on the file system (a zipped install): URDFs need real paths."""


def asset_dir(name: str) -> Path:
    """The folder of the asset package ``services.assets.<name>`` as a real directory."""
    resource = files(f"{__name__}.{name}")
    with as_file(resource) as path:
        folder = Path(path)
    if not folder.is_dir():
        raise AssetError(f"services.assets.{name} is not a directory on disk: {resource}")
    return folder


def robots_dir() -> Path:
    """URDFs, collision spheres and scene files (``robots/`` of the repository)."""
    return asset_dir("robots")


def pddl_dir() -> Path:
    """The VKC domain and problem templates (``pddl/`` of the repository)."""
    return asset_dir("pddl")
