"""Virtual Kinematic Chain construction (Sec. II-B; Jiao et al., IROS 2021).

One serial pinocchio model: virtual planar base (x, y, theta) -> UR5e -> end effector ->
virtual attachment (a fixed transform from the TCP to the object's attachable link) -> the
object's kinematics. A rigid object adds a fixed body. An articulated object's chain is
inverted so the whole stays serial: handle -> door -> hinge (the inverted joint, value q_O;
a drawer's prismatic rail inverts the same way) -> the object's root body, which the closure
keeps at its world pose.
State: x = [q_B (3), q_M (6), q_O (0 or 1)].
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import StrEnum

import coal
import numpy as np
import pinocchio as pin

from services.core.robot_model import RobotModel
from services.core.scene import SceneObject
from services.motion_planner.kinematics import Kinematics

__all__ = ["Vkc", "VkcKind", "build_vkc"]

WRIST_JOINT = "wrist_3_joint"


class VkcKind(StrEnum):
    """Which chain the VKC is: the robot alone (pick), robot and rigid object (place), or robot and
    the inverted chain of an articulated object (place)."""

    robot = "robot"  # pick: the robot alone, reaching for the attachable link
    rigid = "rigid"  # place of a rigid object: the object rides on the attachment
    articulated = "articulated"  # place of an articulated object: its chain, inverted


@dataclass
class Vkc:
    """The chain, its collision geometry, and the frames the planner's terms use."""

    kind: VkcKind
    model: pin.Model
    geom: pin.GeometryModel
    tcp_frame: int
    object_name: str | None = None
    object_frame: int | None = None  # rigid: the object; articulated: the object's root body
    handle_frame: int | None = None
    closure_target: pin.SE3 | None = None  # articulated: the root body's world pose
    object_joint: str | None = None
    grasp: pin.SE3 | None = None  # rigid: the object's pose in the TCP frame
    robot_geoms: list[int] = field(default_factory=list)
    object_geoms: dict[int, str] = field(default_factory=dict)  # geom id -> object link
    base_sphere_geoms: list[int] = field(default_factory=list)

    def __post_init__(self) -> None:
        # written only by ``kinematics``, so that a Kinematics can tell when it is stale
        self.kinematics_data = self.model.createData()
        self.geom_data = pin.GeometryData(self.geom)
        self.current_kinematics: Kinematics | None = None
        self.ik_data = self.model.createData()  # the scratch data of IK solves

    def kinematics(self, x: np.ndarray, jacobians: bool = False) -> Kinematics:
        """Forward kinematics at ``x``: frame and geometry placements, and the joint Jacobians
        if ``jacobians``. Any Kinematics computed before is stale from now on."""
        model, data = self.model, self.kinematics_data
        if jacobians:
            pin.computeJointJacobians(model, data, x)
            pin.updateFramePlacements(model, data)
        else:
            pin.framesForwardKinematics(model, data, x)
        pin.updateGeometryPlacements(model, data, self.geom, self.geom_data)
        self.current_kinematics = Kinematics(self, np.array(x, float), jacobians)
        return self.current_kinematics

    @property
    def nq(self) -> int:
        """Coordinates of the chain's state: the robot's 9 and the object's joints."""
        return self.model.nq

    @property
    def velocity_limit(self) -> np.ndarray:
        """Speed limits of the chain's coordinates (m/s, rad/s), as the URDFs give them."""
        return self.model.velocityLimit

    @property
    def lower(self) -> np.ndarray:
        """Lower position limits of the chain's coordinates (m, rad)."""
        return self.model.lowerPositionLimit

    @property
    def upper(self) -> np.ndarray:
        """Upper position limits of the chain's coordinates (m, rad)."""
        return self.model.upperPositionLimit

    def frame_pose(self, x: np.ndarray, frame: int) -> pin.SE3:
        """The world pose of ``frame`` at state ``x``."""
        return self.kinematics(x).frame_pose(frame)

    def link_name(self, geom_id: int) -> str:
        """The name of the link that carries collision geometry ``geom_id``."""
        obj = self.geom.geometryObjects[geom_id]
        return self.model.frames[obj.parentFrame].name


def _robot_part(robot: RobotModel) -> tuple[pin.Model, pin.GeometryModel, list[int]]:
    """The robot's model with its base spheres added as collision geometry."""
    model = robot.model.copy()
    geom = robot.geom.copy()
    spheres = []
    for k, sphere in enumerate(robot.spheres):
        if sphere.link != "base_link":
            continue
        frame = model.frames[sphere.frame_id]
        placement = frame.placement * pin.SE3(np.eye(3), np.array(sphere.center))
        obj = pin.GeometryObject(
            f"base_sphere_{k}",
            frame.parentJoint,
            sphere.frame_id,
            placement,
            coal.Sphere(sphere.radius),
        )
        spheres.append(geom.addGeometryObject(obj))
    return model, geom, spheres


def _add_body_frame(model: pin.Model, name: str, joint: int, placement: pin.SE3) -> int:
    return model.addFrame(pin.Frame(name, joint, 0, placement, pin.FrameType.OP_FRAME))


def _add_object_geometry(
    vkc_geom: pin.GeometryModel,
    obj: SceneObject,
    links: dict[str, tuple[int, int, pin.SE3]],
    out: dict[int, str],
) -> None:
    """Copy the object's geometry of ``links`` (name -> joint, frame, link placement)."""
    for g in obj.geom.geometryObjects:
        link = obj.model.frames[g.parentFrame].name
        if link not in links:
            continue
        joint, frame, link_placement = links[link]
        placement = link_placement * obj.model.frames[g.parentFrame].placement.inverse()
        placement = placement * g.placement
        gid = vkc_geom.addGeometryObject(
            pin.GeometryObject(f"{obj.name}/{g.name}", joint, frame, placement, g.geometry)
        )
        out[gid] = link


def build_vkc(
    robot: RobotModel,
    obj: SceneObject | None = None,
    grasp: pin.SE3 | None = None,
    object_pose: pin.SE3 | None = None,
    riders: list[tuple[SceneObject, pin.SE3]] = (),  # type: ignore[assignment]
) -> Vkc:
    """The VKC for an action.

    - no object: the robot alone (pick);
    - a rigid ``obj`` with ``grasp`` = the object's pose in the TCP frame (place);
    - an articulated ``obj`` with ``grasp`` = the handle's pose in the TCP frame and
      ``object_pose`` = its root's world pose (place: open or close); ``riders``: the objects
      that move with its door link (what stands in a drawer), each with its pose in that link.
    """
    model, geom, spheres = _robot_part(robot)
    robot_geoms = list(range(len(geom.geometryObjects)))
    tcp = model.getFrameId("gripper_tcp")
    if obj is None:
        return Vkc(
            VkcKind.robot, model, geom, tcp, robot_geoms=robot_geoms, base_sphere_geoms=spheres
        )
    assert grasp is not None
    wrist = model.getJointId(WRIST_JOINT)
    tcp_in_wrist = model.frames[tcp].placement
    object_geoms: dict[int, str] = {}
    if obj.articulated is None:
        placement = tcp_in_wrist * grasp
        frame = _add_body_frame(model, f"{obj.name}/{obj.name}", wrist, placement)
        # the URDF's own link name: two cans may share one URDF
        _add_object_geometry(geom, obj, {obj.root_link: (wrist, frame, placement)}, object_geoms)
        return Vkc(
            VkcKind.rigid,
            model,
            geom,
            tcp,
            obj.name,
            frame,
            grasp=grasp.copy(),
            robot_geoms=robot_geoms,
            object_geoms=object_geoms,
            base_sphere_geoms=spheres,
        )

    spec = obj.articulated
    omodel = obj.model
    hinge = omodel.getJointId(spec.joint)
    if omodel.parents[hinge] != 0:
        raise ValueError(f"{obj.name}: the door joint must hang from the root")
    handle_f = omodel.getFrameId(spec.handle)
    if omodel.frames[handle_f].parentJoint != hinge:
        raise ValueError(f"{obj.name}: the handle must be rigid on the door")
    door_link = obj.moving_body
    root_link = omodel.frames[1].name
    # handle and door ride on the wrist, behind the virtual attachment
    handle_in_wrist = tcp_in_wrist * grasp
    handle_in_door = omodel.frames[handle_f].placement  # in the hinge joint's frame
    door_in_wrist = handle_in_wrist * handle_in_door.inverse()
    handle_frame = _add_body_frame(model, f"{obj.name}/{spec.handle}", wrist, handle_in_wrist)
    door_frame = _add_body_frame(model, f"{obj.name}/{door_link}", wrist, door_in_wrist)
    # the inverted joint: same axis, opposite sense, so its value is the object's q_O (a
    # door's hinge turns, a drawer's rail slides)
    axis, prismatic = obj.joint_axis(spec.joint)
    joint_model = (
        pin.JointModelPrismaticUnaligned(-axis)
        if prismatic
        else pin.JointModelRevoluteUnaligned(-axis)
    )
    inverted = model.addJoint(wrist, joint_model, door_in_wrist, f"{obj.name}/{spec.joint}")
    lo, hi = obj.joint_limits(spec.joint)
    model.lowerPositionLimit[-1], model.upperPositionLimit[-1] = lo, hi
    model.velocityLimit[-1] = omodel.velocityLimit[omodel.joints[hinge].idx_v]
    model.appendBodyToJoint(inverted, pin.Inertia.Zero(), pin.SE3.Identity())
    root_in_joint = omodel.jointPlacements[hinge].inverse()
    root_frame = _add_body_frame(model, f"{obj.name}/{root_link}", inverted, root_in_joint)
    _add_object_geometry(
        geom,
        obj,
        {
            spec.handle: (wrist, handle_frame, handle_in_wrist),
            door_link: (wrist, door_frame, door_in_wrist),
        },
        object_geoms,
    )
    for rider, in_door in riders:
        placement = door_in_wrist * in_door
        frame = _add_body_frame(model, f"{rider.name}/{rider.name}", wrist, placement)
        _add_object_geometry(
            geom, rider, {rider.root_link: (wrist, frame, placement)}, object_geoms
        )
    return Vkc(
        VkcKind.articulated,
        model,
        geom,
        tcp,
        obj.name,
        root_frame,
        handle_frame,
        closure_target=object_pose.copy() if object_pose is not None else obj.pose.copy(),
        object_joint=spec.joint,
        robot_geoms=robot_geoms,
        object_geoms=object_geoms,
        base_sphere_geoms=spheres,
    )
