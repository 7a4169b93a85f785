"""Stories: every shipped scene has one that validates against it; a broken one is refused
naming its key and file; a scene of one's own finds the story beside it."""

from __future__ import annotations

import shutil

import pytest
import yaml
from typer.testing import CliRunner

from services.cli.app import app
from services.core.robot_model import ROBOTS_DIR
from services.core.scene import load_scene
from services.core.scene_file import SceneFileError
from services.core.story_file import load_story, story_path
from services.demo import triggers

SCENES = sorted(
    p.name.removesuffix(".yaml")
    for p in (ROBOTS_DIR / "scenes").glob("*.yaml")
    if not p.name.endswith(".story.yaml")
)


@pytest.mark.parametrize("name", SCENES)
def test_every_shipped_scene_tells_a_story_of_its_own(name):
    scene = load_scene(name)
    story = load_story(scene)
    assert story.goal and story.interventions
    for trigger, step in zip(triggers(story), story.interventions, strict=True):
        assert trigger.action == step.during.action and trigger.body["kind"] == step.do.kind


HOUSEHOLD = yaml.safe_load((ROBOTS_DIR / "scenes" / "household.story.yaml").read_text())


@pytest.mark.parametrize(
    ("change", "key", "words"),
    [
        (lambda s: s.update(goal=["(on teapot tea_table)"]), "goal[0]", "unknown object 'teapot'"),
        (lambda s: s.update(goal=["(near tea_can desk)"]), "goal[0]", "unknown predicate"),
        (lambda s: s.update(goal=[]), "goal", "at least 1"),
        (lambda s: s.update(plot="x"), "plot", "Extra inputs"),
        (
            lambda s: s["interventions"][0]["do"].update(object="teapot"),
            "interventions[0].do.object",
            "unknown object 'teapot'",
        ),
        (
            lambda s: s["interventions"][1]["do"].update(value=float("nan")),
            "interventions[1].do.set_joint.value",
            "finite",
        ),
        (
            lambda s: s["interventions"][0]["during"].update(action="pick teapot"),
            "interventions[0].during.action",
            "unknown object 'teapot'",
        ),
        (
            lambda s: s["interventions"][0]["during"].update(occurrence=0),
            "interventions[0].during.occurrence",
            "greater than or equal to 1",
        ),
        (
            lambda s: s["interventions"][0]["do"].update(kind="teleport"),
            "interventions[0].do",
            "tag 'teleport'",
        ),
    ],
)
def test_a_broken_story_is_refused_naming_its_key_and_file(tmp_path, change, key, words):
    broken = yaml.safe_load(yaml.safe_dump(HOUSEHOLD))
    change(broken)
    path = tmp_path / "household.story.yaml"
    path.write_text(yaml.safe_dump(broken))
    with pytest.raises(SceneFileError) as err:
        load_story(load_scene("household"), path)
    assert str(path) in str(err.value)
    assert any(k == key and words in m for k, m in err.value.errors), err.value.errors


def test_a_scene_of_ones_own_finds_the_story_beside_it(tmp_path):
    shutil.copytree(ROBOTS_DIR / "objects", tmp_path / "objects")
    for name in ("ridgeback_ur5e.urdf", "ridgeback_ur5e_spheres.yaml"):
        shutil.copy(ROBOTS_DIR / name, tmp_path / name)
    text = (ROBOTS_DIR / "scenes" / "household.yaml").read_text()
    (tmp_path / "my_room.yaml").write_text(text.replace("name: household", "name: my_room"))
    scene = load_scene(tmp_path / "my_room.yaml")
    assert story_path(scene) == tmp_path / "my_room.story.yaml"
    with pytest.raises(SceneFileError, match="no story"):
        load_story(scene)
    shutil.copy(ROBOTS_DIR / "scenes" / "household.story.yaml", tmp_path / "my_room.story.yaml")
    assert load_story(scene).goal == HOUSEHOLD["goal"]


def test_smmp_demo_refuses_a_scene_without_a_story_before_starting_anything(tmp_path):
    text = (ROBOTS_DIR / "scenes" / "household.yaml").read_text()
    scene = tmp_path / "bare.yaml"
    scene.write_text(
        text.replace("name: household", "name: bare").replace(
            "urdf: objects/", f"urdf: {ROBOTS_DIR}/objects/"
        )
    )
    result = CliRunner().invoke(
        app, ["demo", "--scene", str(scene), "--output", str(tmp_path / "out")]
    )
    assert result.exit_code == 1 and "no story" in result.output
    assert not (tmp_path / "out").exists()
