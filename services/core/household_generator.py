"""A seeded household generator: a rectangular room, 2-4 supports, containers with and without
doors and a chest with a drawer against its walls, 1-4 movables (cans and boxes) on the
supports and in the containers, and a rearrangement goal, all from one seed.

Valid by construction: every piece stands against a wall with its front to the room, at least
``GAP`` from its neighbours and ``CORNER`` from the corners, and with its door or drawer open
the base has room to stand in front of it, facing it (checked on the floor's clearance against
the base's spheres: a piece on the next wall across a corner, or a neighbour's open door, can
close that room); the middle of the room is free; every movable stands at a free spot of its
holder, clear of everything else (checked against the collision shapes, resampled otherwise),
a box in a container open at a side near its front with its end to the opening (a hand fits
only across its short side, and reaches in to its centre); the result is a :class:`SceneFile`
(the format every scene file has) and loads as any scene does.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cache
from pathlib import Path

import numpy as np
import yaml

from services.core.grasp_kinds import opens_up
from services.core.scene_file import SceneFile

__all__ = ["GeneratedHousehold", "HouseholdOptions", "generate_household"]

GAP = 1.0  # m between pieces along a wall: room for the base in front of either, and a door
CORNER = 0.6  # m from a corner to the nearest piece
WALL_CLEARANCE = 0.03  # m between a piece's back and the wall's face
# m: no movable stands lower (a container's floor at 5 cm, under a shelf board, is out of the
# arm's reach from the side)
LOWEST_SPOT = 0.3
HALF_PI = float(np.pi / 2)
# m between the base's spheres and any piece, wall or open part where the robot stands in front
# of a piece: the room the arm needs beside the base as it reaches in (a cabinet's, alone in
# its corner, is 0.2 m)
STAND_CLEARANCE = 0.1
STAND_RANGE = (0.45, 1.3)  # m from a piece's front to the base's centre, a drawer pulled out


@dataclass(frozen=True)
class _Piece:
    """A kind of furniture: its URDF, its width along the wall and depth from it (m), its front
    in its own frame (a unit vector), and its scene-file entries."""

    urdf: str
    width: float
    depth: float
    front: tuple[float, float]
    entries: dict = field(default_factory=dict)
    # m of floor a door needs beside the piece on its hinge's side (its own +y), where the
    # robot stands while it swings the door out
    hinge_side: float = 0.0


_CABINET = {
    "joints": {"door_joint": 0.0},
    "articulated": {
        "joint": "door_joint",
        "handle": "handle",
        "open": 1.5708,
        "closed": 0.0,
        "open_above": 1.2,
        "closed_below": 0.08,
    },
    "container": {
        "min": [-0.205, -0.38, 0.05],
        "max": [0.225, 0.38, 0.86],
        "surfaces": [{"height": 0.45, "min": [-0.2, -0.37], "max": [0.2, 0.37]}],
    },
}
_SHELF = {
    "container": {
        "min": [-0.38, -0.225, 0.05],
        "max": [0.38, 0.205, 0.86],
        "surfaces": [{"height": 0.45, "min": [-0.37, -0.2], "max": [0.37, 0.2]}],
        "opening": "-y",
    }
}
_DRAWER = {
    "joints": {"drawer_joint": 0.0},
    "articulated": {
        "joint": "drawer_joint",
        "handle": "drawer_handle",
        "open": 0.38,
        "closed": 0.0,
        "open_above": 0.3,
        "closed_below": 0.03,
    },
    "container": {
        "link": "drawer",
        "min": [-0.08, -0.25, 0.39],
        "max": [0.22, 0.25, 0.55],
        "opening": "+z",
    },
}
SUPPORTS = {
    "desk": _Piece(
        "objects/desk.urdf",
        1.2,
        0.6,
        (0.0, -1.0),
        {"support": {"height": 0.74, "min": [-0.6, -0.3], "max": [0.6, 0.3]}},
    ),
    "counter": _Piece(
        "objects/desk.urdf",
        1.2,
        0.6,
        (0.0, -1.0),
        {"support": {"height": 0.74, "min": [-0.6, -0.3], "max": [0.6, 0.3]}},
    ),
    "tea_table": _Piece(
        "objects/tea_table.urdf",
        0.7,
        0.5,
        (0.0, -1.0),
        {"support": {"height": 0.45, "min": [-0.35, -0.25], "max": [0.35, 0.25]}},
    ),
    "side_table": _Piece(
        "objects/tea_table.urdf",
        0.7,
        0.5,
        (0.0, -1.0),
        {"support": {"height": 0.45, "min": [-0.35, -0.25], "max": [0.35, 0.25]}},
    ),
}
CONTAINERS = {
    "cabinet": _Piece("objects/cabinet.urdf", 0.8, 0.45, (1.0, 0.0), _CABINET, hinge_side=1.4),
    "shelf": _Piece("objects/open_shelf.urdf", 0.8, 0.45, (0.0, -1.0), _SHELF),
    "drawer_unit": _Piece("objects/drawer_unit.urdf", 0.6, 0.5, (1.0, 0.0), _DRAWER),
}
# movables: their URDF and scene-file entry; several may share a URDF
CANS = {"urdf": "objects/tea_can.urdf", "movable": {"half_height": 0.06, "radius": 0.04}}
BOXES = {"urdf": "objects/tea_box.urdf", "movable": {"box": [0.14, 0.07, 0.10]}}


@dataclass(frozen=True)
class HouseholdOptions:
    """The ranges a household is drawn from: room sizes (m), how many supports and movables,
    and the chance of each container being in the room."""

    width: tuple[float, float] = (5.5, 7.0)  # m, along x
    depth: tuple[float, float] = (4.5, 6.0)  # m, along y
    supports: tuple[int, int] = (2, 4)
    movables: tuple[int, int] = (1, 4)
    container_chance: float = 0.6
    goal_objects: tuple[int, int] = (2, 4)


@dataclass
class GeneratedHousehold:
    """A generated scene (as a scene file's model) and a rearrangement goal over it."""

    scene: SceneFile
    goal: list[str]

    def write(self, path: Path) -> Path:
        """Write the scene file (YAML) to ``path``; URDFs resolve from the package's robots/."""
        path = Path(path)
        path.write_text(yaml.safe_dump(self.scene.model_dump(exclude_none=True), sort_keys=False))
        return path


def _walls(width: float, depth: float) -> list[tuple[str, np.ndarray, np.ndarray, float]]:
    """(name, start of the inner face, direction along it, length) of each wall, inward to the
    left of the direction (the room is [0, width] x [0, depth])."""
    return [
        ("south", np.array([0.0, 0.0]), np.array([1.0, 0.0]), width),
        ("east", np.array([width, 0.0]), np.array([0.0, 1.0]), depth),
        ("north", np.array([width, depth]), np.array([-1.0, 0.0]), width),
        ("west", np.array([0.0, depth]), np.array([0.0, -1.0]), depth),
    ]


def _place_along_walls(
    pieces: list[tuple[str, _Piece]], width: float, depth: float, rng: np.random.Generator
) -> list[tuple[str, _Piece, np.ndarray, float]] | None:
    """Each piece against a wall, its front to the room: (name, piece, centre, yaw); None if
    they do not fit."""
    walls = _walls(width, depth)
    used = {name: CORNER for name, *_ in walls}  # the next free position along each wall
    out = []
    for name, piece in pieces:
        order = rng.permutation(len(walls))
        for k in order:
            wall, start, along, length = walls[k]
            inward = np.array([-along[1], along[0]])
            yaw = float(
                np.arctan2(inward[1], inward[0]) - np.arctan2(piece.front[1], piece.front[0])
            )
            hinge_after = float(np.array([-np.sin(yaw), np.cos(yaw)]) @ along) > 0
            before = 0.0 if hinge_after else piece.hinge_side
            after = piece.hinge_side if hinge_after else 0.0
            s = used[wall] + before
            if s + piece.width + max(CORNER, after) > length:
                continue
            s += rng.uniform(0.0, min(0.5, length - max(CORNER, after) - piece.width - s))
            centre = (
                start + along * (s + piece.width / 2) + inward * (piece.depth / 2 + WALL_CLEARANCE)
            )
            out.append((name, piece, centre, yaw))
            used[wall] = s + piece.width + max(GAP, after)
            break
        else:
            return None
    return out


def _spots(
    entry: dict, rng: np.random.Generator
) -> tuple[np.ndarray, np.ndarray, str | None] | None:
    """A region for a movable on or in ``entry`` (its frame, m), drawn from the support's top
    and the container's floor and shelves at least ``LOWEST_SPOT`` high: its (x, y, height)
    corner, its (x, y) corner opposite, and the link it is in; None if it has none."""
    out = []
    if "support" in entry:
        s = entry["support"]
        out.append((np.array([*s["min"], s["height"]]), np.array(s["max"]), None))
    if "container" in entry:
        c = entry["container"]
        out.append((np.array(c["min"]), np.array(c["max"][:2]), c.get("link")))
        for shelf in c.get("surfaces", []):
            out.append((np.array([*shelf["min"], shelf["height"]]), np.array(shelf["max"]), None))
    out = [spot for spot in out if spot[0][2] >= LOWEST_SPOT]
    if not out:
        return None
    return out[int(rng.integers(0, len(out)))]


def generate_household(seed: int, options: HouseholdOptions | None = None) -> GeneratedHousehold:
    """The household of ``seed``: a room, its furniture, its movables and a goal (see the
    module's docstring); raises ``RuntimeError`` if no valid layout is found in 50 draws."""
    o = options or HouseholdOptions()
    rng = np.random.default_rng(seed)
    for _ in range(50):
        household = _draw(rng, o)
        if household is not None:
            return household
    raise RuntimeError(f"no valid household for seed {seed} in 50 draws")


def _draw(rng: np.random.Generator, o: HouseholdOptions) -> GeneratedHousehold | None:
    from services.core.scene import build_scene
    from services.sim.interventions import first_overlap
    from services.sim.world import World

    width, depth = rng.uniform(*o.width), rng.uniform(*o.depth)
    n_supports = int(rng.integers(o.supports[0], o.supports[1] + 1))
    supports = [str(n) for n in rng.permutation(list(SUPPORTS))[:n_supports]]
    containers = [n for n in CONTAINERS if rng.random() < o.container_chance]
    pieces = [(n, SUPPORTS[n]) for n in supports] + [(n, CONTAINERS[n]) for n in containers]
    order = rng.permutation(len(pieces))
    placed = _place_along_walls([pieces[k] for k in order], width, depth, rng)
    if placed is None:
        return None
    objects: list[dict] = []
    for name, piece, centre, yaw in placed:
        objects.append(
            {
                "name": name,
                "urdf": piece.urdf,
                "pose": {"xyz": [float(centre[0]), float(centre[1]), 0.0], "rpy": [0.0, 0.0, yaw]},
                **piece.entries,
            }
        )
    holders = {name: (piece, centre, yaw) for name, piece, centre, yaw in placed}
    n_movables = int(rng.integers(o.movables[0], o.movables[1] + 1))
    kinds = ["can", "box"]
    for k in range(n_movables):
        kind = kinds[int(rng.integers(0, 2))]
        entry = CANS if kind == "can" else BOXES
        objects.append(
            {
                "name": f"{'can' if kind == 'can' else 'box'}_{k}",
                "urdf": entry["urdf"],
                "pose": {"xyz": [0.0, 0.0, 0.0]},
                "movable": entry["movable"],
            }
        )
    walls = [
        {"name": "wall_south", "center": [width / 2, -0.05], "length": width + 0.2, "yaw": 0.0},
        {"name": "wall_north", "center": [width / 2, depth + 0.05], "length": width + 0.2},
        {"name": "wall_west", "center": [-0.05, depth / 2], "length": depth + 0.2, "yaw": HALF_PI},
        {
            "name": "wall_east",
            "center": [width + 0.05, depth / 2],
            "length": depth + 0.2,
            "yaw": HALF_PI,
        },
    ]
    spec = {
        "name": f"generated_{int(rng.integers(0, 10**6)):06d}",
        "robot": {
            "base": [width / 2, depth / 2, float(rng.uniform(-np.pi, np.pi))],
            "arm": [0.0, -2.0, 2.2, -1.77, -1.5708, 0.0],
        },
        "bounds": {"min": [0.0, 0.0], "max": [width, depth]},
        "objects": objects,
        "walls": walls,
    }
    scene = build_scene(SceneFile.model_validate(spec))
    world = World(scene, check_contacts=False)
    grids: dict[str | None, object] = {}  # the floor's clearance, by the piece opened
    if not all(_room_to_stand(scene, world, p, grids) for p in placed):
        return None
    where: dict[str, str] = {}
    for obj in [o_ for o_ in objects if "movable" in o_]:
        name = obj["name"]
        for _ in range(40):
            holder = str(rng.choice(list(holders)))
            region = _spots(holders[holder][0].entries, rng)
            if region is None:
                continue
            lo, hi, link = region
            movable = scene.objects[name].movable
            margin = movable.radius + 0.06
            if np.any(hi - lo[:2] < 2 * margin):
                continue
            low, high = lo[:2] + margin, hi - margin
            container = scene.objects[holder].container
            if movable.half_box is not None and container is not None and link is None:
                low, high = _front_of(low, high, container.opening)
            xy = rng.uniform(low, high)
            frame = scene.objects[holder].container_frame(world.poses[holder], world.joints[holder])
            if link is None:
                frame = world.poses[holder]
            position = frame.act(np.array([*xy, lo[2] + movable.half_height]))
            yaw = rng.uniform(-np.pi, np.pi) if movable.half_box is not None else 0.0
            if movable.half_box is not None and container is not None:
                yaw = _box_yaw_in(container.opening, frame, yaw)
            world.poses[name] = _pose(position, yaw)
            world._moved(name)
            if first_overlap(world, name) is None:
                where[name] = holder
                obj["pose"] = {
                    "xyz": [float(v) for v in position],
                    "rpy": [0.0, 0.0, float(yaw)],
                }
                break
        else:
            return None
    goal = _goal(scene, where, rng, o)
    return GeneratedHousehold(SceneFile.model_validate(spec), goal)


def _room_to_stand(
    scene, world, placed: tuple[str, _Piece, np.ndarray, float], grids: dict
) -> bool:
    """Whether the base can stand facing piece ``placed``'s front, its centre ``STAND_RANGE``
    out and anywhere along the piece's width, every base sphere ``STAND_CLEARANCE`` clear of
    the floor's obstacles with the piece's own door or drawer open (the others as in the
    scene); ``grids`` caches the floor's clearance by the piece opened."""
    from services.core.clearance_grid import ClearanceGrid

    name, piece, centre, yaw = placed
    part = scene.objects[name].articulated
    opened = None if part is None else name
    if opened not in grids:
        joints = {k: dict(v) for k, v in world.joints.items()}
        if part is not None:
            joints[name][part.joint] = part.open
        grids[opened] = ClearanceGrid.of_scene(scene, world.poses, joints, cell=0.03)
    grid = grids[opened]
    c, s = np.cos(yaw), np.sin(yaw)
    normal = np.array([[c, -s], [s, c]]) @ np.asarray(piece.front)
    along = np.array([-normal[1], normal[0]])
    front = np.asarray(centre) + normal * piece.depth / 2
    heading = -normal  # the base faces the piece
    turn = np.array([[heading[0], -heading[1]], [heading[1], heading[0]]])
    centres, radii = _base_spheres()
    for out in np.arange(STAND_RANGE[0], STAND_RANGE[1] + 1e-9, 0.05):
        for side in np.linspace(-piece.width / 2, piece.width / 2, 9):
            spheres = front + normal * out + along * side + centres @ turn.T
            gaps = [grid.clearance[grid.index(p)] for p in spheres] - radii
            if gaps.min() >= STAND_CLEARANCE:
                return True
    return False


@cache
def _base_spheres() -> tuple[np.ndarray, np.ndarray]:
    """The robot's base spheres in the plane: centres (n, 2) in the base frame, radii (n,), m."""
    from services.core.robot_model import load_robot

    base = [s for s in load_robot().spheres if s.link == "base_link"]
    return np.array([s.center[:2] for s in base]), np.array([s.radius for s in base])


BOX_YAW_SPREAD = 0.35  # rad a box in a side opening turns off square to it
# m of depth behind the frontmost spot where a box in a side opening may stand: the hand closes
# across it at its centre, so it reaches in half the box's length further than to a can
BOX_FRONT_DEPTH = 0.05


def _front_of(low: np.ndarray, high: np.ndarray, opening: np.ndarray):
    """The spots of [low, high] (m, the holder's frame) within ``BOX_FRONT_DEPTH`` of its
    front, for a container opening at a side along ``opening``; all of them for one open at the
    top."""
    if opens_up(opening):
        return low, high
    low, high = low.copy(), high.copy()
    axis = int(np.argmax(np.abs(opening[:2])))
    if opening[axis] > 0:
        low[axis] = max(low[axis], high[axis] - BOX_FRONT_DEPTH)
    else:
        high[axis] = min(high[axis], low[axis] + BOX_FRONT_DEPTH)
    return low, high


def _box_yaw_in(opening: np.ndarray, frame, draw: float) -> float:
    """The yaw (rad) of a box inside a container opening at ``opening`` (its frame ``frame``)
    from a uniform ``draw`` in [-pi, pi): any yaw in a container open at the top; in one open at
    a side, its long axis out through the opening (within ``BOX_YAW_SPREAD``, either end out),
    so that a hand coming in meets an end face and closes across the short side (the long one
    is wider than a gripper opens)."""
    if opens_up(opening):
        return draw
    out = frame.rotation @ np.asarray(opening, float)
    end = 0.0 if draw < 0.0 else np.pi
    spread = BOX_YAW_SPREAD * (2.0 * abs(draw) / np.pi - 1.0)
    return float(np.arctan2(out[1], out[0]) + end + spread)


def _pose(position: np.ndarray, yaw: float):
    import pinocchio as pin

    return pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, yaw), np.asarray(position, float))


def _goal(scene, where: dict[str, str], rng: np.random.Generator, o: HouseholdOptions) -> list[str]:
    """A rearrangement: 2-4 movables (as many as there are, if fewer) each to another holder,
    and every articulated container opened on the way closed again, half of the time."""
    names = list(where)
    k = min(len(names), int(rng.integers(o.goal_objects[0], o.goal_objects[1] + 1)))
    goal = []
    holders = [n for n, obj in scene.objects.items() if obj.support or obj.container]
    for name in [str(n) for n in rng.permutation(names)[:k]]:
        choices = [h for h in holders if h != where[name]]
        target = str(rng.choice(choices))
        verb = "on" if scene.objects[target].support is not None else "inside"
        goal.append(f"({verb} {name} {target})")
    for name in scene.articulated:
        if scene.objects[name].container is not None and rng.random() < 0.5:
            goal.append(f"(closed {name})")
    return goal
