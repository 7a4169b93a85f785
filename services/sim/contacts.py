"""Each step's contacts: robot spheres against pedestrians, robot links against the scene.

Pedestrians are checked against the collision spheres, the model the paper's controller
uses. Scene objects are checked against the links' own collision geometry: a 0.15 m gripper
sphere cannot grasp a 0.12 m can on a shelf without "touching" the shelf, so spheres would
report contacts that do not happen.
"""

from __future__ import annotations

from dataclasses import dataclass

import coal
import numpy as np
import pinocchio as pin

from services.core.collision import bounding_radius, pair_distance
from services.core.robot_model import RobotModel
from services.core.scene import CollisionShape

__all__ = ["GRIPPER_LINKS", "ContactChecker", "ContactPair"]

GRIPPER_LINKS = frozenset({"gripper_link", "finger_left", "finger_right", "wrist_3_link"})


@dataclass(frozen=True)
class ContactPair:
    a: str
    b: str
    distance: float


class ContactChecker:
    """Finds pairs closer than ``threshold`` (m; negative = tolerated penetration)."""

    def __init__(self, robot: RobotModel, threshold: float = -0.003, horizon: float = 0.5):
        self.robot = robot
        self.threshold = threshold
        self.horizon = horizon  # m: pairs farther than this are not computed exactly
        self._link_of = [robot.model.frames[g.parentFrame].name for g in robot.geom.geometryObjects]
        self._radius = np.array([bounding_radius(g.geometry) for g in robot.geom.geometryObjects])
        self._sphere_shapes = [coal.Sphere(s.radius) for s in robot.spheres]
        self._cyl_cache: dict[tuple[float, float], coal.Cylinder] = {}

    def _cylinder(self, radius: float, height: float) -> coal.Cylinder:
        key = (radius, height)
        if key not in self._cyl_cache:
            self._cyl_cache[key] = coal.Cylinder(radius, height)
        return self._cyl_cache[key]

    def check(
        self,
        q: np.ndarray,
        shapes: list[CollisionShape],
        pedestrians: list[tuple[str, np.ndarray, float, float]],
        ignore_for_gripper: frozenset[str] = frozenset(),
    ) -> tuple[list[ContactPair], float]:
        """Contacts and the smallest distance found (capped at ``horizon``).

        ``shapes`` are the scene's shapes in the world; ``pedestrians`` are (id, xy, r, h);
        ``ignore_for_gripper`` names objects the gripper may touch (what it holds).
        """
        contacts: list[ContactPair] = []
        smallest = self.horizon
        gdata = self.robot.update_geometry(q)
        centers = np.array([gdata.oMg[i].translation for i in range(len(self._link_of))])
        for shape in shapes:
            shape_r = bounding_radius(shape.shape)
            gaps = np.linalg.norm(centers - shape.placement.translation, axis=1)
            gaps -= self._radius + shape_r
            for i in map(int, np.flatnonzero(gaps < self.horizon)):
                link = self._link_of[i]
                if shape.owner in ignore_for_gripper and link in GRIPPER_LINKS:
                    continue
                res = pair_distance(
                    self.robot.geom.geometryObjects[i].geometry,
                    gdata.oMg[i],
                    shape.shape,
                    shape.placement,
                )
                smallest = min(smallest, res.distance)
                if res.distance < self.threshold:
                    contacts.append(ContactPair(link, f"{shape.owner}/{shape.link}", res.distance))
        if pedestrians:
            sphere_centers = self.robot.sphere_centers(q)
            for pid, xy, radius, height in pedestrians:
                cyl = self._cylinder(radius, height)
                placement = pin.SE3(np.eye(3), np.array([xy[0], xy[1], height / 2]))
                planar = np.linalg.norm(sphere_centers[:, :2] - xy, axis=1)
                for k in map(
                    int, np.flatnonzero(planar - self.robot.sphere_radii - radius < self.horizon)
                ):
                    sphere = self.robot.spheres[k]
                    res = pair_distance(
                        self._sphere_shapes[k],
                        pin.SE3(np.eye(3), sphere_centers[k]),
                        cyl,
                        placement,
                    )
                    smallest = min(smallest, res.distance)
                    if res.distance < self.threshold:
                        contacts.append(
                            ContactPair(f"{sphere.link}#{k}", f"pedestrian:{pid}", res.distance)
                        )
        return contacts, smallest
