"""Scenes: which objects stand where, what they afford, and their collision geometry.

A scene file (``robots/scenes/<name>.yaml``, documented in the README) places object URDFs in a
room and says what each affords: an articulated joint with a handle, a container volume, a
support surface, or being movable. This module loads it into pinocchio models and coal shapes;
it holds no mutable world state (the simulator does).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import coal
import numpy as np
import pinocchio as pin

from schemas.limits import MAX_JOINTS, MAX_OBJECTS
from services.core.robot_model import ROBOTS_DIR
from services.core.scene_file import ObjectEntry, SceneFile, SceneFileError, read_scene_file
from services.core.se3 import planar_se3, rpy_se3

_AXES = {  # the suffix of a joint model aligned with an axis of its frame
    "RX": np.array([1.0, 0.0, 0.0]),
    "RY": np.array([0.0, 1.0, 0.0]),
    "RZ": np.array([0.0, 0.0, 1.0]),
    "PX": np.array([1.0, 0.0, 0.0]),
    "PY": np.array([0.0, 1.0, 0.0]),
    "PZ": np.array([0.0, 0.0, 1.0]),
}

__all__ = [
    "Articulation",
    "CollisionShape",
    "Container",
    "Movable",
    "Scene",
    "SceneError",
    "SceneObject",
    "Support",
    "Surface",
    "Wall",
    "build_scene",
    "load_scene",
]

WALL_THICKNESS = 0.1
WALL_HEIGHT = 2.5


OPENINGS = {  # a container's opening side (scene file) as a unit vector in the object frame
    "+x": np.array([1.0, 0.0, 0.0]),
    "-x": np.array([-1.0, 0.0, 0.0]),
    "+y": np.array([0.0, 1.0, 0.0]),
    "-y": np.array([0.0, -1.0, 0.0]),
    "+z": np.array([0.0, 0.0, 1.0]),  # open at the top: a drawer, a bin
}


class SceneError(ValueError):
    """A scene file is malformed or names something that does not exist (the message names
    the file and the key)."""


@dataclass(frozen=True)
class Articulation:
    """An articulated part: its joint, the link the gripper takes, the joint's values ``open``
    and ``closed`` name and the facts' thresholds (rad for a door, m for a drawer), and whether
    the joint slides (``prismatic``, a drawer) or turns (a door)."""

    joint: str
    handle: str
    open: float
    closed: float
    open_above: float
    closed_below: float
    prismatic: bool = False


@dataclass(frozen=True)
class Surface:
    """A shelf inside a container at ``height`` (object frame, m) over [min, max] in x, y."""

    height: float
    min: np.ndarray
    max: np.ndarray


@dataclass(frozen=True)
class Container:
    """Interior volume (object frame, m), the shelves inside it (the floor not included), and
    ``opening``: the unit vector (object frame) its open side faces. ``link``: the link whose
    frame all of it is in (a drawer's box, which slides out with what it holds), None for the
    object's own frame."""

    min: np.ndarray
    max: np.ndarray
    surfaces: tuple[Surface, ...] = ()
    opening: np.ndarray = field(default_factory=lambda: np.array([1.0, 0.0, 0.0]))
    link: str | None = None

    @property
    def surface_heights(self) -> tuple[float, ...]:
        """The shelves' heights (object frame, m)."""
        return tuple(s.height for s in self.surfaces)


@dataclass(frozen=True)
class Support:
    """Top surface at ``height`` (object frame, m) over the footprint [min, max] in x, y."""

    height: float
    min: np.ndarray
    max: np.ndarray


@dataclass(frozen=True)
class Movable:
    """An upright movable object: half its height and the radius of its footprint (m; for a box,
    its half-diagonal), and a box's half sizes along its x, y, z (None for a cylinder)."""

    half_height: float
    radius: float
    half_box: np.ndarray | None = None

    @classmethod
    def box(cls, sizes: list[float]) -> Movable:
        half = np.asarray(sizes, float) / 2
        return cls(float(half[2]), float(np.hypot(half[0], half[1])), half)


@dataclass(frozen=True)
class CollisionShape:
    """One coal shape at a world placement. ``owner`` is the object, ``link`` its link."""

    owner: str
    link: str
    name: str
    shape: coal.CollisionGeometry
    placement: pin.SE3


@dataclass
class SceneObject:
    name: str
    urdf: Path
    pose: pin.SE3
    joints: dict[str, float]
    model: pin.Model
    geom: pin.GeometryModel
    articulated: Articulation | None = None
    container: Container | None = None
    support: Support | None = None
    movable: Movable | None = None
    data: pin.Data = field(init=False, repr=False)
    geom_data: pin.GeometryData = field(init=False, repr=False)

    def __post_init__(self) -> None:
        self.data = self.model.createData()
        self.geom_data = pin.GeometryData(self.geom)
        for joint in self.joints:
            if not self.model.existJointName(joint):
                raise SceneError(f"{self.name}: no joint {joint!r} in {self.urdf.name}")

    @property
    def joint_names(self) -> list[str]:
        return list(self.model.names)[1:]

    def joint_axis(self, joint: str) -> tuple[np.ndarray, bool]:
        """The axis of ``joint`` in its own frame (a unit vector), and whether the joint is
        prismatic (it slides along the axis, a drawer) rather than revolute (a door)."""
        jmodel = self.model.joints[self.model.getJointId(joint)]
        short = jmodel.shortname()
        kind = short.removeprefix("JointModel")
        prismatic = kind in ("PX", "PY", "PZ") or kind.startswith("Prismatic")
        revolute = kind in ("RX", "RY", "RZ", "RUBX", "RUBY", "RUBZ") or kind.startswith("Revolute")
        if not (prismatic or revolute):
            raise SceneError(f"{self.name}.{joint}: a door turns and a drawer slides ({short})")
        for suffix, axis in _AXES.items():
            if short.endswith(suffix):
                return axis.copy(), prismatic
        axis = np.asarray(jmodel.extract().axis, dtype=float)
        return axis / np.linalg.norm(axis), prismatic

    def joint_limits(self, joint: str) -> tuple[float, float]:
        jid = self.model.getJointId(joint)
        idx = self.model.joints[jid].idx_q
        return float(self.model.lowerPositionLimit[idx]), float(self.model.upperPositionLimit[idx])

    def q_of(self, joints: dict[str, float] | None = None) -> np.ndarray:
        q = pin.neutral(self.model)
        for name, value in (joints if joints is not None else self.joints).items():
            q[self.model.joints[self.model.getJointId(name)].idx_q] = value
        return q

    @property
    def affordances(self) -> list[str]:
        """What the object affords, of movable, support, container and articulated."""
        kinds = ("movable", "support", "container", "articulated")
        return [k for k in kinds if getattr(self, k) is not None]

    @property
    def root_link(self) -> str:
        """The URDF's root body (the object's frame)."""
        return next(
            f.name for f in self.model.frames if f.type == pin.FrameType.BODY and f.parentJoint == 0
        )

    def link_pose(self, link: str, pose: pin.SE3, joints: dict[str, float]) -> pin.SE3:
        """World pose of ``link`` with the object's root at ``pose`` (m, rad); the object's own
        name names its root body (two cans may share one URDF, and its link's name)."""
        if not self.model.existFrame(link):
            if link != self.name:
                raise SceneError(f"{self.name} has no link {link!r}")
            link = self.root_link
        pin.framesForwardKinematics(self.model, self.data, self.q_of(joints))
        return pose * self.data.oMf[self.model.getFrameId(link)]

    def moving_links(self) -> set[str]:
        """The links the articulated joint moves (its subtree: a door and its handle, a drawer);
        empty for an object that is not articulated."""
        if self.articulated is None:
            return set()
        subtree = set(self.model.subtrees[self.model.getJointId(self.articulated.joint)])
        return {f.name for f in self.model.frames if f.parentJoint in subtree}

    @property
    def moving_body(self) -> str:
        """The body the articulated joint moves directly (the door, the drawer's box), in the
        joint's own frame; raises SceneError for an object that is not articulated."""
        if self.articulated is None:
            raise SceneError(f"{self.name} is not articulated")
        joint = self.model.getJointId(self.articulated.joint)
        return next(
            f.name
            for f in self.model.frames
            if f.parentJoint == joint and f.type == pin.FrameType.BODY and f.placement.isIdentity()
        )

    def contains(self, point: np.ndarray, pose: pin.SE3, joints: dict[str, float]) -> bool:
        """Whether the world ``point`` (m) lies in the container's volume, the object's root at
        ``pose`` with ``joints`` (a drawer's volume slides with it); False for an object that
        is no container."""
        if self.container is None:
            return False
        local = self.container_frame(pose, joints).actInv(np.asarray(point, dtype=float))
        return bool(np.all(local >= self.container.min) and np.all(local <= self.container.max))

    def container_frame(self, pose: pin.SE3, joints: dict[str, float]) -> pin.SE3:
        """World pose of the frame the container's volume and shelves are given in, the object's
        root at ``pose`` with ``joints`` (a drawer's box moves with its joint)."""
        if self.container is None or self.container.link is None:
            return pose
        return self.link_pose(self.container.link, pose, joints)

    def shapes(self, pose: pin.SE3, joints: dict[str, float]) -> list[CollisionShape]:
        pin.updateGeometryPlacements(
            self.model, self.data, self.geom, self.geom_data, self.q_of(joints)
        )
        out = []
        for i, obj in enumerate(self.geom.geometryObjects):
            link = self.model.frames[obj.parentFrame].name
            out.append(
                CollisionShape(
                    self.name, link, obj.name, obj.geometry, pose * self.geom_data.oMg[i]
                )
            )
        return out


@dataclass(frozen=True)
class Wall:
    name: str
    center: tuple[float, float]
    length: float
    yaw: float

    def shape(self) -> CollisionShape:
        box = coal.Box(self.length, WALL_THICKNESS, WALL_HEIGHT)
        placement = planar_se3(self.center[0], self.center[1], self.yaw, WALL_HEIGHT / 2)
        return CollisionShape("walls", self.name, self.name, box, placement)

    def plane(self, inside: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The wall's face towards ``inside`` (a point in the room): (point, unit normal)."""
        normal = np.array([-np.sin(self.yaw), np.cos(self.yaw)])
        center = np.array(self.center)
        if normal @ (inside - center) < 0:
            normal = -normal
        return center + normal * WALL_THICKNESS / 2, normal


@dataclass
class RobotSpec:
    urdf: Path
    spheres: Path
    base: np.ndarray
    arm: np.ndarray


@dataclass
class Scene:
    name: str
    path: Path
    robot: RobotSpec
    bounds_min: np.ndarray
    bounds_max: np.ndarray
    objects: dict[str, SceneObject]
    walls: list[Wall]

    def object(self, name: str) -> SceneObject:
        try:
            return self.objects[name]
        except KeyError:
            raise SceneError(
                f"unknown object {name!r}; the scene {self.name!r} has {sorted(self.objects)}"
            ) from None

    @property
    def movables(self) -> list[str]:
        return [n for n, o in self.objects.items() if o.movable]

    @property
    def articulated(self) -> list[str]:
        return [n for n, o in self.objects.items() if o.articulated]

    @property
    def room_center(self) -> np.ndarray:
        return (self.bounds_min + self.bounds_max) / 2

    def static_shapes(self) -> list[CollisionShape]:
        return [w.shape() for w in self.walls]


def _resolve(relative: str, scene_dir: Path, what: str) -> Path:
    """A file named in a scene: relative to the scene file's folder, else to ``robots/``."""
    for base in (scene_dir, ROBOTS_DIR):
        path = (base / relative).resolve()
        if path.exists():
            return path
    raise SceneError(
        f"{what}: no file {relative!r} beside the scene ({scene_dir}) or in {ROBOTS_DIR}"
    )


def _object(entry: ObjectEntry, scene_dir: Path) -> SceneObject:
    name = entry.name
    urdf = _resolve(entry.urdf, scene_dir, f"{name}.urdf")
    try:
        model = pin.buildModelFromUrdf(str(urdf))
        geom = pin.buildGeomFromUrdf(model, str(urdf), pin.GeometryType.COLLISION)
    except (RuntimeError, ValueError) as err:
        raise SceneError(f"{name}.urdf: {urdf} does not load: {err}") from None
    obj = SceneObject(
        name=name,
        urdf=urdf,
        pose=rpy_se3(entry.pose.xyz, entry.pose.rpy),
        joints=dict(entry.joints),
        model=model,
        geom=geom,
    )
    for joint in entry.joints:
        if joint not in obj.joint_names:
            raise SceneError(f"{name}.joints: no joint {joint!r} in {urdf.name}")
    if (a := entry.articulated) is not None:
        if a.joint not in obj.joint_names:
            raise SceneError(f"{name}.articulated.joint: no joint {a.joint!r} in {urdf.name}")
        if not model.existFrame(a.handle):
            raise SceneError(f"{name}.articulated.handle: no link {a.handle!r} in {urdf.name}")
        try:
            _, prismatic = obj.joint_axis(a.joint)
        except SceneError as err:
            raise SceneError(f"{name}.articulated.joint: {err}") from None
        obj.articulated = Articulation(
            a.joint, a.handle, a.open, a.closed, a.open_above, a.closed_below, prismatic
        )
        obj.joints.setdefault(a.joint, a.closed)
    if (c := entry.container) is not None:
        lo, hi = np.array(c.min), np.array(c.max)
        obj.container = Container(
            lo,
            hi,
            tuple(
                Surface(
                    s.height,
                    np.array(s.min) if s.min is not None else lo[:2],
                    np.array(s.max) if s.max is not None else hi[:2],
                )
                for s in c.surfaces
            ),
            OPENINGS[c.opening].copy(),
            c.link,
        )
        if c.link is not None and not model.existFrame(c.link):
            raise SceneError(f"{name}.container.link: no link {c.link!r} in {urdf.name}")
    if (sp := entry.support) is not None:
        obj.support = Support(sp.height, np.array(sp.min), np.array(sp.max))
    if (m := entry.movable) is not None:
        obj.movable = Movable.box(m.box) if m.box is not None else Movable(m.half_height, m.radius)
    return obj


def load_scene(scene: str | Path) -> Scene:
    """Load ``robots/scenes/<scene>.yaml`` (or a path to a scene file).

    Raises :class:`SceneError` naming the file and what is wrong: every key that does not
    validate (``services.core.scene_file``), an unknown joint or link, a URDF that is not there
    or does not load."""
    path = Path(scene)
    if not path.suffix:
        path = ROBOTS_DIR / "scenes" / f"{scene}.yaml"
    if not path.exists():
        available = sorted(p.stem for p in (ROBOTS_DIR / "scenes").glob("*.yaml"))
        raise SceneError(f"no scene {str(scene)!r}; available: {available}")
    try:
        spec = read_scene_file(path)
    except SceneFileError as err:
        raise SceneError(str(err)) from None
    try:
        return _scene(spec, path)
    except SceneError as err:
        raise SceneError(f"{path}: {err}") from None


def build_scene(spec: SceneFile, path: Path | None = None) -> Scene:
    """The scene of a validated scene file's model (e.g. a generated household); files it names
    resolve beside ``path`` (default: the package's ``robots/scenes/<name>.yaml``), else in
    ``robots/``. Raises :class:`SceneError` as :func:`load_scene` does."""
    return _scene(spec, path or ROBOTS_DIR / "scenes" / f"{spec.name}.yaml")


def _scene(spec: SceneFile, path: Path) -> Scene:
    scene_dir = path.resolve().parent
    objects = {}
    for entry in spec.objects:
        obj = _object(entry, scene_dir)
        if len(obj.joints) > MAX_JOINTS:
            raise SceneError(f"{obj.name}: {len(obj.joints)} joints, at most {MAX_JOINTS}")
        objects[obj.name] = obj
    if len(objects) > MAX_OBJECTS:  # every world state carries them all
        raise SceneError(f"{len(objects)} objects, at most {MAX_OBJECTS}")
    walls = [Wall(w.name, (w.center[0], w.center[1]), w.length, w.yaw) for w in spec.walls]
    robot = spec.robot
    return Scene(
        name=spec.name,
        path=path,
        robot=RobotSpec(
            _resolve(robot.urdf, scene_dir, "robot.urdf"),
            _resolve(robot.spheres, scene_dir, "robot.spheres"),
            np.array(robot.base),
            np.array(robot.arm),
        ),
        bounds_min=np.array(spec.bounds.min),
        bounds_max=np.array(spec.bounds.max),
        objects=objects,
        walls=walls,
    )
