"""Task level: the VKC domain with Fast Downward and unified-planning, goal checking, and the
executive's replanning on the Fig. 6 story (over an in-process simulated world)."""

from __future__ import annotations

import errno
import os
import threading
import time
import types

import pytest
from unified_planning.io import PDDLReader

from schemas import GoalState, GoalStatus, MoveObject, SetJoint
from services.core.scene import load_scene
from services.task_planner.domain import GoalError, VkcDomain
from services.task_planner.executive import Executive
from services.task_planner.fast_downward import FastDownward
from services.task_planner.store import GoalStore, StoreError
from tests.doubles.replay_ports import ReplayPorts

FIG6_GOAL = ["(on tea_can tea_table)", "(closed cabinet)"]
FIG6_START = ["(closed cabinet)", "(handempty)", "(inside tea_can cabinet)"]


@pytest.fixture(scope="module")
def scene():
    return load_scene("household")


@pytest.fixture(scope="module")
def domain(scene):
    return VkcDomain(scene)


@pytest.fixture(scope="module")
def fd(domain):
    return FastDownward(domain.path)


def _plan(fd, domain, facts, goal):
    result = fd.plan(domain.problem(facts, goal))
    return [" ".join([n, *a]) for n, a in result.actions] if result.solved else None


def test_domain_and_problem_parse_with_unified_planning(tmp_path, domain):
    problem = tmp_path / "p.pddl"
    problem.write_text(domain.problem(FIG6_START, FIG6_GOAL))
    parsed = PDDLReader().parse_problem(str(domain.path), str(problem))
    assert sorted(a.name for a in parsed.actions) == ["pick", "place"]
    assert {o.name for o in parsed.all_objects} >= {"tea_can", "tea_table", "desk", "cabinet"}


def test_fast_downward_plans_figure_6(fd, domain):
    assert _plan(fd, domain, FIG6_START, FIG6_GOAL) == [
        "pick cabinet",
        "place cabinet open_pose",
        "pick tea_can",
        "place tea_can tea_table",
        "pick cabinet",
        "place cabinet closed_pose",
    ]


@pytest.mark.parametrize(
    ("facts", "expected"),
    [
        (
            ["(closed cabinet)", "(handempty)", "(on tea_can desk)"],
            ["pick tea_can", "place tea_can tea_table"],
        ),
        (
            ["(open cabinet)", "(handempty)", "(on tea_can tea_table)"],
            ["pick cabinet", "place cabinet closed_pose"],
        ),
        (
            ["(open cabinet)", "(holding tea_can)"],
            ["place tea_can tea_table", "pick cabinet", "place cabinet closed_pose"],
        ),
    ],
)
def test_replans_from_changed_states(fd, domain, facts, expected):
    assert _plan(fd, domain, facts, FIG6_GOAL) == expected


def test_a_can_in_a_closed_cabinet_cannot_be_picked_and_one_thing_is_held(fd, domain):
    plan = _plan(fd, domain, FIG6_START, ["(holding tea_can)"])
    assert plan[:2] == ["pick cabinet", "place cabinet open_pose"] and plan[-1] == "pick tea_can"
    assert _plan(fd, domain, FIG6_START, ["(holding tea_can)", "(holding cabinet)"]) is None


def test_unreachable_goal_is_unsolvable(fd, domain):
    result = fd.plan(domain.problem(FIG6_START, ["(on tea_can tea_can)"]))
    assert not result.solved and "reaches" in result.reason


@pytest.mark.parametrize(
    ("fact", "named"),
    [
        ("(on teapot desk)", "unknown object 'teapot'"),
        ("(levitating tea_can)", "unknown predicate 'levitating'"),
        ("(on tea_can)", "on takes 2 argument(s), not 1"),
        ("on tea_can desk", "not a ground PDDL fact"),
    ],
)
def test_goal_naming_unknown_things_is_refused_by_name(domain, fact, named):
    with pytest.raises(GoalError) as err:
        domain.check_goal([fact])
    assert named in str(err.value)


def _goal(goal_id: str, facts: list[str]) -> GoalStatus:
    now = time.time()
    return GoalStatus(id=goal_id, facts=facts, status=GoalState.queued, created=now, updated=now)


def test_figure_6_story_with_two_interventions(scene, domain, fd):
    ports = ReplayPorts(scene)
    # while the robot closes the cabinet, the human moves the can to the desk
    ports.during(
        "place cabinet closed_pose",
        1,
        MoveObject(kind="move_object", object="tea_can", position=[1.8, 2.2, 0.8]),
    )
    # while the robot places the can (again), the human opens the cabinet
    ports.during(
        "place tea_can tea_table", 2, SetJoint(kind="set_joint", object="cabinet", value=1.57)
    )
    status = Executive(domain, fd, ports).run(_goal("fig6", FIG6_GOAL))
    assert status.status is GoalState.succeeded, status.reason
    assert len(ports.applied) == 2
    plans = [[str(a) for a in p.actions] for p in status.plans]
    assert plans[0] == [
        "pick cabinet",
        "place cabinet open_pose",
        "pick tea_can",
        "place tea_can tea_table",
        "pick cabinet",
        "place cabinet closed_pose",
    ]
    assert plans[1] == ["pick tea_can", "place tea_can tea_table"]
    assert plans[2] == ["pick cabinet", "place cabinet closed_pose"]
    assert "+(on tea_can desk)" in status.plans[1].reason
    assert "+(open cabinet)" in status.plans[2].reason
    final = set(ports.facts(0).facts)
    assert set(FIG6_GOAL) <= final
    kinds = [k for k, _, _ in ports.events]
    assert kinds.count("action_end") == 10


def test_a_goal_no_plan_reaches_fails_with_the_reason(scene, domain, fd):
    ports = ReplayPorts(scene)
    status = Executive(domain, fd, ports).run(_goal("g", ["(inside tea_table cabinet)"]))
    assert status.status is GoalState.failed
    assert "no plan reaches the goal" in status.reason


def test_an_action_that_keeps_failing_fails_the_goal(scene, domain, fd):
    ports = ReplayPorts(scene)
    ports.fail_motion.add("pick cabinet")
    status = Executive(domain, fd, ports).run(_goal("g", FIG6_GOAL))
    assert status.status is GoalState.failed
    assert "pick cabinet failed 3 times" in status.reason
    # each retry asks the motion planner for other random base placements
    seeds = [r.seed for r in ports.requests if r.action == "pick" and r.object == "cabinet"]
    assert seeds == [0, 1, 2]


def test_goals_survive_on_disk(tmp_path, caplog):
    store = GoalStore(tmp_path)
    goal = _goal("g1", FIG6_GOAL)
    goal.status = GoalState.executing
    store.save(goal)
    store.close()
    (tmp_path / "broken.json").write_text("{not json")
    (tmp_path / "renamed.json").write_text((tmp_path / "g1.json").read_text())  # id != name
    with GoalStore(tmp_path) as again:
        loaded = again.load_all()
    assert [g.id for g in loaded] == ["g1"] and loaded[0].status is GoalState.executing
    assert (tmp_path / "broken.corrupt").exists() and (tmp_path / "renamed.corrupt").exists()
    assert "broken.json" in caplog.text and "renamed.json" in caplog.text  # said, not silent


def test_a_write_that_fails_is_a_store_error_and_leaves_the_old_file(tmp_path, monkeypatch):
    with GoalStore(tmp_path) as store:
        goal = _goal("g1", FIG6_GOAL)
        store.save(goal)
        before = (tmp_path / "g1.json").read_text()

        def full(_fd: int) -> None:
            raise OSError(errno.ENOSPC, "No space left on device")

        monkeypatch.setattr(os, "fsync", full)
        goal.status = GoalState.executing
        with pytest.raises(StoreError, match="No space left") as err:
            store.save(goal)
        assert err.value.goal_id == "g1"
        assert (tmp_path / "g1.json").read_text() == before
        assert not list(tmp_path.glob("*.tmp"))


def test_a_second_store_on_the_same_directory_is_refused(tmp_path):
    with GoalStore(tmp_path), pytest.raises(StoreError, match="another task planner"):
        GoalStore(tmp_path, lock_wait=0.1)


def test_a_store_waits_for_a_lock_copy_held_by_a_forked_child(tmp_path):
    """A fork elsewhere in the program copies the lock's descriptor until the child exits or
    execs: the next store on the directory waits for it instead of refusing."""
    store = GoalStore(tmp_path)
    child = os.fork()
    if child == 0:  # holds the inherited descriptor for 0.3 s, as a child before its exec
        time.sleep(0.3)
        os._exit(0)
    store.close()
    try:
        with pytest.raises(StoreError, match="another task planner"):
            GoalStore(tmp_path, lock_wait=0.0)
        with GoalStore(tmp_path, lock_wait=2.0) as again:
            assert again.load_all() == []
    finally:
        os.waitpid(child, 0)


def test_a_resumed_goal_replans_from_the_current_state(scene, domain, fd):
    ports = ReplayPorts(scene)
    goal = _goal("resumed", ["(open cabinet)"])
    goal.status = GoalState.executing  # as it was on disk when the planner died
    status = Executive(domain, fd, ports).run(goal)
    assert status.status is GoalState.succeeded
    assert status.plans[0].reason == "resumed after a restart"


class _Bus:
    """The few calls BusPorts makes on a bus, with the subscriptions kept for the test."""

    def __init__(self) -> None:
        self.handlers: dict[str, object] = {}
        self.newest: dict[str, list] = {}

    def publisher(self, topic, **_kw):
        return None

    def subscribe(self, topic, handler) -> None:
        self.handlers[topic.key] = handler

    def latest(self, topic):
        samples = self.newest.setdefault(topic.key, [])
        return types.SimpleNamespace(take=lambda: samples.pop() if samples else None)

    def watch_liveliness(self, service, handler) -> None:
        pass


def test_the_ports_order_tracked_states_by_epoch_before_stamp():
    """After the simulator resumes from a checkpoint its clock may be a little behind; its
    states still count as newer than any from before, and a late old one is ignored."""
    from schemas import TrackedState
    from services import topics
    from services.task_planner.ports import BusPorts
    from tests.samples import ROBOT

    bus = _Bus()
    ports = BusPorts(bus, lambda *a, **k: None, lambda s: None, None, None)
    resumed: list[float] = []
    ports.on_epoch = resumed.append
    newest = bus.newest[topics.TRACKED.key]

    def deliver(state: TrackedState) -> None:  # a sample, then the node's timer
        newest.append(state)
        ports.take_newest()

    def state(epoch: int, stamp: float) -> TrackedState:
        return TrackedState(step=0, epoch=epoch, stamp=stamp, robot=ROBOT, objects=[])

    deliver(state(0, 10.0))
    got: list = []
    waiter = threading.Thread(target=lambda: got.append(ports.world(min_stamp=10.3)))
    waiter.start()
    time.sleep(0.1)
    deliver(state(1, 9.8))  # resumed from the checkpoint at 9.8 s
    waiter.join(timeout=5)
    assert got and got[0].stamp == 9.8, "the resumed world was not taken as the newer one"
    assert resumed == [9.8]
    deliver(state(0, 10.1))  # from the old simulator, delivered late
    assert ports.now() == 9.8


def test_an_open_shelf_is_always_open_and_needs_no_opening():
    """A container with no door: the validator says it is open, a goal may not ask it closed,
    and a plan puts a can into it and takes it out with no door action."""
    from pathlib import Path

    from services.core.goals import check_goal
    from services.perception.tracker import Tracker
    from services.sim.world import World
    from services.state_validator.rules import facts_of

    shelf = load_scene(Path(__file__).parent / "scenes" / "open_shelf.yaml")
    facts = facts_of(shelf, Tracker().update(World(shelf).ground_truth()))
    assert "(open shelf)" in facts and "(closed shelf)" not in facts
    with pytest.raises(GoalError, match="no door"):
        check_goal(shelf, ["(closed shelf)"])
    domain = VkcDomain(shelf)
    planner = FastDownward(domain.path)
    into = _plan(planner, domain, sorted(facts), ["(inside tea_can shelf)"])
    assert into == ["pick tea_can", "place tea_can shelf"]
    inside = ["(handempty)", "(inside tea_can shelf)", "(open shelf)"]
    assert _plan(planner, domain, inside, ["(on tea_can desk)"]) == [
        "pick tea_can",
        "place tea_can desk",
    ]


@pytest.fixture(scope="module")
def kitchen_domain():
    return VkcDomain(load_scene("kitchen"))


KITCHEN_START = [
    "(closed cabinet)",
    "(closed drawer_unit)",
    "(handempty)",
    "(inside tea_can cabinet)",
    "(inside coffee_can shelf)",
    "(on tea_box desk)",
    "(open shelf)",
]


@pytest.mark.parametrize(
    ("can", "goal"),
    [
        # from the shelf (open at a side: taken from the side) into the drawer (from above)
        ("coffee_can", ["(inside coffee_can drawer_unit)", "(closed drawer_unit)"]),
        # from the cabinet (a side) to the open shelf (a side): no regrasp needed
        ("tea_can", ["(inside tea_can shelf)", "(closed cabinet)"]),
    ],
)
def test_a_can_changes_its_grasp_on_a_support_only_between_a_side_and_a_top(
    kitchen_domain, can, goal
):
    plan = _plan(FastDownward(kitchen_domain.path), kitchen_domain, KITCHEN_START, goal)
    assert plan is not None
    picks = [i for i, step in enumerate(plan) if step == f"pick {can}"]
    supports = ("tea_table", "desk", "counter")
    if "drawer_unit" in goal[0]:
        # held from the side, it cannot go down into the drawer: put on a support, picked again
        assert len(picks) == 2
        assert plan[picks[0] + 1].split()[-1] in supports
        assert plan[picks[1] + 1] == f"place {can} drawer_unit"
    else:
        assert len(picks) == 1 and plan[picks[0] + 1] == f"place {can} shelf"


def test_a_can_held_from_above_goes_into_a_side_opening_only_after_a_regrasp(kitchen_domain):
    held = ["(closed cabinet)", "(open drawer_unit)", "(open shelf)", "(on tea_box desk)"]
    held += ["(inside tea_can cabinet)", "(holding coffee_can)", "(held-from-above coffee_can)"]
    plan = _plan(
        FastDownward(kitchen_domain.path), kitchen_domain, held, ["(inside coffee_can shelf)"]
    )
    assert plan is not None and plan[0].split()[-1] in ("tea_table", "desk", "counter")
    assert plan[-2:] == ["pick coffee_can", "place coffee_can shelf"]
    # the same hold without the fact: straight in
    plan = _plan(
        FastDownward(kitchen_domain.path), kitchen_domain, held[:-1], ["(inside coffee_can shelf)"]
    )
    assert plan == ["place coffee_can shelf"]


class _InTheWay(ReplayPorts):
    """The first object the robot goes to pick cannot be reached until something else has
    been put down (another object stands in front of it)."""

    def __init__(self, scene) -> None:
        super().__init__(scene)
        self.blocked: str | None = None
        self.placed = False

    def plan_motion(self, request):
        if request.action == "pick" and self.blocked is None:
            self.blocked = request.object
        if request.action == "place" and request.object != self.blocked:
            self.placed = True  # optimistic: a place planned is a place done in this double
        if request.object == self.blocked and request.action == "pick" and not self.placed:
            self.fail_motion.add(f"pick {request.object}")
        else:
            self.fail_motion.discard(f"pick {request.object}")
        return super().plan_motion(request)


def test_a_pick_no_motion_reaches_waits_while_the_rest_of_the_goal_is_done(kitchen_domain):
    """A pick that fails three times for want of a motion (another object in front of it:
    generated household 68's box behind a box on the counter) is deferred until something
    has been placed; the plan does the goal's other object first, and the goal succeeds. It
    used to fail the goal."""
    ports = _InTheWay(kitchen_domain.scene)
    goal = ["(on tea_box counter)", "(on coffee_can tea_table)"]
    fd = FastDownward(kitchen_domain.path)
    status = Executive(kitchen_domain, fd, ports).run(_goal("g", goal))
    assert status.status is GoalState.succeeded, status.reason
    blocked = ports.blocked
    picks = [r.object for r in ports.requests if r.action == "pick"]
    assert picks[:3] == [blocked] * 3  # tried and retried, then set aside
    assert picks[3] != blocked and picks[-1] == blocked  # the other first, then it
    assert any("deferred" in p.reason for p in status.plans)
