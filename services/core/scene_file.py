"""The scene file's format, as pydantic models: what a user writes to describe a household.

Every model refuses unknown keys (a misspelt key is an error, not a silently ignored one) and
checks shapes and ranges, so that an error names its key (``objects[2].support.height``) and
the file. :func:`read_scene_file` turns YAML into a :class:`SceneFile`; ``services.core.scene``
builds the models and shapes from it, and ``smmp scene check FILE`` runs both.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

__all__ = [
    "ArticulatedEntry",
    "ContainerEntry",
    "MovableEntry",
    "ObjectEntry",
    "RobotEntry",
    "SceneFile",
    "SceneFileError",
    "SupportEntry",
    "SurfaceEntry",
    "WallEntry",
    "errors_by_key",
    "read_scene_file",
]

Finite = Annotated[float, Field(allow_inf_nan=False)]
Length = Annotated[float, Field(gt=0, allow_inf_nan=False)]  # m
Vec2 = Annotated[list[Finite], Field(min_length=2, max_length=2)]
Vec3 = Annotated[list[Finite], Field(min_length=3, max_length=3)]
Name = Annotated[str, Field(pattern=r"^[a-z][a-z0-9_]*$", max_length=64)]


class _Entry(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


def _below(lo: list[float] | None, hi: list[float] | None) -> None:
    """Refuse an extent whose ``lo`` is not below its ``hi`` on every axis."""
    if lo is not None and hi is not None and not all(a < b for a, b in zip(lo, hi, strict=True)):
        raise ValueError(f"min {lo} must be below max {hi} on every axis")


class SceneFileError(ValueError):
    """A scene file that does not validate: ``errors`` lists each as ``(key, message)``."""

    def __init__(self, path: Path, errors: list[tuple[str, str]]) -> None:
        lines = "\n".join(f"  {key}: {message}" for key, message in errors)
        super().__init__(f"{path}: {len(errors)} error(s)\n{lines}")
        self.path, self.errors = path, errors


class RobotEntry(_Entry):
    """The robot: its URDF and collision spheres (paths as for objects) and its start."""

    urdf: str = "ridgeback_ur5e.urdf"
    spheres: str = "ridgeback_ur5e_spheres.yaml"
    base: Vec3 = Field(description="x, y (m), theta (rad) at the start")
    arm: Annotated[list[Finite], Field(min_length=6, max_length=6)] = Field(
        description="the arm's six joints at the start (rad)"
    )


class BoundsEntry(_Entry):
    """The room's extent in x and y (m)."""

    min: Vec2
    max: Vec2

    @model_validator(mode="after")
    def _ordered(self) -> BoundsEntry:
        _below(self.min, self.max)
        return self


class PoseEntry(_Entry):
    """A pose: position (m) and roll, pitch, yaw (rad)."""

    xyz: Vec3 = Field(default_factory=lambda: [0.0, 0.0, 0.0])
    rpy: Vec3 = Field(default_factory=lambda: [0.0, 0.0, 0.0])


class ArticulatedEntry(_Entry):
    """An articulated object: its joint (revolute: a door, prismatic: a drawer), the link the
    gripper takes, the joint values the place targets ``open`` and ``closed`` name (rad, or m
    for a drawer), and the thresholds of the facts."""

    joint: str
    handle: str
    open: Finite
    closed: Finite
    open_above: Finite
    closed_below: Finite

    @model_validator(mode="after")
    def _thresholds(self) -> ArticulatedEntry:
        lo, hi = sorted((self.open, self.closed))
        if not lo <= self.closed_below <= self.open_above <= hi:
            raise ValueError(
                "expected closed <= closed_below <= open_above <= open (or the reverse), got "
                f"closed {self.closed}, closed_below {self.closed_below}, "
                f"open_above {self.open_above}, open {self.open}"
            )
        return self


class SurfaceEntry(_Entry):
    """A shelf inside a container at ``height`` (object frame, m), over [min, max] in x, y
    (the container's footprint when left out)."""

    height: Finite
    min: Vec2 | None = None
    max: Vec2 | None = None

    @model_validator(mode="after")
    def _ordered(self) -> SurfaceEntry:
        _below(self.min, self.max)
        return self


class ContainerEntry(_Entry):
    """A container's interior volume (object frame, or ``link``'s frame, m), its shelves, and
    the side its opening faces in that frame (+z: open at the top, as a drawer). A container
    that is not also articulated has no door: it is always open (an open shelf, a bin)."""

    min: Vec3
    max: Vec3
    surfaces: list[SurfaceEntry] = Field(default_factory=list, max_length=16)
    opening: Literal["+x", "-x", "+y", "-y", "+z"] = "+x"
    link: str | None = Field(
        default=None,
        description="the link whose frame the volume is in (a drawer's box); the object's own "
        "frame when left out",
    )

    @model_validator(mode="after")
    def _inside(self) -> ContainerEntry:
        _below(self.min, self.max)
        for k, s in enumerate(self.surfaces):
            if not self.min[2] < s.height < self.max[2]:
                raise ValueError(f"surfaces[{k}].height {s.height} is outside the volume")
        return self


class SupportEntry(_Entry):
    """A support's top at ``height`` (object frame, m) over the footprint [min, max] in x, y."""

    height: Length
    min: Vec2
    max: Vec2

    @model_validator(mode="after")
    def _ordered(self) -> SupportEntry:
        _below(self.min, self.max)
        return self


class MovableEntry(_Entry):
    """A movable object standing upright: a cylinder (``radius`` and ``half_height``, m) or a
    box (``box``: its full sizes along the object's x, y, z, m)."""

    half_height: Length | None = None
    radius: Length | None = None
    box: Annotated[list[Length], Field(min_length=3, max_length=3)] | None = None

    @model_validator(mode="after")
    def _one_shape(self) -> MovableEntry:
        if self.box is not None:
            if self.radius is not None or self.half_height is not None:
                raise ValueError("a box gives its sizes only (no radius, no half_height)")
        elif self.radius is None or self.half_height is None:
            raise ValueError("a movable is a cylinder (radius and half_height) or a box (box)")
        return self


class ObjectEntry(_Entry):
    """One object: its PDDL name, URDF, pose, initial joints, and what it affords."""

    name: Name
    urdf: str
    pose: PoseEntry = Field(default_factory=PoseEntry)
    joints: dict[str, Finite] = Field(default_factory=dict, max_length=16)
    articulated: ArticulatedEntry | None = None
    container: ContainerEntry | None = None
    support: SupportEntry | None = None
    movable: MovableEntry | None = None

    @model_validator(mode="after")
    def _affordances(self) -> ObjectEntry:
        if self.movable is not None and any(
            a is not None for a in (self.articulated, self.container, self.support)
        ):
            raise ValueError(
                "a movable object cannot also be articulated, a container or a support"
            )
        return self


class WallEntry(_Entry):
    """A wall: its name, the centre of its inner face's line (m), its length (m) and yaw."""

    name: Name
    center: Vec2
    length: Length
    yaw: Finite = 0.0


class SceneFile(_Entry):
    """A household: its name, the robot, the room's bounds, the objects and the walls."""

    name: Name
    robot: RobotEntry
    bounds: BoundsEntry
    objects: list[ObjectEntry] = Field(default_factory=list, max_length=64)
    walls: list[WallEntry] = Field(default_factory=list, max_length=64)

    @model_validator(mode="after")
    def _unique(self) -> SceneFile:
        names = [o.name for o in self.objects]
        twice = sorted({n for n in names if names.count(n) > 1})
        if twice:
            raise ValueError(f"object names used twice: {twice}")
        return self


def _key(loc: tuple) -> str:
    out = ""
    for part in loc:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out or "(file)"


def errors_by_key(err: ValidationError) -> list[tuple[str, str]]:
    """(key, message) of each error of a file's validation, the key as the user wrote it."""
    return [(_key(e["loc"]), e["msg"].removeprefix("Value error, ")) for e in err.errors()]


def read_scene_file(path: Path) -> SceneFile:
    """The validated contents of the scene file at ``path``; raises :class:`SceneFileError`
    with every error by its key."""
    try:
        raw = yaml.safe_load(Path(path).read_text())
    except yaml.YAMLError as err:
        raise SceneFileError(path, [("(file)", f"not YAML: {err}")]) from None
    if not isinstance(raw, dict):
        raise SceneFileError(path, [("(file)", "a scene is a mapping: name, robot, bounds, ...")])
    try:
        return SceneFile.model_validate(raw)
    except ValidationError as err:
        raise SceneFileError(path, errors_by_key(err)) from None
