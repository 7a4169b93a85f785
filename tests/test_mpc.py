"""The reactive MPC (Sec. III): the barrier's sign, the symbolic kinematics, the two Fig. 5
scenarios in closed loop (plain tracking collides, the MPC does not), and safe behaviour."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from schemas import AddPedestrian
from services.core.robot_model import load_robot
from services.core.scene import Wall, load_scene
from services.mpc.barrier import Barrier
from services.mpc.controller import Controller, PlanReplay, TickOutput
from services.mpc.kinematics import sphere_function
from services.mpc.options import MpcOptions
from services.mpc.terms import Pedestrians
from services.mpc.terms.rectangles import box_distance
from services.mpc.terms.walls import wall_boxes
from services.perception.tracker import Tracker
from services.sim.interventions import apply_intervention
from tests.harness.fig5 import CROWD, run_scenario, setup


@pytest.fixture(scope="module")
def shared_controller():
    return Controller(load_robot(), load_scene("closet"))  # built once: it compiles the OCP


@pytest.fixture
def controller(shared_controller):
    """The controller of a robot standing still, with no action and no plan."""
    shared_controller.cancel()
    shared_controller.last_command = np.zeros(9)
    shared_controller.plan_inputs = None
    return shared_controller


def test_barrier_falls_with_distance():
    b = Barrier(0.1, 30.0, 0.15)
    d = np.linspace(-0.3, 1.0, 200)
    f = b(d)
    assert np.all(np.diff(f) < 0), "the cost must fall as the distance grows"
    assert f[0] == pytest.approx(1 / 0.1, rel=1e-3) and f[-1] < 1e-9
    assert b(0.15) == pytest.approx(1 / 1.1)  # at the margin


def test_the_barriers_root_is_exact_near_and_finite_with_a_finite_slope_far():
    import casadi as ca

    b = Barrier(0.1, 30.0, 0.15)
    x = ca.SX.sym("x")
    root = ca.Function("root", [x], [b.sqrt_of(x), ca.jacobian(b.sqrt_of(x), x)])
    for d in np.linspace(-0.5, 1.5, 41):
        value, slope = (float(v) for v in root(d))
        assert value == pytest.approx(np.sqrt(b(d)), rel=1e-12)
        assert slope == pytest.approx(
            -0.5 * b.alpha2 * np.sqrt(b(d)) * (1 - b.alpha1 * b(d)), rel=1e-7
        )
    for d in (30.0, 1e3, 1e6):  # an empty slot sits 1000 m off
        value, slope = (float(v) for v in root(d))
        assert np.isfinite(value) and np.isfinite(slope) and 0 <= value < 1e-100 and slope <= 0


def test_symbolic_sphere_kinematics_match_pinocchio():
    robot = load_robot()
    f = sphere_function(robot)
    rng = np.random.default_rng(2)
    for _ in range(20):
        z = np.concatenate([rng.uniform(-3, 3, 2), rng.uniform(-np.pi, np.pi, 7)])
        np.testing.assert_allclose(np.array(f(z)).T, robot.sphere_centers(z), atol=1e-12)


def _limits_hold(run, linear):
    C = np.abs(np.array(run.commands))
    assert C[:, :2].max() <= linear + 1e-9
    assert C[:, 2:].max() <= 0.5 + 1e-9
    # Alg. 1's arm, differenced from IK, once reversed at full speed from one tick to the next
    change = np.abs(np.diff(np.vstack([np.zeros(9), run.commands]), axis=0))
    assert np.all(change <= ACCELERATION * MpcOptions().dt + 1e-9)


ACCELERATION = MpcOptions().acceleration_limits()


@pytest.mark.slow
@pytest.mark.parametrize("action", ["pick", "place"])
def test_fig5_plain_tracking_collides_and_the_mpc_avoids(controller, action):
    plain = run_scenario(action, None, "plain", limit_s=25)
    assert plain.min_distance < 0, "without the MPC a sphere enters the pedestrian"
    run = run_scenario(action, controller, "mpc", limit_s=60)
    assert run.min_distance > 0, f"a sphere came within {run.min_distance:.3f} m"
    assert not [c for c in run.contacts if "pedestrian" in c]
    assert run.success, run.reason
    assert run.position_error < 0.01
    _limits_hold(run, 0.8 if action == "pick" else 0.5)
    if action == "place":
        # Alg. 1's arm is smooth on its own, not only once clipped to a tick's acceleration:
        # differenced from IK it swung between its rate limits (+-0.5 rad/s) from tick to
        # tick while the base dodged the pedestrian, and only the clip bounded it
        arm = np.array(run.commands)[:, 3:]
        bound = ACCELERATION[3:] * MpcOptions().dt
        assert np.all(np.abs(np.diff(arm, axis=0)) < 0.9 * bound)


def test_the_ocp_models_every_pedestrian_of_a_crowd_nearest_first(controller):
    """Six pedestrians around the robot are six predicted cylinders in the OCP (it used to
    model the nearest two), nearest first."""
    world, trajectory = setup("pick")
    for k, ((px, py), (vx, vy)) in enumerate(CROWD):
        apply_intervention(
            world,
            AddPedestrian(kind="add_pedestrian", id=f"p{k}", position=[px, py], velocity=[vx, vy]),
        )
    state = Tracker().update(world.ground_truth())
    term = next(t for t in controller.whole.ocp.terms if isinstance(t, Pedestrians))
    controller.start("crowd", trajectory)
    z = np.concatenate([state.robot.base, state.robot.arm])
    times = np.arange(3) * 0.05
    w = controller._world(state, z, controller.action.reference.at(times), times)
    slots = term.values(w)[0].reshape(term.count, 3)
    live = slots[slots[:, 0] < 100]
    assert len(live) == len(CROWD)
    distances = np.hypot(live[:, 0] - z[0], live[:, 1] - z[1])
    assert np.all(np.diff(distances) >= 0)
    controller.cancel()


@pytest.mark.slow
def test_a_crowd_of_six_is_avoided_where_plain_tracking_walks_into_it(controller):
    plain = run_scenario("pick", None, "plain", limit_s=25, crowd=CROWD)
    assert plain.min_distance < 0, "without the MPC a sphere enters a pedestrian"
    run = run_scenario("pick", controller, "mpc", limit_s=60, crowd=CROWD)
    assert run.min_distance > 0, f"a sphere came within {run.min_distance:.3f} m"
    assert not [c for c in run.contacts if "pedestrian" in c]
    assert run.success, run.reason


# a partition whose line crosses the way to the closet, and whose segment ends 1.6 m short of it
PARTITION = Wall("partition", center=(0.0, 3.0), length=2.0, yaw=np.pi / 2)


def test_a_wall_is_a_segment_not_a_plane_through_the_room():
    """Eq. 8's distance is to the wall's footprint: past the end of a partition the robot is
    as free as in an open room (a plane would put it 'behind' the partition)."""
    scene = dataclasses.replace(
        load_scene("closet"), walls=[*load_scene("closet").walls, PARTITION]
    )
    base = np.array([0.5, 6.0])  # across the partition's line, beyond its end
    boxes = wall_boxes(scene, base, 4)
    (row,) = [b for b in boxes if np.allclose(b[:2], PARTITION.center)]
    assert row[3] == pytest.approx(1.0) and row[4] == pytest.approx(0.05)
    d = box_distance(boxes, base.reshape(1, 1, 2))[0]
    assert d[np.flatnonzero((boxes[:, :2] == PARTITION.center).all(axis=1))[0]] == pytest.approx(
        np.hypot(0.45, 2.0), abs=1e-6
    )
    assert np.all(np.diff(d) >= 0)  # nearest first


@pytest.mark.slow
def test_the_mpc_passes_the_end_of_a_partition_as_if_it_were_not_there():
    """The Fig. 5a pick, no pedestrian, with a partition whose line (not its segment) crosses
    the base's way: the pick succeeds as in the plain closet."""
    scene = load_scene("closet")
    controller = Controller(
        load_robot(), dataclasses.replace(scene, walls=[*scene.walls, PARTITION])
    )
    run = run_scenario("pick", controller, "mpc", limit_s=60, crowd=[], walls=(PARTITION,))
    assert run.success, run.reason
    assert run.position_error < 0.01
    assert not run.contacts


def test_no_fresh_state_means_a_safe_stop_within_the_limits(controller):
    world, trajectory = setup("pick")
    controller.start("a", trajectory)
    state = Tracker().update(world.ground_truth())
    out = controller.tick(state, state.stamp)
    assert out.mode == "track"
    controller.last_command = np.array([0.5, -0.3, 0.4, 0.3, 0.0, 0.0, 0.0, 0.0, 0.2])
    commands = []
    for k in range(30):  # no new tracked state arrives: it grows stale
        out = controller.tick(state, state.stamp + 0.3 + 0.05 * k)
        commands.append(np.concatenate([out.base, out.arm]))
    assert out.mode == "safe_stop" and np.all(commands[-1] == 0)
    steps = np.abs(np.diff(np.array(commands), axis=0))
    assert np.all(steps <= ACCELERATION * MpcOptions().dt + 1e-12)
    controller.cancel()


def test_no_path_jumps_the_command_by_more_than_a_ticks_acceleration(controller):
    world, trajectory = setup("pick")
    controller.start("c", trajectory)
    state = Tracker().update(world.ground_truth())
    controller.tick(state, state.stamp)
    step = ACCELERATION * MpcOptions().dt
    # a late solve replaying a plan that starts at full speed, from standing still
    controller.last_command = np.zeros(9)
    controller.plan_inputs[1:] = np.array([0.8, 0.8] + [0.5] * 7)
    late = controller.replay().next()
    np.testing.assert_allclose(np.concatenate([late.base, late.arm]), step)
    # an action that ends (or is cancelled) at speed brakes; it does not stop dead
    controller.last_command = np.array([0.5, -0.3, 0.4] + [0.3] * 6)
    controller.cancel()
    out = controller.tick(state, state.stamp)
    assert out.mode == "brake"
    np.testing.assert_allclose(np.concatenate([out.base, out.arm]), controller.last_command)
    assert np.all(np.abs(controller.last_command) >= np.array([0.5, 0.3, 0.4] + [0.3] * 6) - step)


def test_a_state_from_the_future_is_stale(controller):
    """A negative age is no freshness: such a state was measured on another clock."""
    world, trajectory = setup("pick")
    controller.start("f", trajectory)
    state = Tracker().update(world.ground_truth())
    assert controller.tick(state, state.stamp).mode == "track"
    assert controller.tick(state, state.stamp - 1.0).mode == "safe_stop"


def test_a_late_solve_replays_the_previous_plan_then_brakes(controller):
    world, trajectory = setup("pick")
    controller.start("b", trajectory)
    state = Tracker().update(world.ground_truth())
    controller.tick(state, state.stamp)
    planned = controller.plan_inputs[1:3].copy()
    before = (controller.last_command.copy(), controller.plan_inputs.copy())
    replay = controller.replay()
    for k in range(2):  # one planned input per late tick
        late = replay.next()
        assert late.fallback and np.allclose(np.concatenate([late.base, late.arm]), planned[k])
    # the replay is a copy: the controller is untouched by it
    assert np.array_equal(controller.last_command, before[0])
    assert np.array_equal(controller.plan_inputs, before[1])
    controller.plan_inputs = None
    assert controller.replay().next().mode == "brake"
    controller.cancel()


def _replay(controller) -> PlanReplay:
    step = MpcOptions().acceleration_limits() * MpcOptions().dt
    return PlanReplay(None, controller.last_command.copy(), MpcOptions().limits(0.5), step)


def test_the_realtime_node_never_calls_the_controller_during_a_solve():
    """The race: on a late solve the timer used to call ``late()``, and a new ExecuteAction
    ``start()``, on the loop thread while the worker was still inside ``tick``."""
    import threading
    import time
    import types
    from concurrent.futures import ThreadPoolExecutor

    from schemas import ExecuteAction, TrackedState
    from services.mpc.node import MpcNode
    from services.settings import ServiceSettings
    from tests.samples import ROBOT, TRAJECTORY

    class SlowController:
        """Records any call that overlaps another (the real one shares its plan state)."""

        def __init__(self) -> None:
            self.inside, self.overlaps, self.calls = threading.Lock(), [], []
            self.opts = MpcOptions()

        def _enter(self, name: str) -> None:
            if not self.inside.acquire(blocking=False):
                self.overlaps.append(name)
                self.inside.acquire()
            self.calls.append(name)

        def tick(self, state, now):
            self._enter("tick")
            try:
                time.sleep(0.12)  # longer than the 45 ms deadline
                return TickOutput(np.zeros(3), np.zeros(6), "hold")
            finally:
                self.inside.release()

        def __getattr__(self, name):
            def call(*args):
                self._enter(name)
                self.inside.release()
                return None

            return call

    node = MpcNode(settings=ServiceSettings(clock="realtime"))
    node.controller = controller = SlowController()
    controller.last_command = np.zeros(9)
    controller.replay = lambda: _replay(controller)
    tracked = TrackedState(step=0, stamp=0.0, robot=ROBOT, objects=[])
    node.deadline, node.tracked, node.action_id = 0.045, tracked, None
    node.newest_tracked = types.SimpleNamespace(take=lambda: None)  # no newer state arrives
    node.pool = ThreadPoolExecutor(max_workers=1)
    node.running, node.replay, node.last_sent = None, _replay(controller), np.zeros(9)
    node._publish, node.ticks = (lambda *args: None), 0
    node.detail.update(missed_deadlines=0)
    for k in range(6):
        node.on_timer()
        node.on_execute(ExecuteAction(action_id=f"a{k}", trajectory=TRAJECTORY))
        time.sleep(0.05)
    node.pool.shutdown(wait=True)
    assert node.detail["missed_deadlines"] >= 3
    assert "start" in controller.calls and "tick" in controller.calls
    assert not controller.overlaps, controller.overlaps


def test_idle_controller_holds_still(controller):
    world, _ = setup("pick")
    state = Tracker().update(world.ground_truth())
    controller.cancel()
    out = controller.tick(state, state.stamp)
    assert out.mode == "hold" and not np.any(out.base) and not np.any(out.arm)


def test_a_replayed_execute_action_does_not_restart_the_action():
    from schemas import ExecuteAction
    from services.mpc.node import MpcNode
    from tests.samples import TRAJECTORY

    class Recording:
        def __init__(self) -> None:
            self.started: list[str] = []

        def start(self, action_id, trajectory) -> None:
            self.started.append(action_id)

        def cancel(self) -> None:
            self.started.append("cancel")

    node = MpcNode()
    node.controller, node.action_id = Recording(), None
    first = ExecuteAction(action_id="g/1/0/abc", trajectory=TRAJECTORY)
    node.on_execute(first)
    node.on_execute(first)  # replayed (a lossless retry, or someone else's put): not t = 0
    node.on_execute(ExecuteAction(action_id="g/1/1/def", trajectory=TRAJECTORY))
    node.on_execute(first)  # an old action never comes back either
    assert node.controller.started == ["g/1/0/abc", "g/1/1/def"]


@pytest.mark.slow
def test_a_pick_from_a_shelf_against_a_wall_reaches_its_goal():
    """The kitchen's coffee can on the open shelf at the west wall: the arm reaches within the
    wall barrier's range of the wall while the base stands well clear of it. The wall's weight
    faded by the base's clearance only, so the barrier pushed the arm off and held the base 48
    mm short of its goal until the execution timed out."""
    from services.motion_planner import MotionPlanner
    from services.sim.world import World
    from tests.harness.closed_loop import track

    scene = load_scene("kitchen")
    world = World(scene, check_contacts=True)
    plan = MotionPlanner(scene).plan("pick", "coffee_can", None, world.ground_truth())
    result = track(world, Controller(load_robot(), scene), plan.trajectory, limit_s=60.0)
    assert result.success, result.reason
    assert result.position_error < 0.008
    assert not result.contacts


def test_an_open_door_is_its_own_footprint_beside_its_cabinets():
    """The open cabinet is two rectangles: its body's, as tight as the closed cabinet's, and
    its door's, thin and turned with it (their union reached 0.8 m out of the cabinet)."""
    from services.mpc.terms.furniture import furniture_boxes

    scene = load_scene("household")
    cabinet = scene.object("cabinet")
    poses = {n: o.pose for n, o in scene.objects.items()}
    closed = {n: dict(o.joints) for n, o in scene.objects.items()}
    opened = {**closed, "cabinet": {"door_joint": cabinet.articulated.open}}
    base = np.array([3.4, 0.0, 0.0])
    shut = furniture_boxes(scene, base, poses, closed, set(), 6)
    ajar = furniture_boxes(scene, base, poses, opened, set(), 6)

    def near_cabinet(boxes):
        return [b for b in boxes if np.hypot(b[0] - 4.6, b[1]) < 1.0]

    body_closed = min(near_cabinet(shut), key=lambda b: abs(b[0] - 4.6))
    parts = near_cabinet(ajar)
    assert len(parts) == 2
    body = min(parts, key=lambda b: abs(b[0] - 4.6) + abs(b[1]))
    door = next(b for b in parts if b is not body)
    np.testing.assert_allclose(body, body_closed, atol=0.03)  # the door no longer widens it
    assert min(door[3], door[4]) < 0.05  # a board and its handle
    assert max(door[3], door[4]) == pytest.approx(0.4, abs=0.02)


@pytest.mark.parametrize("scene_name", ["household", "kitchen", "studio"])
def test_the_footprints_placed_from_their_own_frames_are_the_shapes_boxes(scene_name):
    """Each footprint is computed once in its own frame and placed each tick; placed, it is
    the box of the part's shapes computed there and then, for doors and drawers at several
    openings and objects moved and turned."""
    from services.core.se3 import pose_to_se3
    from services.mpc.terms.furniture import _footprints, _rectangle

    scene = load_scene(scene_name)
    rng = np.random.default_rng(5)
    checked = 0
    for name, obj in scene.objects.items():
        if obj.movable is not None:
            continue
        for _ in range(3):
            yaw = rng.uniform(-np.pi, np.pi)
            pose = pose_to_se3(
                [*rng.uniform(-3, 3, 2), 0.0], [0.0, 0.0, np.sin(yaw / 2), np.cos(yaw / 2)]
            )
            q = {}
            if obj.articulated is not None:
                lo, hi = sorted((obj.articulated.closed, obj.articulated.open))
                q = {obj.articulated.joint: rng.uniform(lo, hi)}
            shapes = obj.shapes(pose, q)
            moving = obj.moving_links()
            placed = _footprints(scene, name, {name: pose}, {name: q})
            for frame, lo, hi in placed:
                part = [s for s in shapes if (s.link in moving) == (frame is not pose)]
                _, lo_now, hi_now = _rectangle(part, frame)
                np.testing.assert_allclose(lo, lo_now, atol=1e-9)
                np.testing.assert_allclose(hi, hi_now, atol=1e-9)
                checked += 1
    assert checked >= 6


def test_a_robot_held_off_its_goal_says_what_holds_it(controller):
    """A person stands 0.9 m beyond where the first 3 s of the Fig. 5 pick lead: the action
    fails, and its reason gives each term's cost at the robot's state, the pedestrians' barrier
    the largest beside the tracking (a pick 51 mm short in CI said only how far it was)."""
    import re

    from tests.harness.closed_loop import track

    world, trajectory = setup("pick")
    keep = [k for k, t in enumerate(trajectory.times) if t <= 3.0]
    short = trajectory.model_copy(
        update={
            field: [getattr(trajectory, field)[k] for k in keep]
            for field in ("times", "positions", "velocities", "accelerations")
        }
    )
    end = np.array(short.positions[-1][:2])
    heading = end - np.array(short.positions[0][:2])
    person = end + 0.9 * heading / np.linalg.norm(heading)
    apply_intervention(
        world, AddPedestrian(kind="add_pedestrian", id="p0", position=person.tolist())
    )
    out = track(world, controller, short, limit_s=60.0)
    assert not out.success and "did not reach the goal" in out.reason
    costs = {k: float(v) for k, v in re.findall(r"(\w+) ([0-9.e+-]+)(?=,|;)", out.reason)}
    assert set(costs) >= {"tracking", "pedestrians", "walls", "furniture"}, out.reason
    assert costs["pedestrians"] > 1e-3, out.reason
    assert costs["pedestrians"] > 100 * max(costs["walls"], costs["furniture"]), out.reason


def grasped_for_opening(scene_name: str, name: str):
    """``scene_name``'s world with ``name``'s handle grasped where the planner's pick ends, and
    the plan that opens it from there."""
    from services.motion_planner import MotionPlanner
    from services.sim.world import World

    scene = load_scene(scene_name)
    world = World(scene)
    planner = MotionPlanner(scene)
    pick = planner.plan("pick", name, None, world.ground_truth()).trajectory
    final = np.asarray(pick.positions[-1])
    world.set_configuration(final[:3], final[3:9])
    world.attach(name, None, tolerance=0.02)
    return scene, world, planner.plan("place", name, "open", world.ground_truth()).trajectory


def _door_held_closed():
    """The household's world with the cabinet's handle just grasped (stored), and the plan
    that opens the door from there."""
    from pathlib import Path

    from services.motion_planner import MotionPlanner
    from services.sim.checkpoint import WorldCheckpoint, restore
    from services.sim.world import World

    scene = load_scene("household")
    stored = Path(__file__).parent / "scenes" / "requests" / "household_door_held_closed.json"
    world = World(scene, check_contacts=True)
    restore(world, WorldCheckpoint.model_validate_json(stored.read_text()))
    plan = MotionPlanner(scene).plan("place", "cabinet", "open", world.ground_truth())
    return scene, world, plan.trajectory


@pytest.mark.slow
@pytest.mark.parametrize("command_delay", [0, 1])
def test_the_arm_follows_a_door_without_chatter(command_delay):
    """Alg. 1 opening the household's cabinet, from the handle just grasped (a stored world),
    perception without noise, the controller's defaults: the arm's command changes within its
    acceleration bound and does not reverse its change from one tick to the next. The base
    OCP's full Gauss-Newton steps alternate a little from tick to tick; the follower's
    least squares amplified that in the arm's elbow, which the TCP barely sees (up to 63
    reversals per joint in 129 ticks, steps of 0.14 rad/s) until its rates were drawn
    towards the last period's (``FOLLOW_SMOOTHING``). The same with each command a period
    late, as the stack's pipelined lockstep gives it."""
    from services.perception.tracker import TrackerOptions
    from tests.harness.closed_loop import track

    scene, world, trajectory = _door_held_closed()
    controller = Controller(load_robot(), scene)
    quiet = Tracker(TrackerOptions(position_noise=0, yaw_noise=0, joint_noise=0))
    out = track(
        world, controller, trajectory, limit_s=60.0, tracker=quiet, command_delay=command_delay
    )
    assert out.success, out.reason
    assert not out.contacts
    arm = np.array(out.commands)[:, 3:]
    change = np.diff(arm, axis=0)
    bound = controller.opts.arm_acceleration * controller.opts.dt
    assert np.abs(change).max() <= bound + 1e-9
    reversals = np.sum(change[1:] * change[:-1] < -1e-4, axis=0)
    assert reversals.max() <= 15, reversals
    assert np.abs(change).max() < 0.08


@pytest.mark.slow
def test_a_late_tick_while_a_door_is_led_keeps_the_arm_moving():
    """Realtime, a solve that misses its deadline is replaced by the last plan's next input.
    In Alg. 1 that plan is the base's alone: its arm columns were zeros, so a late tick
    stopped the arm (within a tick's acceleration) while the base went on, and the hand left
    the handle's arc (in the stack across hosts the door was dropped half shut and the goal
    failed). The replay keeps the follower's last arm rate."""
    from tests.harness.closed_loop import track

    scene, world, trajectory = _door_held_closed()
    controller = Controller(load_robot(), scene)
    out = track(world, controller, trajectory, limit_s=2.0)  # 40 ticks into the door's arc
    assert controller.action is not None, "the door action ended within 2 s"
    arm = out.commands[-1][3:]
    assert np.abs(arm).max() > 0.05, arm
    late = controller.replay().next()
    np.testing.assert_allclose(late.arm, arm, atol=1e-9)


@pytest.mark.slow
@pytest.mark.parametrize(("period", "late_ticks"), [(2, 1), (6, 5)])
def test_a_door_led_through_late_ticks_stays_in_the_hand_and_keeps_its_pace(period, late_ticks):
    """Realtime on a loaded machine, solves miss their deadline tick after tick (in the stack
    across hosts 5 in a row, and the door slipped out of the hand 2 s into its opening). While
    a door is led, a late tick's command must keep the hand on the handle's arc: the base's
    next planned input with the arm held at its last rate did not (the base's plan changes
    from stage to stage, the arm's rate was computed for its first input). And the reference
    advances through the late ticks that carried the robot along it: held back, it took the
    door 5 times the plan's duration, the base pulled back at every solve."""
    from tests.harness.closed_loop import track

    scene, world, trajectory = _door_held_closed()
    controller = Controller(load_robot(), scene)
    late = lambda k: k % period < late_ticks  # noqa: E731
    out = track(world, controller, trajectory, limit_s=60.0, late=late)
    assert not [e for e in out.events if "slipped" in e], out.events
    assert out.success, out.reason
    spec = scene.objects["cabinet"].articulated
    assert world.joints["cabinet"][spec.joint] > spec.open_above
    duration = trajectory.times[-1] - trajectory.times[0]
    assert len(out.commands) * controller.opts.dt < 2 * duration


def test_a_late_tick_brakes_a_led_door_uniformly():
    """Braking a led door, every rate shrinks by one factor (the tightest coordinate's), so
    the hand's twist keeps its direction; it stops within the acceleration bounds."""
    last = np.array([0.2, -0.1, 0.05, 0.3, -0.2, 0.1, 0.0, 0.05, -0.05])
    step = MpcOptions().acceleration_limits() * MpcOptions().dt
    replay = PlanReplay(None, last.copy(), np.full(9, 1.0), step, uniform_brake=True)
    previous = last
    for _ in range(10):
        out = replay.next()
        u = np.concatenate([out.base, out.arm])
        assert out.mode == "brake"
        assert np.all(np.abs(u - previous) <= step + 1e-12)
        scale = u[np.abs(last) > 0] / last[np.abs(last) > 0]
        np.testing.assert_allclose(scale, scale[0], atol=1e-12)
        previous = u
    assert np.allclose(previous, 0.0)


@pytest.mark.slow
def test_failed_solves_while_a_door_is_led_replay_its_command_then_brake():
    """The base OCP failing tick after tick while a door is led: the ticks replay the last
    good command, the arm following the base as that command moves it (the hand stays on the
    handle's arc), and once LED_HOLD_TICKS have run out the robot brakes; it does not keep
    driving on a command no solve renews."""
    from services.mpc.controller import LED_HOLD_TICKS
    from tests.harness.closed_loop import track

    scene, world, trajectory = _door_held_closed()
    controller = Controller(load_robot(), scene)
    solve = controller.base.solve
    ticks = {"n": 0}

    def failing_from_tick_30(*args):
        res = solve(*args)
        ticks["n"] += 1
        return res if ticks["n"] < 30 else dataclasses.replace(res, ok=False, status="forced")

    controller.base.solve = failing_from_tick_30
    out = track(world, controller, trajectory, limit_s=3.0)
    assert not [e for e in out.events if "slipped" in e], out.events
    commands = np.array(out.commands)
    good = commands[28]
    held = commands[29 : 29 + LED_HOLD_TICKS]
    np.testing.assert_allclose(held[:, :3], np.tile(good[:3], (LED_HOLD_TICKS, 1)), atol=1e-12)
    assert np.abs(commands[-1]).max() < 1e-9, "still moving after the failed solves"


@pytest.mark.slow
@pytest.mark.parametrize(
    ("scene_name", "name"), [("studio", "cabinet"), ("kitchen", "drawer_unit")]
)
def test_late_ticks_lead_other_households_doors_and_drawers(scene_name, name):
    """The late-tick replay on articulated objects it was not built on: the studio's cabinet
    (facing north) and the kitchen's drawer (prismatic), grasped where the planner's pick
    ends, opened with 5 of every 6 ticks late. Holding the command past the reference's end
    held the follower's correction too, which overshot: both stopped 1 cm off the goal."""
    from tests.harness.closed_loop import track

    scene, world, place = grasped_for_opening(scene_name, name)
    controller = Controller(load_robot(scene.robot.urdf, scene.robot.spheres), scene)
    out = track(world, controller, place, limit_s=60.0, late=lambda k: k % 6 < 5)
    assert not [e for e in out.events if "slipped" in e], out.events
    assert out.success, out.reason
    spec = scene.objects[name].articulated
    assert world.joints[name][spec.joint] > spec.open_above
