"""Grasp frames: where the TCP goes to take a handle or a can (TCP z = approach direction,
TCP y = the fingers' closing direction)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

__all__ = [
    "APPROACH_DISTANCE",
    "MAX_GRASP_OFFSET",
    "SIDE_PITCHES",
    "box_grasps",
    "handle_grasps",
    "side_grasps",
    "top_grasps",
]

APPROACH_DISTANCE = 0.10  # m: the pre-grasp stands this far back along the approach
# rad below horizontal: the tilted approaches lift the wrist over the support a can stands on
SIDE_PITCHES = (0.0, 0.45, 0.9)
TOP_CLEARANCE = 0.015  # m between the gripper body and the top of an object grasped from above
# m: the farthest a grasp's TCP stands from the object's centre (the simulator closes the
# gripper on an object within 3 cm of the TCP)
MAX_GRASP_OFFSET = 0.025


def _frame(x_axis: np.ndarray, z_axis: np.ndarray) -> np.ndarray:
    y_axis = np.cross(z_axis, x_axis)
    return np.column_stack([x_axis, y_axis, z_axis])


def handle_grasps(bar: np.ndarray | None = None) -> list[pin.SE3]:
    """TCP poses in a bar handle's frame: approach along -x of the handle's link (into the door
    or the drawer front), fingers across the bar, whose axis ``bar`` (the link's frame; a
    vertical bar, z, when left out) is perpendicular to x; one candidate per sense of the wrist."""
    z = np.array([-1.0, 0.0, 0.0])
    axis = np.array([0.0, 0.0, 1.0]) if bar is None else np.asarray(bar, float)
    axis = axis - (axis @ z) * z
    axis /= np.linalg.norm(axis)
    return [pin.SE3(_frame(s * axis, z), np.zeros(3)) for s in (1.0, -1.0)]


def side_grasps(n_yaw: int = 12, pitches: tuple[float, ...] = (0.0,)) -> list[pin.SE3]:
    """TCP poses in an upright cylinder's frame, at its centre: approaches every 360/n_yaw
    degrees around its axis, each tilted down by each of ``pitches`` (rad; 0 is horizontal),
    the fingers closing horizontally across the axis; for each, both senses of the wrist."""
    out = []
    for pitch in pitches:
        for k in range(n_yaw):
            yaw = 2 * np.pi * k / n_yaw
            c, s_ = np.cos(yaw), np.sin(yaw)
            z = np.array([c * np.cos(pitch), s_ * np.cos(pitch), -np.sin(pitch)])
            for sense in (-1.0, 1.0):
                y = sense * np.array([s_, -c, 0.0])
                out.append(pin.SE3(np.column_stack([np.cross(y, z), y, z]), np.zeros(3)))
    return out


def top_grasps(half_height: float, finger_reach: float, n_yaw: int = 12) -> list[pin.SE3]:
    """TCP poses in an upright object's frame approaching straight down its axis, the fingers
    closing horizontally every 360/n_yaw degrees; the TCP as deep as the gripper body
    (``finger_reach`` m behind the TCP) allows while it stays ``TOP_CLEARANCE`` above the top,
    and no deeper than the object's lower part (``half_height``, m)."""
    depth = max(half_height - finger_reach + TOP_CLEARANCE, -0.5 * half_height)
    z = np.array([0.0, 0.0, -1.0])
    out = []
    for k in range(n_yaw):
        yaw = 2 * np.pi * k / n_yaw
        y = np.array([np.cos(yaw), np.sin(yaw), 0.0])
        out.append(pin.SE3(np.column_stack([np.cross(y, z), y, z]), np.array([0, 0, depth])))
    return out


def box_grasps(
    half: np.ndarray,
    finger_reach: float,
    max_width: float,
    pitches: tuple[float, ...] = (0.0,),
) -> list[pin.SE3]:
    """TCP poses in an upright box's frame (``half``: its half sizes, m): from the side, square
    to each vertical face and tilted down by each of ``pitches`` (rad), and from above; the
    fingers close across a pair of faces no wider apart than ``max_width`` (m), for each sense
    of the wrist. The TCP stands back from the centre along the approach as far as the gripper
    body needs to stay ``TOP_CLEARANCE`` off the face it comes in through (at most
    ``MAX_GRASP_OFFSET``)."""
    half = np.asarray(half, float)
    e = np.eye(3)
    out = []

    def add(z: np.ndarray, y: np.ndarray) -> None:
        extent = float(np.abs(z) @ half)  # the box's half depth along the approach
        back = min(max(extent + TOP_CLEARANCE - finger_reach, 0.0), MAX_GRASP_OFFSET)
        for sense in (-1.0, 1.0):
            ys = sense * y
            out.append(pin.SE3(np.column_stack([np.cross(ys, z), ys, z]), -back * z))

    for face in (0, 1):  # the approach comes in through a face normal to x or y
        across = 1 - face
        if 2 * half[across] > max_width:
            continue
        for sign in (-1.0, 1.0):
            for pitch in pitches:
                z = -sign * np.cos(pitch) * e[face] - np.sin(pitch) * e[2]
                add(z, e[across])
    for across in (0, 1):  # from above, the fingers across x or across y
        if 2 * half[across] <= max_width:
            add(-e[2], e[across])
    return out
