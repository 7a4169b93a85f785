"""The task planner as a process: goals refused by name, kept on disk across a restart."""

from __future__ import annotations

import contextlib
import os
import signal
import subprocess
from collections.abc import Iterator
from pathlib import Path

import pytest

from schemas import GoalQuery, GoalRequest, GoalState, GoalStatus
from services import topics
from services.bus import RemoteError
from services.core.robot_model import ROBOTS_DIR
from tests.conftest import wait_for


@pytest.mark.service
def test_refuses_unknown_names_and_keeps_goals_across_a_restart(router, client, spawn, tmp_path):
    env_dir = ["--data-dir", str(tmp_path)]
    proc = spawn("services.task_planner", *env_dir)
    wait_for(lambda: client.alive("task_planner"), 60, "the task planner")
    submit = topics.GOAL_SUBMIT
    refused = client.query(submit, GoalRequest(facts=["(on teapot desk)"]))
    assert not refused.accepted and "unknown object 'teapot'" in refused.reason
    refused = client.query(submit, GoalRequest(facts=["(floating tea_can)"]))
    assert not refused.accepted and "unknown predicate 'floating'" in refused.reason
    accepted = client.query(
        submit,
        GoalRequest(facts=["(on tea_can tea_table)", "(closed cabinet)"], id="fig6"),
    )
    assert accepted.accepted and accepted.status is GoalState.queued
    # no validator runs, so the goal waits for facts; the planner process dies
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(10)
    wait_for(lambda: not client.alive("task_planner"), 20, "the token to vanish")
    spawn("services.task_planner", *env_dir)
    wait_for(lambda: client.alive("task_planner"), 60, "the restarted planner")
    status = client.query(topics.GOAL_QUERY, GoalQuery(id="fig6"))
    assert status.facts == ["(on tea_can tea_table)", "(closed cabinet)"]
    assert status.status in (GoalState.queued, GoalState.planning)
    with pytest.raises(RemoteError, match="unknown goal 'nope'"):
        client.query(topics.GOAL_QUERY, GoalQuery(id="nope"))


@pytest.mark.service
def test_a_scene_given_by_path_keys_the_goal_store_by_the_scenes_name(client, spawn, tmp_path):
    scene_file = tmp_path / "rooms" / "my_room.yaml"
    scene_file.parent.mkdir()
    scene_file.write_text((ROBOTS_DIR / "scenes" / "household.yaml").read_text())
    data = tmp_path / "data"
    proc = spawn("services.task_planner", "--scene", str(scene_file), "--data-dir", str(data))
    # it used to call mkdir on the scene file's own path, and crash in a loop
    wait_for(lambda: client.alive("task_planner"), 60, "the task planner")
    accepted = client.query(
        topics.GOAL_SUBMIT,
        GoalRequest(facts=["(closed cabinet)"], id="g"),
    )
    assert accepted.accepted and proc.poll() is None
    wait_for(lambda: (data / "goals" / "household" / "g.json").exists(), 10, "the goal file")


@pytest.fixture
def tiny_disk(tmp_path) -> Iterator[Path]:
    """A 512 KiB tmpfs (root only): a disk that can be filled."""
    mount = tmp_path / "disk"
    mount.mkdir()
    done = subprocess.run(
        ["mount", "-t", "tmpfs", "-o", "size=512k", "tmpfs", str(mount)],
        capture_output=True,
        text=True,
    )
    if done.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here (needs root): {done.stderr.strip()}")
    yield mount
    subprocess.run(["umount", "-l", str(mount)], check=False)


def _fill(disk: Path) -> None:
    with (disk / "filler").open("wb", buffering=0) as f, contextlib.suppress(OSError):
        while True:
            f.write(bytes(65536))


@pytest.mark.service
def test_a_full_disk_is_a_clear_error_and_a_failed_goal_never_a_dead_thread(
    client, spawn, tiny_disk
):
    proc = spawn("services.task_planner", "--data-dir", str(tiny_disk))
    wait_for(lambda: client.alive("task_planner"), 60, "the task planner")
    submit, get = topics.GOAL_SUBMIT, topics.GOAL_QUERY
    assert client.query(submit, GoalRequest(facts=["(open cabinet)"], id="a")).accepted
    # the executive's first save of goal a replaces its file: filled while that save runs,
    # the disk would get the old file's page back and goal b would fit in it
    saved = tiny_disk / "goals" / "household" / "a.json"
    taken = lambda: saved.exists() and '"planning"' in saved.read_text()  # noqa: E731
    wait_for(taken, 30, "the executive to save goal a")
    _fill(tiny_disk)
    with pytest.raises(RemoteError, match="No space left"):
        client.query(submit, GoalRequest(facts=["(open cabinet)"], id="b"))
    with pytest.raises(RemoteError, match="unknown goal 'b'"):  # no ghost
        client.query(get, GoalQuery(id="b"))

    def failed() -> GoalStatus | None:
        goal = client.query(get, GoalQuery(id="a"))
        return goal if goal.status is GoalState.failed else None

    # with no validator, the executive retries goal a after its facts time out (5 x 10 s);
    # that save fails: the goal fails, with the reason
    assert "No space left" in wait_for(failed, 120, "goal a to fail").reason
    (tiny_disk / "filler").unlink()
    assert client.query(submit, GoalRequest(facts=["(open cabinet)"], id="c")).accepted
    started = lambda: client.query(get, GoalQuery(id="c")).status is GoalState.planning  # noqa: E731
    wait_for(started, 30, "the executive to take goal c: its thread lives")
    assert proc.poll() is None
