"""Eq. 8: every sphere kept off the nearest walls, each wall a finite segment.

Eq. 8 takes a wall as a plane; a room that is not a rectangle (an L, a partition) has walls
whose planes cut through the room, and a plane would then forbid the robot half of its own
room. Here each wall is its footprint, the rectangle of its length and thickness that the
planner and the simulator collide with, and the distance of Eq. 8 is the distance from a
sphere's centre to that rectangle (``rectangles.py``); along a straight wall it is the
plane's distance exactly. The walls nearest the base fill the term's slots. As for
furniture, a wall's weight fades where the reference itself runs close to it (its base beside
a partition, its arm into a shelf against a wall): there the plan's clearance governs, and the
barrier would only hold the robot off its goal (it held a pick 16 mm short, and one from a
shelf 48 mm)."""

from __future__ import annotations

import casadi as ca
import numpy as np

from services.core.scene import WALL_THICKNESS, Scene
from services.mpc.options import MpcOptions
from services.mpc.terms.base import BarrierSlots, StageSymbols, StageWorld
from services.mpc.terms.rectangles import (
    FAR_RECTANGLE,
    box_distance,
    fade,
    rectangle_distance,
    reference_clearance,
    reference_sphere_weights,
)

__all__ = ["Walls", "wall_boxes"]

# the reference's base clearance (m) below which a wall's weight is 0, and above which it is
# 1: the wall barrier f_d is above 1 % of its maximum out to about 0.22 m, so a reference
# that ends within that of a wall had its final pose pulled away by 1-2 cm (a place at the
# studio's tea table stopped 16 mm short)
FADE_NEAR, FADE_FULL = 0.22, 0.35


def wall_boxes(scene: Scene, base: np.ndarray, count: int) -> np.ndarray:
    """(count, 5): cx, cy (m), yaw (rad), half length, half thickness (m) of the ``count``
    walls nearest the base (its x, y in m), nearest first; empty slots are far away."""
    boxes = np.array(
        [[*w.center, w.yaw, w.length / 2, WALL_THICKNESS / 2] for w in scene.walls], float
    ).reshape(-1, 5)
    out = np.tile(FAR_RECTANGLE, (count, 1))
    if len(boxes):
        distance = box_distance(boxes, np.asarray(base[:2], float).reshape(1, 1, 2))[0]
        nearest = np.argsort(distance, kind="stable")[:count]
        out[: len(nearest)] = boxes[nearest]
    return out


class Walls(BarrierSlots):
    """sqrt(Q_pi) w sqrt(f_d(d - r)) for each sphere and wall, d the distance from the
    sphere's centre to the wall's footprint (Eq. 8), and for each base sphere
    sqrt(Q_pen) max(0, -(d - r + a)), a the depth to which the plan's own base spheres overlap
    the wall: Eq. 5's barrier is flat a few centimetres in, and the penetration term is what
    pushes a base out that a person has pushed in. Parameters: (cx, cy, yaw, hx, hy, sqrt w,
    a) per slot."""

    name = "walls"

    per_slot = 7

    def __init__(self, opts: MpcOptions) -> None:
        super().__init__(opts.max_walls, opts.q_planar, opts.wall_barrier)
        self.root_penetration = float(np.sqrt(opts.q_penetration))

    def stage(self, s: StageSymbols) -> list[ca.SX]:
        out = []
        for cx, cy, yaw, hx, hy, root_weight, allowance in self.slots(s.p):
            for k, r in enumerate(s.radii):
                d = rectangle_distance(cx, cy, yaw, hx, hy, s.centres[0, k], s.centres[1, k]) - r
                out.append(np.sqrt(self.weight) * root_weight * self.barrier.sqrt_of(d))
                if self.root_penetration and k in s.base_columns:  # not faded
                    out.append(self.root_penetration * ca.fmax(0.0, -(d + allowance)))
        return out

    def values(self, w: StageWorld) -> np.ndarray:
        boxes = wall_boxes(w.scene, w.z, self.count)
        clearance = reference_clearance(boxes, w.z_ref[:, :3], w.base)
        weights = np.minimum(
            fade(clearance, FADE_NEAR, FADE_FULL),
            # the arm's spheres too: a pick from a shelf against a wall reaches within the
            # barrier's range of the wall, which held the base 5 cm off its goal
            reference_sphere_weights(boxes, w.robot, w.z_ref, FADE_NEAR, FADE_FULL),
        )
        # a plan's base spheres (wider than its box) may overlap a wall it runs along
        allowance = (
            np.maximum(0.0, -clearance)
            if self.root_penetration
            else np.zeros((w.stages, self.count))
        )
        rows = np.concatenate(
            [np.tile(boxes, (w.stages, 1, 1)), np.sqrt(weights)[:, :, None], allowance[:, :, None]],
            axis=2,
        )
        return rows.reshape(w.stages, self.width)
