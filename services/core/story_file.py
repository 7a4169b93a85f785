"""A scene's story: the goal a user gives, and what people do while the robot works at it.

``robots/scenes/<scene>.story.yaml`` beside its scene file (or any file given by path)::

    goal: ["(on tea_can tea_table)", "(closed cabinet)"]
    interventions:
      - during: {action: "place cabinet closed_pose", occurrence: 1}
        do: {kind: move_object, object: tea_can, position: [1.8, 2.2, 0.8]}

Each intervention is done while the ``occurrence``-th run of ``action`` goes on (once the
robot is seen moving in it, or ``delay`` s after it began); ``do`` is the body of
``POST /v1/interventions``, validated by the same schema. The goal's facts and every object
named are checked against the scene, and every error names its key and the file, as the
scene file's do. ``make demo SCENE=<name>`` tells the story of its scene; no goal and no
coordinate of a scene lives in code.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from schemas.interventions import Intervention
from services.core.goals import GoalError, check_goal
from services.core.scene import Scene
from services.core.scene_file import SceneFileError, errors_by_key

__all__ = ["During", "Story", "StoryStep", "load_story", "story_path"]

ActionName = Annotated[str, Field(min_length=1, max_length=200, examples=["pick tea_can"])]


class _Entry(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class During(_Entry):
    """While the ``occurrence``-th run of ``action`` (as the plan names it) goes on."""

    action: ActionName
    occurrence: int = Field(default=1, ge=1, le=100)
    delay: float = Field(
        default=2.0, ge=0, le=600, allow_inf_nan=False, description="s after the action began"
    )


class StoryStep(_Entry):
    during: During
    do: Intervention


class Story(_Entry):
    goal: list[str] = Field(min_length=1, max_length=64)
    interventions: list[StoryStep] = Field(default_factory=list, max_length=64)


def story_path(scene: Scene) -> Path:
    """Where a scene's story lives: ``<scene file without .yaml>.story.yaml``."""
    return scene.path.with_name(scene.path.stem + ".story.yaml")


def load_story(scene: Scene, path: Path | None = None) -> Story:
    """The story of ``scene`` (from ``path``, else beside its scene file), validated against
    the scene; raises :class:`SceneFileError` with every error by its key."""
    path = Path(path) if path is not None else story_path(scene)
    if not path.is_file():
        raise SceneFileError(path, [("(file)", f"no story for the scene {scene.name!r} here")])
    try:
        raw = yaml.safe_load(path.read_text())
    except yaml.YAMLError as err:
        raise SceneFileError(path, [("(file)", f"not YAML: {err}")]) from None
    try:
        story = Story.model_validate(raw if raw is not None else {})
    except ValidationError as err:
        raise SceneFileError(path, errors_by_key(err)) from None
    errors = []
    try:
        check_goal(scene, story.goal)
    except GoalError as err:
        errors.append((f"goal[{story.goal.index(err.fact)}]", err.reason))
    for k, step in enumerate(story.interventions):
        name = getattr(step.do, "object", None)
        if name is not None and name not in scene.objects:
            errors.append((f"interventions[{k}].do.object", f"unknown object {name!r}"))
        for i, arg in enumerate(step.during.action.split()[1:]):
            if arg not in scene.objects and not arg.endswith("_pose"):
                errors.append(
                    (f"interventions[{k}].during.action", f"word {i + 1}: unknown object {arg!r}")
                )
    if errors:
        raise SceneFileError(path, errors)
    return story
