"""The simulated world: robot, objects, doors, what the gripper holds, pedestrians.

A pure core: no bus, no clock. ``World.step(dt)`` integrates the held velocity command
(Eq. 1 for the base, joint velocities for the arm), moves what the gripper holds and the
pedestrians, and reports clamping and contacts.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin

from schemas import GroundTruth, ObjectState, PedestrianState, Pose, RobotState
from services.core.robot_model import RobotModel, load_robot
from services.core.scene import CollisionShape, Scene, SceneObject
from services.core.se3 import se3_to_pose_lists
from services.core.table1 import TABLE_I
from services.sim.attachments import Attachment, joint_value_for, settle_height
from services.sim.contacts import ContactChecker, ContactPair
from services.sim.kinematics import CommandLimits, clamp_command, integrate_base, ramp_towards
from services.sim.pedestrians import Pedestrian

__all__ = ["Refused", "StepReport", "World"]

SLIP_DISTANCE = 0.05  # m: a held handle farther than this from the gripper has slipped out


class Refused(ValueError):
    """The world refuses a request; the message says why."""

    def __init__(self, reason: str, distance: float | None = None) -> None:
        super().__init__(reason)
        self.reason = reason
        self.distance = distance


@dataclass
class StepReport:
    clamped: list[str] = field(default_factory=list)
    contacts: list[ContactPair] = field(default_factory=list)
    min_distance: float = float("inf")
    events: list[str] = field(default_factory=list)


class World:
    """Mutable world state over a static :class:`Scene`."""

    def __init__(
        self,
        scene: Scene,
        robot: RobotModel | None = None,
        limits: CommandLimits | None = None,
        place_linear_limit: float = TABLE_I.linear_place,
        check_contacts: bool = True,
    ) -> None:
        self.scene = scene
        self.robot = robot or load_robot(scene.robot.urdf, scene.robot.spheres)
        self.limits = limits or CommandLimits()
        self.place_limits = dataclasses.replace(self.limits, linear=place_linear_limit)
        self.check_contacts = check_contacts
        self.contacts = ContactChecker(self.robot)
        self.time = 0.0
        self.step_index = 0
        self.epoch = 0  # the simulator's run within a stack: a resume from a checkpoint adds 1
        self.base = scene.robot.base.copy()
        self.arm = scene.robot.arm.copy()
        self.base_cmd = np.zeros(3)  # the command held, as received
        self.arm_cmd = np.zeros(6)
        self.base_velocity = np.zeros(3)  # what the drives do: the command, ramped and clamped
        self.arm_velocity = np.zeros(6)
        self.poses: dict[str, pin.SE3] = {n: o.pose.copy() for n, o in scene.objects.items()}
        self.joints: dict[str, dict[str, float]] = {
            n: dict(o.joints) for n, o in scene.objects.items()
        }
        self.pedestrians: dict[str, Pedestrian] = {}
        self.attachment: Attachment | None = None
        self._static = scene.static_shapes()
        self._shape_cache: dict[str, list[CollisionShape]] = {}

    # --- queries -------------------------------------------------------------------------
    @property
    def q(self) -> np.ndarray:
        return np.concatenate([self.base, self.arm])

    def tcp(self) -> pin.SE3:
        return self.robot.tcp_pose(self.q)

    def object(self, name: str) -> SceneObject:
        if name not in self.scene.objects:
            raise Refused(f"unknown object {name!r}; known: {sorted(self.scene.objects)}")
        return self.scene.objects[name]

    def link_pose(self, name: str, link: str) -> pin.SE3:
        return self.object(name).link_pose(link, self.poses[name], self.joints[name])

    def shapes(self, exclude: str | None = None) -> list[CollisionShape]:
        """Every scene shape in the world (walls included), optionally without one object."""
        out = list(self._static)
        for name, obj in self.scene.objects.items():
            if name == exclude:
                continue
            if name not in self._shape_cache:
                self._shape_cache[name] = obj.shapes(self.poses[name], self.joints[name])
            out.extend(self._shape_cache[name])
        return out

    def _moved(self, name: str) -> None:
        self._shape_cache.pop(name, None)

    def set_joint(self, name: str, joint: str, value: float) -> None:
        """Set ``name``'s ``joint`` (rad or m); what stands in a container that moves with the
        joint (a drawer's box) moves with it."""
        obj = self.object(name)
        before = obj.container_frame(self.poses[name], self.joints[name])
        carried = [o for o in self.scene.movables if self._rides(o, name)]
        self.joints[name][joint] = float(value)
        self._moved(name)
        if carried:
            after = obj.container_frame(self.poses[name], self.joints[name])
            for other in carried:
                self.poses[other] = after * before.actInv(self.poses[other])
                self._moved(other)

    def _rides(self, movable: str, name: str) -> bool:
        """Whether ``movable`` (not held) stands in ``name``'s container and that container
        moves with the joint (a drawer's box)."""
        obj = self.object(name)
        if obj.container is None or obj.container.link is None:
            return False
        if self.attachment is not None and self.attachment.object == movable:
            return False
        return obj.contains(self.poses[movable].translation, self.poses[name], self.joints[name])

    # --- commands ------------------------------------------------------------------------
    def set_command(self, base: np.ndarray | list[float], arm: np.ndarray | list[float]) -> None:
        """The velocity command applied from the next step on (clamped to Table I there).

        Raises ``ValueError`` for a non-finite one: integrated once, it would be for good."""
        base_cmd, arm_cmd = np.asarray(base, dtype=float), np.asarray(arm, dtype=float)
        if not (np.all(np.isfinite(base_cmd)) and np.all(np.isfinite(arm_cmd))):
            raise ValueError(f"non-finite velocity command: base {base}, arm {arm}")
        self.base_cmd, self.arm_cmd = base_cmd, arm_cmd

    def step(self, dt: float, nearest: bool = True) -> StepReport:
        """Advance ``dt`` s: the drives ramp towards the held command (clamped to Table I) at
        most at their acceleration bounds, then the robot moves at the ramped velocity.
        ``nearest=False``: the report's ``min_distance`` only where there is a contact (every
        contact is found either way; see ``ContactChecker.check``)."""
        report = StepReport()
        limits = self.place_limits if self.attachment is not None else self.limits
        base_target, arm_target, report.clamped = clamp_command(self.base_cmd, self.arm_cmd, limits)
        now = np.concatenate([self.base_velocity, self.arm_velocity])
        v = ramp_towards(now, np.concatenate([base_target, arm_target]), limits.acceleration() * dt)
        base_v, arm_v = v[:3], v[3:]
        self.base = integrate_base(self.base, base_v, dt)
        arm = self.arm + arm_v * dt
        lo, hi = self.robot.lower[3:], self.robot.upper[3:]
        at_limit = (arm < lo) | (arm > hi)
        report.clamped += [f"q{i + 1}_position" for i in np.flatnonzero(at_limit)]
        self.arm = np.clip(arm, lo, hi)
        # a command is clamped (and reported) once; a joint at its hard stop stops dead
        self.base_cmd, self.arm_cmd = base_target, np.where(at_limit, 0.0, arm_target)
        self.base_velocity, self.arm_velocity = base_v, np.where(at_limit, 0.0, arm_v)
        if self.attachment is not None:
            report.events += self._follow()
        for ped in self.pedestrians.values():
            ped.step(dt)
        self.time += dt
        self.step_index += 1
        if self.check_contacts:
            held = frozenset({self.attachment.object}) if self.attachment else frozenset()
            peds = [(p.id, p.position, p.radius, p.height) for p in self.pedestrians.values()]
            report.contacts, report.min_distance = self.contacts.check(
                self.q, self.shapes(), peds, held, nearest
            )
        return report

    def set_configuration(self, base: np.ndarray, arm: np.ndarray) -> list[str]:
        """Put the robot at a configuration (a teleport, for replays and scenario set-up);
        what the gripper holds follows it."""
        self.base = np.asarray(base, dtype=float).copy()
        self.arm = np.asarray(arm, dtype=float).copy()
        return self._follow() if self.attachment is not None else []

    def _follow(self) -> list[str]:
        att = self.attachment
        assert att is not None
        target = self.tcp() * att.offset
        if not att.articulated:
            self.poses[att.object] = target
            self._moved(att.object)
            return []
        obj = self.scene.objects[att.object]
        spec = obj.articulated
        assert spec is not None
        current = self.joints[att.object][spec.joint]
        value, _ = joint_value_for(
            obj, self.poses[att.object], spec.joint, spec.handle, target.translation, current
        )
        if value != current:
            self.set_joint(att.object, spec.joint, value)
        gap = float(
            np.linalg.norm(self.link_pose(att.object, spec.handle).translation - target.translation)
        )
        if gap > SLIP_DISTANCE:
            self.attachment = None
            return [f"the grasp on {att.label} slipped ({gap:.3f} m from the gripper)"]
        return []

    # --- gripper -------------------------------------------------------------------------
    def attach(self, name: str, link: str | None, tolerance: float) -> float:
        """Close the gripper on ``name``'s ``link``; return the gripper-to-link distance."""
        obj = self.object(name)
        if self.attachment is not None:
            raise Refused(f"the gripper already holds {self.attachment.label}")
        if obj.articulated is not None:
            link = link or obj.articulated.handle
            if link != obj.articulated.handle:
                raise Refused(f"{name}: only its handle {obj.articulated.handle!r} can be grasped")
        elif obj.movable is not None:
            link = link or name
            if link != name:
                raise Refused(f"{name}: grasp the object itself ({name!r}), not {link!r}")
        else:
            raise Refused(f"{name} is neither movable nor articulated; it cannot be grasped")
        link_pose = self.link_pose(name, link)
        tcp = self.tcp()
        distance = float(np.linalg.norm(link_pose.translation - tcp.translation))
        if distance > tolerance:
            raise Refused(
                f"the gripper is {distance:.3f} m from {name}/{link} (tolerance {tolerance} m)",
                distance,
            )
        self.attachment = Attachment(name, link, tcp.actInv(link_pose), obj.articulated is not None)
        return distance

    def detach(self, name: str) -> str:
        att = self.attachment
        if att is None or att.object != name:
            held = att.label if att else "nothing"
            raise Refused(f"the gripper holds {held}, not {name}")
        self.attachment = None
        obj = self.scene.objects[name]
        if obj.movable is not None:
            pose = self.poses[name]
            bottom = pose.translation[2] - obj.movable.half_height
            surface = settle_height(
                self.scene, self.poses, self.joints, name, pose.translation[:2], bottom
            )
            rotation = pin.rpy.rpyToMatrix(0.0, 0.0, pin.rpy.matrixToRpy(pose.rotation)[2])
            translation = pose.translation.copy()
            translation[2] = surface + obj.movable.half_height
            self.poses[name] = pin.SE3(rotation, translation)
            self._moved(name)
            return f"released {name} at z = {translation[2]:.3f} m"
        return f"released {att.label}"

    # --- ground truth --------------------------------------------------------------------
    def ground_truth(self, clamped: list[str] | None = None, control: bool = False) -> GroundTruth:
        objects = []
        for name in self.scene.objects:
            position, orientation = se3_to_pose_lists(self.poses[name])
            objects.append(
                ObjectState(
                    name=name,
                    pose=Pose(position=position, orientation=orientation),
                    joints=dict(self.joints[name]),
                )
            )
        peds = [
            PedestrianState(
                id=p.id,
                position=p.position.tolist(),
                velocity=p.velocity.tolist(),
                radius=p.radius,
                height=p.height,
                waypoints=[w.tolist() for w in p.waypoints],
            )
            for p in self.pedestrians.values()
        ]
        robot = RobotState(
            base=self.base.tolist(),
            arm=self.arm.tolist(),
            base_velocity=self.base_velocity.tolist(),
            arm_velocity=self.arm_velocity.tolist(),
            holding=self.attachment.label if self.attachment else None,
        )
        return GroundTruth(
            step=self.step_index,
            epoch=self.epoch,
            stamp=self.time,
            robot=robot,
            objects=objects,
            pedestrians=peds,
            clamped=clamped or [],
            control=control,
        )
