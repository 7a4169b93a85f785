"""The task planner as a process: goals refused by name, kept on disk across a restart."""

from __future__ import annotations

import os
import signal

import pytest

from schemas import GoalAccepted, GoalQuery, GoalRequest, GoalState, GoalStatus
from services.bus import RemoteError
from services.core.robot_model import ROBOTS_DIR
from tests.conftest import wait_for


@pytest.mark.service
def test_refuses_unknown_names_and_keeps_goals_across_a_restart(router, client, spawn, tmp_path):
    env_dir = ["--data-dir", str(tmp_path)]
    proc = spawn("services.task_planner", *env_dir)
    wait_for(lambda: client.alive("smmp/health/task_planner"), 60, "the task planner")
    submit = "smmp/robot/task_planner/goals/submit"
    refused = client.query(submit, GoalRequest(facts=["(on teapot desk)"]), GoalAccepted)
    assert not refused.accepted and "unknown object 'teapot'" in refused.reason
    refused = client.query(submit, GoalRequest(facts=["(floating tea_can)"]), GoalAccepted)
    assert not refused.accepted and "unknown predicate 'floating'" in refused.reason
    accepted = client.query(
        submit,
        GoalRequest(facts=["(on tea_can tea_table)", "(closed cabinet)"], id="fig6"),
        GoalAccepted,
    )
    assert accepted.accepted and accepted.status is GoalState.queued
    # no validator runs, so the goal waits for facts; the planner process dies
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(10)
    wait_for(lambda: not client.alive("smmp/health/task_planner"), 20, "the token to vanish")
    spawn("services.task_planner", *env_dir)
    wait_for(lambda: client.alive("smmp/health/task_planner"), 60, "the restarted planner")
    status = client.query("smmp/robot/task_planner/goals/get", GoalQuery(id="fig6"), GoalStatus)
    assert status.facts == ["(on tea_can tea_table)", "(closed cabinet)"]
    assert status.status in (GoalState.queued, GoalState.planning)
    with pytest.raises(RemoteError, match="unknown goal 'nope'"):
        client.query("smmp/robot/task_planner/goals/get", GoalQuery(id="nope"), GoalStatus)


@pytest.mark.service
def test_a_scene_given_by_path_keys_the_goal_store_by_the_scenes_name(client, spawn, tmp_path):
    scene_file = tmp_path / "rooms" / "my_room.yaml"
    scene_file.parent.mkdir()
    scene_file.write_text((ROBOTS_DIR / "scenes" / "household.yaml").read_text())
    data = tmp_path / "data"
    proc = spawn("services.task_planner", "--scene", str(scene_file), "--data-dir", str(data))
    # it used to call mkdir on the scene file's own path, and crash in a loop
    wait_for(lambda: client.alive("smmp/health/task_planner"), 60, "the task planner")
    accepted = client.query(
        "smmp/robot/task_planner/goals/submit",
        GoalRequest(facts=["(closed cabinet)"], id="g"),
        GoalAccepted,
    )
    assert accepted.accepted and proc.poll() is None
    wait_for(lambda: (data / "goals" / "household" / "g.json").exists(), 10, "the goal file")
