"""Scene files as a user writes them: every mistake named by its key and file, a scene from
any folder with its own URDFs, and what the format says honoured (shelf footprints)."""

from __future__ import annotations

import copy
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from services.cli.app import app
from services.core.robot_model import ROBOTS_DIR
from services.core.scene import SceneError, load_scene
from services.motion_planner.placements import placement_candidates

HOUSEHOLD = yaml.safe_load((ROBOTS_DIR / "scenes" / "household.yaml").read_text())


def _write(tmp_path: Path, spec: dict, name: str = "room.yaml") -> Path:
    path = tmp_path / name
    path.write_text(yaml.safe_dump(spec))
    return path


def _broken(change) -> dict:
    spec = copy.deepcopy(HOUSEHOLD)
    change(spec)
    return spec


BROKEN = {
    "objects[2].supprt": lambda s: s["objects"][2].update(supprt=s["objects"][2].pop("support")),
    "bounds.min": lambda s: s["bounds"].update(min=[0.0, 1.0, 2.0]),
    "objects[2].support.height": lambda s: s["objects"][2]["support"].update(height=-0.45),
    "objects[3].movable.radius": lambda s: s["objects"][3]["movable"].update(radius=float("nan")),
    "robot.arm": lambda s: s["robot"].update(arm=[0.0] * 5),
    "robot": lambda s: s.pop("robot"),
    "objects[0].articulated": lambda s: s["objects"][0]["articulated"].update(open_above=3.0),
    "objects[0].container": lambda s: s["objects"][0]["container"]["surfaces"][0].update(
        height=2.0
    ),
    "objects[1].name": lambda s: s["objects"][1].update(name="Tea Table"),
    "objects[0].container.surfaces[0]": lambda s: s["objects"][0]["container"]["surfaces"][
        0
    ].update(min=[0.2, 0.0], max=[-0.2, 0.3]),
    "walls[0].length": lambda s: s["walls"][0].update(length=0),
    "objects[0].container.opening": lambda s: s["objects"][0]["container"].update(opening="up"),
}


@pytest.mark.parametrize("key", BROKEN)
def test_a_broken_scene_file_is_refused_naming_its_key_and_file(tmp_path, key):
    path = _write(tmp_path, _broken(BROKEN[key]))
    with pytest.raises(SceneError) as err:
        load_scene(path)
    message = str(err.value)
    assert str(path) in message and key in message, message
    # the command line says the same, and fails
    result = CliRunner().invoke(app, ["scene", "check", str(path)])
    assert result.exit_code == 1 and key in result.output.replace("\n", "")


def test_names_in_the_urdf_are_checked_against_it(tmp_path):
    def joint(s):
        s["objects"][0]["articulated"]["joint"] = "hinge"

    def handle(s):
        s["objects"][0]["articulated"]["handle"] = "knob"

    def urdf(s):
        s["objects"][1]["urdf"] = "objects/nothing_here.urdf"

    for change, key in (
        (joint, "cabinet.articulated.joint"),
        (handle, "cabinet.articulated.handle"),
        (urdf, "tea_table.urdf"),
    ):
        with pytest.raises(SceneError, match=key.replace(".", r"\.")):
            load_scene(_write(tmp_path, _broken(change)))


def test_twice_the_same_object_name_is_refused(tmp_path):
    path = _write(tmp_path, _broken(lambda s: s["objects"].append(copy.deepcopy(s["objects"][1]))))
    with pytest.raises(SceneError, match=r"used twice.*tea_table"):
        load_scene(path)


def test_a_scene_in_any_folder_uses_its_own_urdfs(tmp_path):
    folder = tmp_path / "my" / "flat"
    (folder / "furniture").mkdir(parents=True)
    shutil.copy(ROBOTS_DIR / "objects" / "tea_table.urdf", folder / "furniture" / "low_table.urdf")
    spec = copy.deepcopy(HOUSEHOLD)
    spec["name"] = "my_flat"
    spec["objects"][1]["name"] = "low_table"
    spec["objects"][1]["urdf"] = "furniture/low_table.urdf"  # beside the scene file
    path = _write(folder, spec, "flat.yaml")
    scene = load_scene(path)
    assert scene.name == "my_flat"
    assert scene.objects["low_table"].urdf == (folder / "furniture" / "low_table.urdf").resolve()
    assert scene.objects["cabinet"].urdf == (ROBOTS_DIR / "objects" / "cabinet.urdf").resolve()
    result = CliRunner().invoke(app, ["scene", "check", str(path)])
    assert result.exit_code == 0 and "low_table" in result.output


def test_a_shelfs_footprint_bounds_the_placements_on_it(tmp_path):
    def narrow(s):
        s["objects"][0]["container"]["surfaces"][0].update(min=[-0.2, 0.1], max=[0.2, 0.37])

    scene = load_scene(_write(tmp_path, _broken(narrow)))
    cabinet = scene.objects["cabinet"]
    shelf = cabinet.container.surfaces[0]
    np.testing.assert_array_equal(shelf.min, [-0.2, 0.1])
    spots = placement_candidates(cabinet, cabinet.pose, {}, 0.06, 0.04, np.zeros(3), [], limit=100)
    on_shelf = [cabinet.pose.actInv(p.translation) for p in spots]
    on_shelf = [p for p in on_shelf if p[2] > shelf.height]
    assert on_shelf and all(p[1] >= 0.1 for p in on_shelf)
