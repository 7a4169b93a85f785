"""The hand at a TCP pose, without an arm: what a grasp leaves room for before any IK.

The gripper's links (fingers, gripper body, wrist_3) are rigid in the TCP frame; wrist_2 turns
about the tool axis with wrist_3's joint, so it is bounded by the shape it sweeps in a full
turn: a cylinder about the tool axis (radius: its shape's bounding radius, half-length: its
own radius). Checking these shapes at a grasp and its pre-grasp against the scene says whether
any arm could take that grasp: a side grasp low over a table's centre puts wrist_2 into the
table top whatever the arm does, and the optimizer, which can only turn the wrist about the
tool axis there (where the distance is stationary), sits at the contact.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import coal
import numpy as np
import pinocchio as pin

from services.core.collision import bounding_radius
from services.core.robot_model import RobotModel
from services.core.scene import CollisionShape
from services.motion_planner.collisions import GRIPPER_LINKS

__all__ = ["HandClearance", "HandModel", "hand_of"]

SWEPT_LINK = "wrist_2_link"  # the link that turns about the tool axis with wrist_3's joint
_DISC = 2.0  # the swept cylinder's length, in radii of the link's own cylinder


@dataclass(frozen=True)
class _HandShape:
    link: str
    shape: coal.CollisionGeometry
    in_tcp: pin.SE3  # the shape's placement in the TCP frame


class HandModel:
    """The hand's collision shapes in the TCP frame (gripper links exactly, wrist_2 by what it
    sweeps about the tool axis), and their clearance to the scene at a TCP pose."""

    def __init__(self, robot: RobotModel) -> None:
        q = np.zeros(robot.nq)
        gd = robot.update_geometry(q)
        tcp_inv = robot.tcp_pose(q).inverse()
        shapes = []
        for g, obj in enumerate(robot.geom.geometryObjects):
            link = robot.model.frames[obj.parentFrame].name
            if link in GRIPPER_LINKS:
                shapes.append(_HandShape(link, obj.geometry, tcp_inv * gd.oMg[g]))
            elif link == SWEPT_LINK:
                if not isinstance(obj.geometry, coal.Cylinder):
                    raise ValueError(f"{robot.urdf}: {SWEPT_LINK} must be a cylinder")
                # its origin lies on the tool axis: the sweep is about that point
                centre = tcp_inv.act(robot.data.oMi[obj.parentJoint].translation)
                swept = coal.Cylinder(bounding_radius(obj.geometry), _DISC * obj.geometry.radius)
                shapes.append(_HandShape(link, swept, pin.SE3(np.eye(3), centre)))
        if not any(s.link == SWEPT_LINK for s in shapes):
            raise ValueError(f"{robot.urdf}: no {SWEPT_LINK} collision shape for the hand model")
        self.shapes = tuple(shapes)
        body = next(s for s in shapes if s.link == "gripper_link")
        if not isinstance(body.shape, coal.Box):
            raise ValueError(f"{robot.urdf}: the gripper body must be a box")
        # m from the TCP back to the gripper body's face: how deep the fingers reach
        self.finger_reach = float(-body.in_tcp.translation[2] - body.shape.halfSide[2])
        # m between the fingers' inner faces, the gripper open
        self.finger_gap = float(
            min(
                abs(s.in_tcp.translation[1]) - s.shape.halfSide[1]
                for s in shapes
                if s.link.startswith("finger")
            )
            * 2
        )

    def against(self, scene: list[CollisionShape]) -> HandClearance:
        """The hand's pairs with ``scene``, to ask its clearance at many TCP poses."""
        return HandClearance(self, scene)

    def clearance(
        self, tcp: pin.SE3, scene: list[CollisionShape], beyond: float = np.inf
    ) -> tuple[float, str]:
        """Smallest signed distance (m) from the hand at world pose ``tcp`` to ``scene`` (the
        object grasped included: the fingers straddle it, the palm must stay off it), and the
        pair; ``beyond`` (m) and no pair if nothing is nearer than that."""
        return self.against(scene).clearance(tcp, beyond)


class HandClearance:
    """Every pair (hand shape, scene shape) as one pinocchio GeometryModel, all in the world
    frame: at a TCP pose the hand's shapes are placed and coal answers every pair in one C++
    call (a pick ranks about 80 grasps at their grasp and pre-grasp, 30 pairs each; asked one
    by one from Python they were a fifth of a pick's planning time)."""

    def __init__(self, hand: HandModel, scene: list[CollisionShape]) -> None:
        self.hand, self.scene = hand, scene
        geometry = pin.GeometryModel()
        for shape in hand.shapes:
            geometry.addGeometryObject(pin.GeometryObject(shape.link, 0, 0, pin.SE3(), shape.shape))
        count = len(hand.shapes)
        for k, shape in enumerate(scene):
            geometry.addGeometryObject(
                pin.GeometryObject(f"scene_{k}", 0, 0, shape.placement, shape.shape)
            )
        self._labels = []
        for h, shape in enumerate(hand.shapes):
            for k, other in enumerate(scene):
                geometry.addCollisionPair(pin.CollisionPair(h, count + k))
                self._labels.append(f"{shape.link}|{other.owner}/{other.link}")
        self.geometry = geometry
        self.data = pin.GeometryData(geometry)
        for request in self.data.distanceRequests:
            request.enable_signed_distance = True
            request.gjk_initial_guess = coal.GJKInitialGuess.DefaultGuess
        for k, shape in enumerate(scene):
            self.data.oMg[count + k] = shape.placement
        self._results = list(self.data.distanceResults)  # proxies that read the results in place

    def clearance(self, tcp: pin.SE3, beyond: float = np.inf) -> tuple[float, str]:
        """Smallest signed distance (m) from the hand at world pose ``tcp`` to the scene, and
        the pair; ``beyond`` (m) and no pair if nothing is nearer than that."""
        if not self._labels:
            return float(beyond), ""
        for h, shape in enumerate(self.hand.shapes):
            self.data.oMg[h] = tcp * shape.in_tcp
        pin.computeDistances(self.geometry, self.data)
        distances = [r.min_distance for r in self._results]
        k = int(np.argmin(distances))
        if distances[k] >= beyond:
            return float(beyond), ""
        return float(distances[k]), self._labels[k]


@functools.lru_cache(maxsize=4)
def hand_of(robot: RobotModel) -> HandModel:
    """The hand model of ``robot``, built once per robot model."""
    return HandModel(robot)
