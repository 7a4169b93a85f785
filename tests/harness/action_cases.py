"""Start states of actions, from a seeded random base pose.

Used by the tests and by ``make bench``: the household's pick-handle, open-door, close-door,
pick-can (from the open cabinet) and place-can-on-table (the can in the gripper); in any scene,
a movable picked from a spot of a class (a support's centre, edge or corner; a shelf; a
drawer), and placed from where that pick ends.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from schemas import GroundTruth
from services.core.ik import IkOptions, solve_ik
from services.core.scene import Scene
from services.motion_planner.grasps import handle_grasps, side_grasps
from services.sim.world import World

__all__ = [
    "ACTIONS",
    "HOLDER_CLASSES",
    "PLACE_TARGETS",
    "SPOT_CLASSES",
    "ActionCase",
    "make_case",
    "make_pick_from",
    "make_pick_from_support",
    "make_place_after_pick",
    "spot",
]

ACTIONS = ("pick-handle", "open-door", "close-door", "pick-can", "place-can-on-table")


@dataclass
class ActionCase:
    name: str
    action: str
    object: str
    target: str | None
    world: GroundTruth


def _free_base(world: World, rng: np.random.Generator, region=None) -> np.ndarray:
    lo = np.array(region[0]) if region else world.scene.bounds_min + 0.7
    hi = np.array(region[1]) if region else world.scene.bounds_max - 0.7
    for _ in range(500):
        base = np.array([*rng.uniform(lo, hi), rng.uniform(-np.pi, np.pi)])
        world.base = base
        _, clearance = world.contacts.check(world.q, world.shapes(), [])
        if clearance > 0.05 and _spheres_clear(world, world.robot.sphere_centers(world.q)[:4]):
            return base
    raise RuntimeError("no free base pose found")


def _spheres_clear(world: World, centers: np.ndarray) -> bool:
    import coal

    from services.core.collision import pair_distance

    sphere = coal.Sphere(0.4)
    for c in centers:
        for shape in world.shapes():
            if (
                pair_distance(sphere, pin.SE3(np.eye(3), c), shape.shape, shape.placement).distance
                < 0.05
            ):
                return False
    return True


def _grasp_handle(world: World, rng: np.random.Generator) -> None:
    """Put the gripper on the cabinet handle from a random nearby base pose."""
    handle = world.link_pose("cabinet", "handle")
    normal = handle.rotation[:, 0]  # the door's outward normal
    for _ in range(200):
        grasp = handle_grasps()[int(rng.integers(0, 2))]
        target = handle * grasp
        yaw = np.arctan2(-normal[1], -normal[0]) + rng.uniform(-0.6, 0.6)
        dist = rng.uniform(0.75, 1.0)
        center = handle.translation[:2] - dist * np.array([np.cos(yaw), np.sin(yaw)])
        q0 = world.robot.q_of([*center, yaw], [0.0, -1.26, 2.34, -1.09, 1.17, -1.57])
        res = solve_ik(
            world.robot.model,
            world.robot.data,
            world.robot.tcp_frame,
            target,
            q0,
            IkOptions(max_iterations=150),
        )
        if not res.success:
            continue
        world.base, world.arm = res.q[:3].copy(), res.q[3:].copy()
        if _spheres_clear(world, world.robot.sphere_centers(world.q)[:4]):
            _, clearance = world.contacts.check(world.q, world.shapes(), [], frozenset({"cabinet"}))
            if clearance > 0.0:
                world.attach("cabinet", "handle", tolerance=0.005)
                return
    raise RuntimeError("no grasp of the handle found")


def make_case(scene: Scene, name: str, seed: int) -> ActionCase:
    rng = np.random.default_rng(seed)
    world = World(scene, check_contacts=True)
    if name == "pick-handle":
        _free_base(world, rng)
        return ActionCase(name, "pick", "cabinet", None, world.ground_truth())
    if name == "open-door":
        _grasp_handle(world, rng)
        return ActionCase(name, "place", "cabinet", "open", world.ground_truth())
    if name == "close-door":
        world.joints["cabinet"]["door_joint"] = scene.object("cabinet").articulated.open
        world._moved("cabinet")
        _grasp_handle(world, rng)
        return ActionCase(name, "place", "cabinet", "closed", world.ground_truth())
    if name == "pick-can":
        world.joints["cabinet"]["door_joint"] = scene.object("cabinet").articulated.open
        world._moved("cabinet")
        _free_base(world, rng)
        return ActionCase(name, "pick", "tea_can", None, world.ground_truth())
    if name == "place-can-on-table":
        world.joints["cabinet"]["door_joint"] = scene.object("cabinet").articulated.open
        world._moved("cabinet")
        _free_base(world, rng)
        tcp = world.tcp()
        grasp = side_grasps()[0]
        world.poses["tea_can"] = tcp * grasp.inverse()
        world._moved("tea_can")
        world.attach("tea_can", None, tolerance=0.01)
        return ActionCase(name, "place", "tea_can", "tea_table", world.ground_truth())
    raise ValueError(f"unknown action case {name!r}; choose from {ACTIONS}")


SPOT_CLASSES = ("centre", "edge", "corner")  # on a support's top
HOLDER_CLASSES = ("shelf", "drawer")  # in a container open at a side, in one open at the top
EDGE_INSET = 0.02  # m between the object's side and the support's edge at an edge or a corner


def spot(
    scene: Scene, support: str, kind: str, rng: np.random.Generator, movable: str = "tea_can"
) -> np.ndarray:
    """A point (support frame, m) of class ``kind`` on ``support``'s top for ``movable``: the
    centre, the middle of one of its sides, or one of its corners (drawn by ``rng``), the
    object ``EDGE_INSET`` inside the edge."""
    top = scene.object(support).support
    assert top is not None, f"{support} is not a support"
    radius = scene.object(movable).movable.radius
    lo, hi = top.min + radius + EDGE_INSET, top.max - radius - EDGE_INSET
    mid = (lo + hi) / 2
    if kind == "centre":
        return mid
    if kind == "corner":
        return np.array([rng.choice([lo[0], hi[0]]), rng.choice([lo[1], hi[1]])])
    if kind == "edge":
        side = int(rng.integers(0, 4))
        return np.array([(lo[0], mid[1]), (hi[0], mid[1]), (mid[0], lo[1]), (mid[0], hi[1])][side])
    raise ValueError(f"unknown spot class {kind!r}; choose from {SPOT_CLASSES}")


def _opened(scene: Scene) -> World:
    """The scene with every articulated object open."""
    world = World(scene, check_contacts=True)
    for name in scene.articulated:
        spec = scene.object(name).articulated
        world.set_joint(name, spec.joint, spec.open)
    return world


def _stand(world: World, movable: str, holder: str, kind: str, rng: np.random.Generator) -> None:
    """Put ``movable`` upright at a random spot of class ``kind`` on or in ``holder``: a
    support's centre, edge or corner, or a free spot a place could choose in a container."""
    from services.motion_planner.placements import RELEASE_HEIGHT, Occupant, placement_candidates

    scene = world.scene
    obj, where = scene.object(movable), scene.object(holder)
    others = [
        Occupant(world.poses[o].translation, scene.object(o).movable.radius)
        for o in scene.movables
        if o != movable
    ]
    if kind in SPOT_CLASSES:
        local = spot(scene, holder, kind, rng, movable)
        height = where.support.height + obj.movable.half_height
        pose = pin.SE3(np.eye(3), where.pose.act(np.array([*local, height])))
    else:
        spots = placement_candidates(
            where,
            world.poses[holder],
            world.joints[holder],
            obj.movable.half_height,
            obj.movable.radius,
            np.zeros(3),
            others,
            limit=200,
        )
        if where.support is not None:  # a container's inside only, not its top
            top = world.poses[holder].translation[2] + where.support.height
            spots = [p for p in spots if p.translation[2] < top]
        if not spots:
            raise RuntimeError(f"no free spot for {movable} in {holder}")
        pose = spots[int(rng.integers(0, len(spots)))]
        pose.translation[2] -= RELEASE_HEIGHT  # standing on it, not about to be released
    yaw = rng.uniform(-np.pi, np.pi) if obj.movable.half_box is not None else 0.0
    pose = pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, yaw), pose.translation.copy())
    world.poses[movable] = pose
    world._moved(movable)


def make_pick_from(scene: Scene, movable: str, holder: str, kind: str, seed: int) -> ActionCase:
    """``movable`` at a spot of class ``kind`` on or in ``holder`` (a support's centre, edge or
    corner; a shelf or a drawer), every door and drawer open, the robot at a seeded random free
    base pose: pick it."""
    rng = np.random.default_rng(seed)
    world = _opened(scene)
    _stand(world, movable, holder, kind, rng)
    _free_base(world, rng)
    return ActionCase(f"pick-from-{holder}-{kind}", "pick", movable, None, world.ground_truth())


def make_pick_from_support(scene: Scene, support: str, kind: str, seed: int) -> ActionCase:
    """The household's can on ``support`` at a spot of class ``kind``, the cabinet open."""
    return make_pick_from(scene, "tea_can", support, kind, seed)


PLACE_TARGETS = ("tea_table", "desk", "cabinet")  # two supports' tops, the cabinet's inside


def make_place_after_pick(
    scene: Scene,
    support: str,
    kind: str,
    seed: int,
    planner,
    movable: str = "tea_can",
    then_target: str | None = None,
) -> GroundTruth | None:
    """The world at the end of the pick of :func:`make_pick_from` (the object in the gripper,
    as the executive leaves it before a place; the pick told ``then_target``), or None if that
    pick fails."""
    from services.motion_planner import PlanFailure

    case = make_pick_from(scene, movable, support, kind, seed)
    world = _opened(scene)
    for obj in case.world.objects:
        world.poses[obj.name] = pin.SE3(
            pin.Quaternion(np.array(obj.pose.orientation)).toRotationMatrix(),
            np.array(obj.pose.position),
        )
        world._moved(obj.name)
    try:
        pick = planner.plan(
            "pick", movable, None, case.world, rng_seed=seed, then_target=then_target
        )
    except PlanFailure:
        return None
    x = np.asarray(pick.trajectory.positions[-1])
    world.set_configuration(x[:3], x[3:9])
    world.attach(movable, None, tolerance=0.03)
    return world.ground_truth()
