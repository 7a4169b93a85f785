"""The run's plots from a recording (``smmp plot``): what they read, what they draw, and a
clear error for a file that is not a recording."""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

from schemas import AddPedestrian, Event, VelocityCommand
from services import topics
from services.cli import app
from services.core.scene import load_scene
from services.demo.plots import read_recording, write_run_plots
from services.recorder.foxglove import nanoseconds
from services.recorder.writer import McapRecorder
from services.sim.interventions import apply_intervention
from services.sim.world import World


def _record(path, scene_name: str = "household", people: bool = True) -> None:
    """Two seconds of a world with one action and an intervention, as the recorder writes."""
    scene = load_scene(scene_name)
    world = World(scene, check_contacts=False)
    rec = McapRecorder(path)
    rec.metadata("smmp", {"scene": scene.name, "scene_file": str(scene.path), "root": "smmp"})

    def put(topic, message) -> None:
        rec.write(
            f"smmp/{topic.key}",
            message.model_dump_json().encode(),
            message.schema_id(),
            nanoseconds(getattr(message, "stamp", 0.0)),
        )

    def event(kind: str, message: str, **data) -> None:
        put(
            topics.EVENTS,
            Event(
                kind=kind, source="t", message=message, stamp=world.time, wall_time=0.0, data=data
            ),
        )

    for k in range(400):
        if k == 40:
            event("action_start", "pick tea_can", action="pick tea_can", action_id="a1")
        if k == 100 and people:
            apply_intervention(
                world,
                AddPedestrian(
                    kind="add_pedestrian", id="p1", position=[3.0, 1.5], velocity=[-0.3, 0.0]
                ),
            )
            event("intervention", "added pedestrian p1")
        if k == 300:
            event("action_end", "pick tea_can: done", action="pick tea_can", action_id="a1")
        if k == 40:
            world.set_command([0.2, 0.1, 0.05], [0.1] * 6)
        if k == 300:
            world.set_command([0.0] * 3, [0.0] * 6)
        world.step(0.005)
        if k % 10 == 0:
            put(topics.GROUND_TRUTH, world.ground_truth())
            put(
                topics.MPC_COMMAND,
                VelocityCommand(tick=k, stamp=world.time, base=[0.2, 0.1, 0.05], arm=[0.1] * 6),
            )
    rec.close()


def test_a_recording_is_read_with_its_scene_and_its_actions(tmp_path):
    _record(tmp_path / "run.mcap", "closet", people=False)
    rec = read_recording(tmp_path / "run.mcap")
    assert rec.scene.endswith("closet.yaml")  # from the file's metadata, not a default
    assert len(rec.truths) == 40 and len(rec.commands) == 40
    ((name, start, end),) = rec.spans()
    assert name == "pick tea_can" and start == pytest.approx(0.2, abs=0.006)
    assert end == pytest.approx(1.5, abs=0.006)
    written = write_run_plots(tmp_path / "run.mcap", tmp_path / "plots")
    assert [p.name for p in written] == ["room.png", "commands.png"]  # nobody came: no distances


def test_smmp_plot_draws_the_room_the_commands_and_the_distances(tmp_path):
    _record(tmp_path / "run.mcap")
    result = CliRunner().invoke(
        app, ["plot", str(tmp_path / "run.mcap"), "--output", str(tmp_path / "out")]
    )
    assert result.exit_code == 0, result.output
    names = sorted(p.name for p in (tmp_path / "out").iterdir())
    assert names == ["commands.png", "distances.png", "room.png"]
    assert all((tmp_path / "out" / n).stat().st_size > 20_000 for n in names)


def test_smmp_plot_says_what_is_wrong_with_a_file_that_is_not_a_recording(tmp_path):
    bad = tmp_path / "notes.mcap"
    bad.write_text("not an mcap")
    result = CliRunner().invoke(app, ["plot", str(bad)])
    assert result.exit_code == 1 and "cannot plot" in result.output
    result = CliRunner().invoke(app, ["plot", str(tmp_path / "missing.mcap")])
    assert result.exit_code == 1 and "no recording" in result.output
