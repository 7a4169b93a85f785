"""The whole system as processes over loopback Zenoh, driven through the REST API as a user
would: the Fig. 6 story, a pedestrian mid-action, and services killed mid-action."""

from __future__ import annotations

import signal
import threading
import time
from collections.abc import Iterator

import numpy as np
import pytest

from schemas import Event, StateView
from services.core.scene import load_scene
from services.core.story_file import load_story
from services.demo import triggers
from services.demo.story import Story, Trigger
from services.launcher import Launcher
from services.sim.node import CHECKPOINT_PERIOD
from tests.harness.stack import running_stack

pytestmark = [pytest.mark.service, pytest.mark.slow]


@pytest.fixture
def stack(tmp_path) -> Iterator[tuple[Launcher, Story]]:
    with running_stack(tmp_path) as (launcher, url):
        story = Story(url, printer=lambda _s: None)
        try:
            yield launcher, story
        finally:
            story.close()


def test_figure_6_story_through_the_rest_api(stack):
    _, story = stack
    told = load_story(load_scene("household"))  # Fig. 6, from robots/scenes/household.story.yaml
    story.triggers = triggers(told)
    goal = story.wait(story.submit(told.goal).id, timeout=1500)
    assert goal.status == "succeeded", goal.reason
    assert set(told.goal) <= set(story.state().facts)
    assert [i["status"] for i in story.interventions] == [200, 200]
    reasons = [p.reason for p in goal.plans]
    assert len(goal.plans) >= 3
    assert any("+(on tea_can desk)" in r for r in reasons), reasons
    assert any("+(open cabinet)" in r for r in reasons), reasons
    assert not story.collisions(), story.collisions()


# the longest story of make test (130-220 s on this machine, 2026-12-20): with the kitchen's,
# left to make test-full, which .ci/run runs
@pytest.mark.full
def test_the_studio_story_through_the_rest_api(tmp_path):
    """Another household, its story from its own file: an L-shaped room with a partition,
    the cabinet facing north, the tea table round the corner of the L; two interventions."""
    scene = load_scene("studio")
    told = load_story(scene)
    with running_stack(tmp_path, scene="studio") as (_, url):
        story = Story(url, printer=lambda _s: None)
        try:
            story.triggers = triggers(told)
            goal = story.wait(story.submit(told.goal).id, timeout=1500)
            assert goal.status == "succeeded", goal.reason
            assert set(told.goal) <= set(story.state().facts)
            assert [i["status"] for i in story.interventions] == [200] * len(told.interventions)
            assert len(goal.plans) >= 3  # each intervention changed the world: a new plan
            assert not story.collisions(), story.collisions()
        finally:
            story.close()


@pytest.mark.full
def test_the_kitchen_story_through_the_rest_api(tmp_path):
    """The kitchen: a drawer pulled out, the box from the desk put in it and the drawer pushed
    shut with the box riding in it, the coffee can from the open shelf to the tea table; a
    person moves the can to the counter meanwhile, another walks down the room."""
    scene = load_scene("kitchen")
    told = load_story(scene)
    with running_stack(tmp_path, scene="kitchen") as (_, url):
        story = Story(url, printer=lambda _s: None)
        try:
            story.triggers = triggers(told)
            goal = story.wait(story.submit(told.goal).id, timeout=1500)
            assert goal.status == "succeeded", goal.reason
            facts = set(story.state().facts)
            assert set(told.goal) <= facts
            assert [i["status"] for i in story.interventions] == [200] * len(told.interventions)
            assert len(goal.plans) >= 2  # the can moved to the counter: a new plan
            assert not story.collisions(), story.collisions()
        finally:
            story.close()


@pytest.mark.full  # Fig. 6's scene again (55 s): make test keeps the studio's other household
def test_the_story_with_the_supports_roles_swapped(stack):
    """Fig. 6 the other way round: the can goes to the desk, and the human puts it in the
    middle of the tea table while the robot closes the cabinet, so the robot picks it from a
    support's centre (every candidate of that pick used to end in the table top)."""
    _, story = stack
    goal_facts = ["(on tea_can desk)", "(closed cabinet)"]
    table = load_scene("household").object("tea_table")
    middle = table.pose.act(np.array([0.0, 0.0, table.support.height + 0.06])).tolist()
    story.triggers = [
        Trigger(
            "place cabinet closed_pose",
            1,
            {"kind": "move_object", "object": "tea_can", "position": middle},
        )
    ]
    goal = story.wait(story.submit(goal_facts).id, timeout=1500)
    assert goal.status == "succeeded", goal.reason
    assert set(goal_facts) <= set(story.state().facts)
    assert [i["status"] for i in story.interventions] == [200]
    reasons = [p.reason for p in goal.plans]
    assert any("+(on tea_can tea_table)" in r for r in reasons), reasons
    assert not story.collisions(), story.collisions()


def test_a_pedestrian_added_mid_action_is_avoided(stack):
    _, story = stack
    story.triggers = [
        Trigger(
            "pick cabinet",
            1,
            {
                "kind": "add_pedestrian",
                "id": "walker",
                "position": [2.6, 2.2],
                "velocity": [0.0, -0.45],
            },
        )
    ]
    goal = story.wait(story.submit(["(open cabinet)"]).id, timeout=900)
    assert goal.status == "succeeded", goal.reason
    assert story.interventions and story.interventions[0]["status"] == 200
    hits = [e for e in story.collisions() if "pedestrian" in e.message]
    assert not hits, hits


def test_killing_the_mpc_and_the_motion_planner_mid_action_is_survived(stack):
    launcher, story = stack
    killed: list[str] = []

    def killer() -> None:
        # the MPC while the robot drives to the handle; the planner as the next plan starts
        while not story.runs.get("pick cabinet"):
            time.sleep(0.1)
        time.sleep(3.0)
        launcher.kill("mpc", signal.SIGKILL)
        killed.append("mpc")
        while not story.runs.get("place cabinet open_pose"):
            time.sleep(0.05)
        launcher.kill("motion_planner", signal.SIGKILL)
        killed.append("motion_planner")

    threading.Thread(target=killer, daemon=True).start()
    goal = story.wait(story.submit(["(open cabinet)"]).id, timeout=1200)
    assert killed == ["mpc", "motion_planner"]
    assert goal.status == "succeeded", goal.reason
    assert launcher.children["mpc"].restarts >= 1
    assert launcher.children["motion_planner"].restarts >= 1


def test_the_world_survives_a_killed_simulator_and_the_goal_succeeds(stack):
    launcher, story = stack
    seen: dict = {}

    def door(state: StateView) -> float:
        cabinet = next(o for o in state.objects if o.name == "cabinet")
        return float(cabinet.joints["door_joint"])

    def killer() -> None:
        while not story.runs.get("place cabinet open_pose"):
            time.sleep(0.05)
        # the door turning in the gripper, well past the check below, and a checkpoint since
        while door(state := story.state()) < 0.15:
            time.sleep(0.05)
        checkpointed = (state.stamp or 0.0) + 2 * CHECKPOINT_PERIOD
        while (story.state().stamp or 0.0) < checkpointed:
            time.sleep(0.05)
        seen["before"] = story.state()
        launcher.kill("sim", signal.SIGKILL)

    threading.Thread(target=killer, daemon=True).start()
    goal = story.wait(story.submit(["(open cabinet)"]).id, timeout=1200)
    assert "before" in seen, "the simulator was never killed"
    assert goal.status == "succeeded", goal.reason
    assert launcher.children["sim"].restarts >= 1
    resumed = [e for e in story.events if isinstance(e, Event) and "resumed the world" in e.message]
    assert resumed, "the restarted simulator started from the scene file"
    at = resumed[0].data
    before = seen["before"].robot.base
    start = load_scene("household").robot.base
    # where it was (within a checkpoint period of motion), not back at the scene's start
    period_of_motion = CHECKPOINT_PERIOD * 0.5 * np.sqrt(2) + 0.1  # place speed limit, slack
    assert np.hypot(at["base"][0] - before[0], at["base"][1] - before[1]) < period_of_motion
    assert np.hypot(at["base"][0] - start[0], at["base"][1] - start[1]) > 1.0
    assert at["holding"] == "cabinet/handle" and at["epoch"] == 1
    assert at["joints"]["cabinet"]["door_joint"] > 0.05  # the door stayed open
