"""Each step's contacts: robot spheres against pedestrians, robot links against the scene.

Pedestrians are checked against the collision spheres, the model the paper's controller
uses. Scene objects are checked against the links' own collision geometry: a 0.15 m gripper
sphere cannot grasp a 0.12 m can on a shelf without "touching" the shelf, so spheres would
report contacts that do not happen.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from services.core.collision import ShapeBounds, bounding_radius, pair_distance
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
        self._last: tuple[tuple, list[ContactPair], float, bool] | None = None
        self._bounds: ShapeBounds | None = None  # the last shapes' broadphase

    def check(
        self,
        q: np.ndarray,
        shapes: list[CollisionShape],
        pedestrians: list[tuple[str, np.ndarray, float, float]],
        ignore_for_gripper: frozenset[str] = frozenset(),
        nearest: bool = True,
    ) -> tuple[list[ContactPair], float]:
        """Contacts and the smallest distance found (capped at ``horizon``).

        ``shapes`` are the scene's shapes in the world; ``pedestrians`` are (id, xy, r, h);
        ``ignore_for_gripper`` names objects the gripper may touch (what it holds).
        ``nearest=False``: the contacts only, and the smallest distance only where there is a
        contact (the deepest's, which is then the smallest of all pairs); else ``horizon``.
        Only pairs whose bound is below ``threshold`` go to coal: the simulator asks for the
        nearest distance at control ticks only (the household's starts of the actions: 0.16 ms
        a check against 0.21-0.29 ms, most of the rest the bounds).

        The answer is exact, and most pairs are never given to coal: each pair's distance has a
        cheap lower bound (the link's bounding sphere against the shape's box, cylinder or
        bounding sphere), the pairs are taken in the order of their bounds, and the search
        stops at the first bound that can neither be a contact (below ``threshold``) nor lower
        the smallest distance found so far. A world that has not changed since the last call
        (the robot waiting for a plan) gets the last answer.
        """
        inputs = self._inputs(q, shapes, pedestrians, ignore_for_gripper)
        if self._last is not None and self._last[0] == inputs and (self._last[3] or not nearest):
            return list(self._last[1]), self._last[2]
        contacts: list[tuple[tuple[int, int], ContactPair]] = []
        smallest = self.horizon
        reach = self.horizon if nearest else self.threshold  # bounds past it are not computed
        if pedestrians:
            smallest = self._pedestrians(q, pedestrians, contacts, smallest, reach)
        gdata = self.robot.update_geometry(q)
        centers = np.array([gdata.oMg[i].translation for i in range(len(self._link_of))])
        if self._bounds is None or not self._bounds.matches(shapes):
            self._bounds = ShapeBounds(shapes)
        bounds = self._bounds(centers) - self._radius  # (shapes, links)
        candidates = []
        for s, i in zip(*np.nonzero(bounds < reach), strict=True):
            if shapes[s].owner in ignore_for_gripper and self._link_of[i] in GRIPPER_LINKS:
                continue
            candidates.append((float(bounds[s, i]), int(s), int(i)))
        candidates.sort()
        for bound, s, i in candidates:
            if bound >= max(smallest, self.threshold):
                break  # the bounds only grow from here
            shape = shapes[s]
            res = pair_distance(
                self.robot.geom.geometryObjects[i].geometry,
                gdata.oMg[i],
                shape.shape,
                shape.placement,
            )
            smallest = min(smallest, res.distance)
            if res.distance < self.threshold:
                pair = ContactPair(self._link_of[i], f"{shape.owner}/{shape.link}", res.distance)
                contacts.append(((1, s * len(self._link_of) + i), pair))
        found = [pair for _, pair in sorted(contacts, key=lambda c: c[0])]
        self._last = (inputs, found, smallest, nearest)
        return list(found), smallest

    def _pedestrians(
        self,
        q: np.ndarray,
        pedestrians: list[tuple[str, np.ndarray, float, float]],
        contacts: list[tuple[tuple[int, int], ContactPair]],
        smallest: float,
        reach: float,
    ) -> float:
        """The spheres against the people's upright cylinders (standing on the floor), every
        pair at once in closed form: a sphere's signed distance to a cylinder is its centre's
        less its radius, and the centre's is exact, outside (the side, the top, or the rim
        between them) and inside (the nearer of the side and the caps). coal's GJK and EPA
        gave the same to 1e-6 m, at 10 us a pair: with eight people about, the pairs within
        the horizon cost the simulator a step's time at every control tick."""
        centres = self.robot.sphere_centers(q)
        xy = np.array([p[1] for p in pedestrians], dtype=float)[:, None, :]  # (P, 1, 2)
        radius = np.array([p[2] for p in pedestrians])[:, None]
        height = np.array([p[3] for p in pedestrians])[:, None]
        side = np.linalg.norm(centres[None, :, :2] - xy, axis=2) - radius  # (P, S)
        cap = np.maximum(-centres[None, :, 2], centres[None, :, 2] - height)
        outside = np.hypot(np.maximum(side, 0.0), np.maximum(cap, 0.0))
        distance = outside + np.minimum(np.maximum(side, cap), 0.0) - self.robot.sphere_radii
        # the pairs the planar bound keeps, as before: beyond ``reach`` nothing is asked
        within = side - self.robot.sphere_radii < reach
        if within.any():
            smallest = min(smallest, float(distance[within].min()))
        for p, k in zip(*np.nonzero(within & (distance < self.threshold)), strict=True):
            sphere = self.robot.spheres[k]
            pair = ContactPair(
                f"{sphere.link}#{k}", f"pedestrian:{pedestrians[p][0]}", float(distance[p, k])
            )
            contacts.append(((2, int(p) * len(self.robot.spheres) + int(k)), pair))
        return smallest

    @staticmethod
    def _inputs(q, shapes, pedestrians, ignore_for_gripper) -> tuple:
        """What the answer depends on, comparable by value."""
        return (
            np.asarray(q, dtype=float).tobytes(),
            tuple((id(s.shape), s.placement.homogeneous.tobytes()) for s in shapes),
            tuple((pid, np.asarray(xy).tobytes(), r, h) for pid, xy, r, h in pedestrians),
            ignore_for_gripper,
        )
