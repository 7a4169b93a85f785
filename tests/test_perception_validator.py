"""Perception (tracking, noise, dropouts, staleness, velocity estimates) and the state
validator's geometric rules."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from schemas import AddPedestrian, MoveObject, SetJoint
from services.core.scene import load_scene
from services.perception.tracker import Tracker, TrackerOptions
from services.sim.interventions import apply_intervention
from services.sim.world import World
from services.state_validator.rules import FactRules, facts_of


@pytest.fixture(scope="module")
def scene():
    return load_scene("household")


def _run(world: World, tracker: Tracker, steps: int):
    state = None
    for _ in range(steps):
        world.step(0.005)
        state = tracker.update(world.ground_truth()) or state
    return state


def test_tracks_at_200_hz_with_bounded_noise(scene):
    world = World(scene, check_contacts=False)
    tracker = Tracker(TrackerOptions(position_noise=0.001, rate=200.0))
    published, errors = 0, []
    for _ in range(400):
        world.step(0.005)
        state = tracker.update(world.ground_truth())
        if state is not None:
            published += 1
            can = next(o for o in state.objects if o.name == "tea_can")
            errors.append(np.asarray(can.pose.position) - world.poses["tea_can"].translation)
    assert published == 400  # 2 s at 200 Hz
    errors = np.array(errors)
    assert 0.0005 < errors.std() < 0.002 and np.abs(errors.mean()) < 0.0005


def test_decimates_faster_ground_truth_to_its_rate(scene):
    world = World(scene, check_contacts=False)
    tracker = Tracker(TrackerOptions(rate=100.0))
    count = sum(
        tracker.update((world.step(0.005), world.ground_truth())[1]) is not None for _ in range(200)
    )
    assert count == 100


def test_pedestrian_velocity_estimate_converges(scene):
    world = World(scene, check_contacts=False)
    apply_intervention(
        world,
        AddPedestrian(kind="add_pedestrian", id="p", position=[-1.0, 2.0], velocity=[0.3, -0.2]),
    )
    state = _run(world, Tracker(TrackerOptions(position_noise=0.0005)), 600)
    ped = state.pedestrians[0]
    np.testing.assert_allclose(ped.velocity, [0.3, -0.2], atol=0.03)
    np.testing.assert_allclose(ped.position, world.pedestrians["p"].position, atol=0.01)


def test_a_new_pedestrian_track_has_its_velocity_within_a_few_frames(scene):
    """Track initiation: a person who just walked in is not predicted to stand still.

    An alpha-beta filter started at zero velocity needs ~0.3 s (60 frames) to find 0.3 m/s;
    the MPC would predict a standing person meanwhile. The first frames are a growing-memory
    least-squares fit instead, so 10 frames (50 ms) give the velocity to a few cm/s."""
    world = World(scene, check_contacts=False)
    apply_intervention(
        world,
        AddPedestrian(kind="add_pedestrian", id="p", position=[-1.0, 2.0], velocity=[0.3, -0.2]),
    )
    errors = []
    for seed in range(20):
        tracker = Tracker(TrackerOptions(position_noise=0.0005, seed=seed))
        state = _run(world, tracker, 10)
        errors.append(np.asarray(state.pedestrians[0].velocity) - [0.3, -0.2])
    errors = np.abs(np.array(errors))
    assert np.median(errors) < 0.02 and errors.max() < 0.06, errors


def test_dropouts_age_tracks_until_they_are_stale(scene):
    world = World(scene, check_contacts=False)
    tracker = Tracker(TrackerOptions(dropout=1.0, stale_after=0.2))
    state = _run(world, tracker, 10)
    assert not state.objects[0].stale  # seen once at the start
    state = _run(world, tracker, 60)  # 0.3 s unseen
    assert all(o.stale for o in state.objects) and state.robot_stale
    assert state.objects[0].last_seen == pytest.approx(0.005)


def test_rules_on_the_initial_household(scene):
    world = World(scene, check_contacts=False)
    state = Tracker().update(world.ground_truth())
    assert facts_of(scene, state) == {"(closed cabinet)", "(handempty)", "(inside tea_can cabinet)"}


def test_rules_follow_the_world(scene):
    world = World(scene, check_contacts=False)
    tracker = Tracker()
    apply_intervention(
        world, MoveObject(kind="move_object", object="tea_can", position=[1.8, 2.2, 0.8])
    )
    apply_intervention(world, SetJoint(kind="set_joint", object="cabinet", value=1.5))
    facts = facts_of(scene, _run(world, tracker, 2))
    assert facts == {"(open cabinet)", "(handempty)", "(on tea_can desk)"}
    apply_intervention(world, SetJoint(kind="set_joint", object="cabinet", value=0.6))
    facts = facts_of(scene, _run(world, tracker, 2))
    assert "(open cabinet)" not in facts and "(closed cabinet)" not in facts  # ajar
    # a can floating well above the table is on nothing
    world.poses["tea_can"] = pin.SE3(np.eye(3), np.array([2.2, -1.9, 0.7]))
    assert not any(f.startswith("(on") for f in facts_of(scene, _run(world, tracker, 2)))


def test_a_held_object_is_only_held(scene):
    world = World(scene, check_contacts=False)
    state = Tracker().update(world.ground_truth())
    state.robot.holding = "tea_can/tea_can"
    assert facts_of(scene, state) == {"(closed cabinet)", "(holding tea_can)"}


def test_facts_are_debounced(scene):
    world = World(scene, check_contacts=False)
    tracker = Tracker()
    rules = FactRules(scene)
    assert rules.update(_run(world, tracker, 1))  # the first frame sets the facts
    apply_intervention(world, SetJoint(kind="set_joint", object="cabinet", value=1.5))
    changes = [rules.update(_run(world, tracker, 1)) for _ in range(5)]
    assert changes == [False, False, True, False, False]
    assert "(open cabinet)" in rules.facts and rules.version == 2


def test_the_grasp_a_can_is_held_by_says_which_openings_it_can_pass(scene):
    # the arm reaching down (the TCP's z towards the floor) or level, the can in the hand
    from services.core.robot_model import load_robot

    robot = load_robot()
    world = World(scene, check_contacts=False)
    state = Tracker().update(world.ground_truth())
    state.robot.holding = "tea_can/tea_can"
    by_approach = {}
    for arm in ([0.0, -1.6, 2.0, -2.0, -1.57, 0.0], [0.0, -1.26, 2.34, -1.09, 1.17, -1.57]):
        state.robot.arm = arm
        z = robot.tcp_pose(robot.q_of(state.robot.base, arm)).rotation[2, 2]
        by_approach[round(float(z), 1)] = facts_of(scene, state, robot=robot) - {
            "(closed cabinet)",
            "(holding tea_can)",
        }
    assert by_approach == {-1.0: {"(held-from-above tea_can)"}, 0.0: {"(held-from-side tea_can)"}}
    assert not any("held-from" in f for f in facts_of(scene, state))  # no robot model: none
    state.robot.holding = "ghost/ghost"  # a name the scene does not know: held, nothing more
    facts = facts_of(scene, state, robot=robot)
    assert facts == {"(closed cabinet)", "(holding ghost)", "(inside tea_can cabinet)"}


@pytest.mark.service
def test_a_realtime_perception_behind_the_stream_publishes_the_newest_frame(router, client, spawn):
    """Ground truth far faster than the node can take it (a process starved of CPU sees the
    200 Hz stream so): it tracks the newest frame, not a backlog. The node used to take every
    frame in order and published states further and further behind the world (here it was
    still working through the backlog a second after the last frame), and everything downstream
    of it, the MPC's commands among them, inherited that lag."""
    import time

    from services import topics
    from tests.conftest import wait_for
    from tests.samples import TRUTH

    tracked: list = []
    client.subscribe(topics.TRACKED, tracked.append)
    spawn("services.perception", "--clock", "realtime", "--dropout", "0")
    wait_for(lambda: client.alive("perception"), 30, "perception")
    truth_pub = client.publisher(topics.GROUND_TRUTH)
    frames = 6000
    start = time.monotonic()
    for k in range(1, frames + 1):
        truth_pub.put(TRUTH.model_copy(update={"step": k, "stamp": k * 0.005}))
    sent_in = time.monotonic() - start
    newest = frames * 0.005
    # within a second of the last frame sent, the newest published state is that frame's
    caught_up = wait_for(
        lambda: tracked and tracked[-1].stamp >= newest - 1e-9, sent_in + 1.0, "the newest frame"
    )
    assert caught_up
    assert len(tracked) < frames / 2, "it took the frames one by one"


def test_a_measured_orientation_is_the_true_one_turned_about_the_worlds_z():
    """The tracker's yaw error, drawn in the same order from the same seed, is R_z(e) R: the
    quaternion product agrees with pinocchio's rotation matrices, for a tilted object too."""
    from schemas import Pose
    from services.core.se3 import pose_to_se3

    options = TrackerOptions(position_noise=0.01, yaw_noise=0.3, seed=7)
    tracker, draws = Tracker(options), np.random.default_rng(7)
    rng = np.random.default_rng(3)
    for _ in range(20):
        quat = rng.normal(size=4)
        pose = Pose(
            position=rng.normal(size=3).tolist(), orientation=(quat / np.linalg.norm(quat)).tolist()
        )
        measured = tracker._noisy_pose(pose)
        offset = draws.normal(0, 0.01, 3)
        yaw = draws.normal(0, 0.3)
        np.testing.assert_allclose(measured.position, np.array(pose.position) + offset, atol=1e-12)
        expected = (
            pin.rpy.rpyToMatrix(0.0, 0.0, yaw)
            @ pose_to_se3(pose.position, pose.orientation).rotation
        )
        got = pose_to_se3(measured.position, measured.orientation).rotation
        np.testing.assert_allclose(got, expected, atol=1e-12)


def test_a_tracker_told_when_to_publish_tracks_every_frame_all_the_same(scene):
    """Lockstep perception publishes the control ticks' frames only (``GroundTruth.control``);
    the frames between still go into the tracks: the state it publishes at a tick is the one
    a tracker publishing every frame has at that frame, a walking person's velocity included."""
    world = World(scene)
    apply_intervention(
        world,
        AddPedestrian(kind="add_pedestrian", id="p", position=[1.0, 1.0], velocity=[0.4, -0.2]),
    )
    every, ticks = Tracker(TrackerOptions(seed=3)), Tracker(TrackerOptions(seed=3))
    published = []
    for k in range(31):
        truth = world.ground_truth(control=k % 10 == 0)
        full = every.update(truth)
        state = ticks.update(truth, due=truth.control)
        assert (state is not None) == truth.control
        if state is not None:
            assert state == full
            published.append(state)
        world.step(0.005)
    assert [s.step for s in published] == [0, 10, 20, 30]
    np.testing.assert_allclose(published[-1].pedestrians[0].velocity, [0.4, -0.2], atol=0.05)
