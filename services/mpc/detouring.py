"""The controller's side of the detour: when to search one, and what it carries from tick to
tick of an action (the floor's clearance, the last detour). The search is ``detour.py``."""

from __future__ import annotations

import numpy as np

from services.core.clearance_grid import ClearanceGrid
from services.mpc.box_clearance import BoxClearance
from services.mpc.detour import BaseBody, DetourSettings, conflicts, detour
from services.mpc.terms import StageWorld

__all__ = ["Detouring"]


class Detouring:
    """One action's detours: :meth:`apply` each tick before the whole-body solve."""

    def __init__(
        self,
        body: BaseBody,
        box: np.ndarray,
        settings: DetourSettings,
        max_pedestrians: int,
        dt: float,
    ) -> None:
        self.body = body  # shared between actions: its inscribed disc is computed once
        self.settings, self.max_pedestrians, self.dt = settings, max_pedestrians, dt
        self.box = box  # the base's collision box, half its extents (m)
        self.floor: BoxClearance | None = None  # the base box's clearance, at the first need
        self.last: np.ndarray | None = None  # the last tick's detour (K, 2); None: on the plan
        self.people: np.ndarray | None = None  # this tick's predicted people (K, count, 3)

    def apply(self, world: StageWorld, speed: float) -> np.ndarray | None:
        """Where the reference's base path walks into a predicted person, or while the base
        has not yet rejoined it after a detour, replace the path in ``world.z_ref`` by a
        detour at up to ``speed`` (m/s) and return it (K, 2); None: the plan as it is."""
        self.people = None  # predicted in the search, when there is anyone to predict
        self.last = path = self._search(world, speed) if world.state.pedestrians else None
        if path is not None:
            world.z_ref = world.z_ref.copy()
            world.z_ref[:, :2] = path
        return path

    def walks_into(self, base_path: np.ndarray) -> bool:
        """Does ``base_path`` (K, 3: x, y, heading) bring a base sphere within the trigger
        of a person predicted this tick?"""
        people = self.people
        return people is not None and conflicts(base_path, people, self.body, self.settings.trigger)

    def _search(self, world: StageWorld, speed: float) -> np.ndarray | None:
        s = self.settings
        self.people = people = world.people[:, : self.max_pedestrians]
        off = float(np.linalg.norm(world.z[:2] - world.z_ref[0, :2])) > s.rejoined
        if not self.walks_into(world.z_ref[:, :3]) and not (self.last is not None and off):
            return None
        if self.floor is None:
            grid = ClearanceGrid.of_scene(world.scene, world.poses, world.joints, s.cell)
            self.floor = BoxClearance(grid, self.box)
        previous = None
        if self.last is not None:  # one tick on: its stages shifted, the last held
            previous = np.vstack([self.last[1:], self.last[-1:]])
        return detour(
            world.z[:2],
            world.z_ref[:, :3],
            people,
            self.dt,
            speed,
            self.floor,
            self.body,
            s,
            previous,
        )
