"""A goal is grounded once: replans rewrite the grounded task's initial state, give the plans
a fresh translation gives, and translate afresh where the grounding does not cover the state."""

from __future__ import annotations

import numpy as np
import pytest

from benchmarks.task import _rearrangement
from services.core.scene import load_scene
from services.task_planner.domain import VkcDomain
from services.task_planner.fast_downward import OPTIMAL, SATISFICING, FastDownward
from services.task_planner.grounding import GroundedTask, problem_key

GOAL = ["(on tea_can tea_table)", "(closed cabinet)"]
STATES = [  # what people leave behind in the Fig. 6 story, and a few more
    ["(closed cabinet)", "(handempty)", "(inside tea_can cabinet)"],
    ["(open cabinet)", "(handempty)", "(inside tea_can cabinet)"],
    ["(open cabinet)", "(holding tea_can)"],
    ["(closed cabinet)", "(handempty)", "(on tea_can desk)"],
    ["(open cabinet)", "(holding cabinet)", "(on tea_can desk)"],
    ["(open cabinet)", "(handempty)", "(on tea_can tea_table)"],
    ["(closed cabinet)", "(handempty)", "(on tea_can tea_table)"],
]


@pytest.fixture(scope="module")
def domain():
    return VkcDomain(load_scene("household"))


def _names(result):
    return [" ".join([n, *a]) for n, a in result.actions]


def test_replans_reuse_the_goals_grounding_and_plan_as_a_fresh_translation(domain):
    kept = FastDownward(domain.path)
    for k, state in enumerate(STATES):
        replan = kept.plan(domain.problem(state, GOAL, name=f"goal_{k}"))
        fresh = FastDownward(domain.path).plan(domain.problem(state, GOAL))
        assert replan.reused_grounding == (k > 0), state
        assert not fresh.reused_grounding
        assert replan.solved and fresh.solved
        assert _names(replan) == _names(fresh), state


def test_a_state_the_grounding_pruned_is_translated_afresh(domain):
    """The can on the cabinet's roof: no action puts it there, so the grounded task has no
    atom for it."""
    planner = FastDownward(domain.path)
    planner.plan(domain.problem(STATES[0], ["(holding tea_can)"]))
    odd = planner.plan(
        domain.problem(["(handempty)", "(on tea_can cabinet)"], ["(holding tea_can)"])
    )
    assert not odd.reused_grounding
    assert _names(odd) == ["pick tea_can"]


def test_a_state_that_breaks_an_invariant_is_not_rewritten(domain, tmp_path):
    planner = FastDownward(domain.path)
    problem = domain.problem(STATES[0], GOAL)
    _, state = problem_key(problem)
    grounded = GroundedTask.parse(planner.translate(problem, tmp_path), state)
    assert grounded is not None and grounded.rewrite(state) is not None
    both = state | {"holding(tea_can)"}  # the hand empty and holding the can
    assert grounded.rewrite(both) is None
    assert grounded.rewrite(state - {"handempty()"}) is None  # the hand neither


def test_a_state_with_no_way_to_the_goal_is_not_kept_for_the_next(domain):
    """With the hand neither empty nor holding (a glitch in the facts), nothing can be picked:
    the translator proves the goal unreachable and writes a trivial task for that state. The
    next replan, from a sound state, must find the plan."""
    planner = FastDownward(domain.path)
    glitch = planner.plan(domain.problem(["(closed cabinet)", "(on tea_can desk)"], GOAL))
    assert not glitch.solved
    again = planner.plan(domain.problem(STATES[3], GOAL))
    assert not again.reused_grounding
    assert _names(again) == ["pick tea_can", "place tea_can tea_table"]
    assert planner.plan(domain.problem(STATES[3], GOAL)).reused_grounding


def test_short_tasks_get_the_shortest_plan_and_long_ones_ffs_at_once(domain):
    planner = FastDownward(domain.path)
    short = planner.plan(domain.problem(STATES[0], GOAL))
    assert short.search == OPTIMAL and len(short.actions) == 6
    long = planner.plan(_rearrangement(8, 0))
    assert long.solved and long.search == SATISFICING
    assert len(long.actions) > planner.optimal_length


@pytest.mark.parametrize("scene_name", ["kitchen", "studio"])
def test_replans_in_other_households_plan_as_a_fresh_translation(scene_name):
    """Drawers, an open shelf, boxes, two doors: random states of the scene's movables and
    doors, each replanned on the goal's kept grounding and translated afresh."""
    scene = load_scene(scene_name)
    domain = VkcDomain(scene)
    of = {
        kind: sorted(n for n, o in scene.objects.items() if getattr(o, kind) is not None)
        for kind in ("movable", "support", "container", "articulated")
    }
    goal = [f"(on {of['movable'][0]} {of['support'][-1]})", f"(closed {of['articulated'][0]})"]
    rng = np.random.default_rng(0)
    kept = FastDownward(domain.path)
    reused = 0
    for k in range(10):
        facts = [f"(open {c})" for c in of["container"] if c not in of["articulated"]]
        facts += [f"({rng.choice(['open', 'closed'])} {a})" for a in of["articulated"]]
        held = rng.choice([*of["movable"], None, None])
        facts.append(f"(holding {held})" if held else "(handempty)")
        for m in of["movable"]:
            if m != held:
                spots = [f"(on {m} {s})" for s in of["support"]]
                spots += [f"(inside {m} {c})" for c in of["container"]]
                facts.append(spots[int(rng.integers(len(spots)))])
        replan = kept.plan(domain.problem(facts, goal, name=f"goal_{k}"))
        fresh = FastDownward(domain.path).plan(domain.problem(facts, goal))
        assert replan.solved == fresh.solved, facts
        assert len(replan.actions) == len(fresh.actions), (facts, replan.actions, fresh.actions)
        reused += replan.reused_grounding
    assert reused >= 8
