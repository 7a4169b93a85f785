"""The 9-DoF robot as a pinocchio model: a virtual planar base (x, y, theta) + the URDF.

The URDF describes the robot from ``base_footprint`` up; the planar base motion is three
virtual joints (prismatic x, prismatic y, revolute z) appended in front of it, as the VKC of
Sec. II-B prescribes. Configuration order: ``[base_x, base_y, base_theta, 6 arm joints]``.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np
import pinocchio as pin
import yaml

from services.assets import robots_dir

__all__ = [
    "ARM_DOF",
    "ARM_JOINTS",
    "BASE_DOF",
    "BASE_JOINTS",
    "ROBOTS_DIR",
    "ROBOT_DOF",
    "RobotModel",
    "Sphere",
    "load_robot",
]

BASE_DOF = 3  # the virtual planar base: x, y, theta
ARM_DOF = 6  # the UR5e's joints
ROBOT_DOF = BASE_DOF + ARM_DOF  # z = [q_B, q_M]; an object's joints follow in a VKC state

ROBOTS_DIR = robots_dir()
BASE_JOINTS = ("base_x", "base_y", "base_theta")
ARM_JOINTS = (
    "shoulder_pan_joint",
    "shoulder_lift_joint",
    "elbow_joint",
    "wrist_1_joint",
    "wrist_2_joint",
    "wrist_3_joint",
)
TCP_FRAME = "gripper_tcp"
BASE_RANGE = 50.0  # m: the virtual base's prismatic limits, far outside any scene
THETA_RANGE = 4 * np.pi  # rad: the heading is unwrapped; this bounds it for pinocchio


@dataclass(frozen=True)
class Sphere:
    """A collision sphere: centre in ``link``'s frame (m), radius (m)."""

    link: str
    center: tuple[float, float, float]
    radius: float
    frame_id: int


def _planar_base() -> tuple[pin.Model, int]:
    model = pin.Model()
    model.name = "virtual_planar_base"
    inertia = pin.Inertia.Zero()
    parent = 0
    for name, joint in zip(
        BASE_JOINTS, (pin.JointModelPX(), pin.JointModelPY(), pin.JointModelRZ()), strict=True
    ):
        parent = model.addJoint(parent, joint, pin.SE3.Identity(), name)
        model.appendBodyToJoint(parent, inertia, pin.SE3.Identity())
    frame = model.addFrame(
        pin.Frame("virtual_base", parent, 0, pin.SE3.Identity(), pin.FrameType.OP_FRAME)
    )
    model.lowerPositionLimit[:] = [-BASE_RANGE, -BASE_RANGE, -THETA_RANGE]
    model.upperPositionLimit[:] = [BASE_RANGE, BASE_RANGE, THETA_RANGE]
    return model, frame


class RobotModel:
    """Pinocchio model, collision geometry (coal, through pinocchio) and spheres of the robot."""

    def __init__(self, urdf: Path, spheres: Path | None = None) -> None:
        self.urdf = Path(urdf)
        arm_model = pin.buildModelFromUrdf(str(self.urdf))
        arm_geom = pin.buildGeomFromUrdf(arm_model, str(self.urdf), pin.GeometryType.COLLISION)
        base, frame = _planar_base()
        self.model, self.geom = pin.appendModel(
            base, arm_model, pin.GeometryModel(), arm_geom, frame, pin.SE3.Identity()
        )
        self.data = self.model.createData()
        self.geom_data = pin.GeometryData(self.geom)
        names = list(self.model.names)[1:]
        expected = list(BASE_JOINTS + ARM_JOINTS)
        if names != expected:
            raise ValueError(f"{self.urdf}: joints {names}, expected {expected}")
        self.nq = self.model.nq
        self.tcp_frame = self.model.getFrameId(TCP_FRAME)
        self.spheres: tuple[Sphere, ...] = ()
        if spheres is not None:
            self.spheres = self._load_spheres(Path(spheres))

    def _load_spheres(self, path: Path) -> tuple[Sphere, ...]:
        spec = yaml.safe_load(path.read_text())
        out = []
        for item in spec["spheres"]:
            link = item["link"]
            if not self.model.existFrame(link):
                raise ValueError(f"{path}: sphere on unknown link {link!r}")
            out.append(
                Sphere(
                    link,
                    tuple(map(float, item["center"])),
                    float(item["radius"]),
                    self.model.getFrameId(link),
                )
            )
        return tuple(out)

    # --- configuration helpers -----------------------------------------------------------
    @staticmethod
    def q_of(base: np.ndarray | list[float], arm: np.ndarray | list[float]) -> np.ndarray:
        return np.concatenate([np.asarray(base, float), np.asarray(arm, float)])

    @cached_property
    def lower(self) -> np.ndarray:
        return self.model.lowerPositionLimit.copy()

    @cached_property
    def upper(self) -> np.ndarray:
        return self.model.upperPositionLimit.copy()

    @cached_property
    def arm_velocity_limits(self) -> np.ndarray:
        """The URDF's (hardware) joint speed limits of the arm (rad/s)."""
        return self.model.velocityLimit[3:].copy()

    # --- kinematics ----------------------------------------------------------------------
    def forward(self, q: np.ndarray) -> pin.Data:
        pin.framesForwardKinematics(self.model, self.data, q)
        return self.data

    def frame_pose(self, q: np.ndarray, frame: str | int) -> pin.SE3:
        fid = frame if isinstance(frame, int) else self.model.getFrameId(frame)
        self.forward(q)
        return self.data.oMf[fid].copy()

    def tcp_pose(self, q: np.ndarray) -> pin.SE3:
        return self.frame_pose(q, self.tcp_frame)

    def sphere_centers(self, q: np.ndarray) -> np.ndarray:
        """World positions (n, 3) of the collision spheres' centres at ``q``."""
        self.forward(q)
        return np.array([self.data.oMf[s.frame_id].act(np.array(s.center)) for s in self.spheres])

    @cached_property
    def sphere_radii(self) -> np.ndarray:
        return np.array([s.radius for s in self.spheres])

    def update_geometry(self, q: np.ndarray) -> pin.GeometryData:
        pin.updateGeometryPlacements(self.model, self.data, self.geom, self.geom_data, q)
        return self.geom_data


def load_robot(
    urdf: str | Path = "ridgeback_ur5e.urdf",
    spheres: str | Path | None = "ridgeback_ur5e_spheres.yaml",
) -> RobotModel:
    """Load the robot; relative paths are under ``robots/``."""
    urdf_path = Path(urdf) if Path(urdf).is_absolute() else ROBOTS_DIR / urdf
    sphere_path = None
    if spheres is not None:
        sphere_path = Path(spheres) if Path(spheres).is_absolute() else ROBOTS_DIR / spheres
    return RobotModel(urdf_path, sphere_path)
