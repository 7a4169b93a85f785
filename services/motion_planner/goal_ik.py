"""Goal IK and base placement: the configuration an action ends in, before any path to it.

Base placements are sampled around the target (the arm's base within reach, facing it, on the
side the approach comes from); the goal configuration is IK of the goal term from each
placement and each elbow-up arm posture (:data:`ARM_POSTURES`), the pre-goal IK from the goal
with the base fixed; each is checked for clearance, and the first clear one wins.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from services.core.ik import IkOptions, solve_ik
from services.core.robot_model import BASE_DOF, ROBOT_DOF
from services.motion_planner.collisions import CollisionModel
from services.motion_planner.goals import FrameGoal
from services.motion_planner.turns import nearest_turns
from services.motion_planner.vkc import Vkc

__all__ = [
    "ARM_MOUNT_X",
    "ARM_POSTURES",
    "DEFAULT_ANNULUS",
    "VERTICAL",
    "GoalConfig",
    "approach_pitch",
    "arm_base",
    "base_placements",
    "find_goal",
    "goal_mask",
]

# Elbow-up postures that reach forward (rad); the goal IK starts from these.
ARM_POSTURES = (
    np.array([0.0, -1.26, 2.34, -1.09, 1.17, -1.57]),
    np.array([0.0, -1.26, 2.34, -2.6, -1.17, 1.57]),
    np.array([0.0, -1.6, 2.0, -2.0, -1.57, 0.0]),
    np.array([0.0, -0.9, 1.9, -1.0, 1.57, 0.0]),
)
ARM_MOUNT_X = 0.25  # m, the arm's base ahead of the base centre
DEFAULT_ANNULUS = (0.45, 0.85)  # m from the arm's base: where bases are sampled at most
VERTICAL = 0.26  # an approach whose horizontal part is shorter than this comes from above
IK_OPTIONS = IkOptions(
    max_iterations=150,
    damping=1e-4,
    position_tolerance=2e-4,
    rotation_tolerance=2e-3,
    stall_iterations=20,
)


def arm_base(x: np.ndarray) -> np.ndarray:
    """The arm's base (m, on the floor) of the robot at state ``x``."""
    c, s = np.cos(x[2]), np.sin(x[2])
    return np.array([x[0] + ARM_MOUNT_X * c, x[1] + ARM_MOUNT_X * s, 0.0])


@dataclass
class GoalConfig:
    """A goal configuration and its pre-goal (nq each), the goal's clearance (m) and a label of the
    grasp and base placement it came from."""

    x_goal: np.ndarray
    x_pre: np.ndarray
    clearance: float
    label: str


def goal_mask(goal: FrameGoal) -> np.ndarray:
    """The task-space components (x, y, z, rx, ry, rz) that ``goal`` constrains."""
    if goal.orientation == "full":
        return np.ones(6, bool)
    if goal.orientation == "upright":
        return np.array([1, 1, 1, 1, 1, 0], bool)
    return np.array([1, 1, 1, 0, 0, 0], bool)


def base_placements(
    target: pin.SE3,
    approach: np.ndarray,
    x_start: np.ndarray,
    collisions: CollisionModel,
    rng: np.random.Generator,
    samples: int = 120,
    keep: int = 12,
    reach: tuple[float, float] = DEFAULT_ANNULUS,
    cone: float = 1.2,
    heading_spread: float = 0.35,
) -> list[np.ndarray]:
    """Base poses [x, y, theta] from which the arm can reach ``target``, best first.

    Samples the arm base in an annulus (``reach``, m) around the target, within ``cone`` rad of
    the direction the approach comes from (all around for an approach from above: any side
    will do, the robot's own side first), heading at the target within ``heading_spread`` rad;
    keeps those whose base spheres clear the scene, and ranks them by how far the base must
    travel and turn to get there.
    """
    p = target.translation[:2]
    a = np.asarray(approach[:2], float)
    if np.linalg.norm(a) < VERTICAL:
        a, cone = p - arm_base(x_start)[:2], np.pi
    a = a / np.linalg.norm(a) if np.linalg.norm(a) > 1e-6 else np.array([1.0, 0.0])
    back = np.arctan2(-a[1], -a[0])
    x = x_start.copy()
    x[BASE_DOF:ROBOT_DOF] = ARM_POSTURES[0]
    samples_x, scores = [], []
    for _ in range(samples):
        angle = back + rng.uniform(-cone, cone)
        radius = rng.uniform(*reach)
        mount = p + radius * np.array([np.cos(angle), np.sin(angle)])
        heading = float(np.arctan2(p[1] - mount[1], p[0] - mount[0]))
        heading += rng.uniform(-heading_spread, heading_spread)
        center = mount - ARM_MOUNT_X * np.array([np.cos(heading), np.sin(heading)])
        x[:3] = [center[0], center[1], heading]
        samples_x.append(x.copy())
        travel = float(np.linalg.norm(center - x_start[:2]))
        turn = abs(_nearest_angle(heading, x_start[2]) - x_start[2])
        scores.append(travel + 0.3 * turn + 0.5 * abs(angle - back))
    clear = collisions.base_clear(np.array(samples_x)) if samples else []
    out = [(score, b[:3]) for score, b, ok in zip(scores, samples_x, clear, strict=True) if ok]
    out.sort(key=lambda item: item[0])
    return [b for _, b in out[:keep]]


POSTURE_CONE = np.radians(70.0)  # a posture whose approach pitch is this near the goal's is tried


def approach_pitch(axis: np.ndarray) -> float:
    """The angle (rad) of an approach ``axis`` below the horizontal."""
    return float(np.arcsin(np.clip(-axis[2], -1.0, 1.0)))


def _postures_for(vkc: Vkc, final: FrameGoal) -> list[np.ndarray]:
    """:data:`ARM_POSTURES`, those whose TCP approach is within :data:`POSTURE_CONE` of the pitch
    of a TCP goal first (a grasp from above starts from a posture reaching down), each group in
    its order."""
    if final.frame != vkc.tcp_frame:
        return list(ARM_POSTURES)
    goal = approach_pitch(final.target.rotation[:, 2])
    x = np.zeros(vkc.nq)
    near, far = [], []
    for arm in ARM_POSTURES:
        x[BASE_DOF:ROBOT_DOF] = arm
        tcp = vkc.kinematics(x).frame_pose(vkc.tcp_frame)
        (near if abs(approach_pitch(tcp.rotation[:, 2]) - goal) < POSTURE_CONE else far).append(arm)
    return near + far


def _nearest_angle(theta: float, reference: float) -> float:
    return reference + (theta - reference + np.pi) % (2 * np.pi) - np.pi


def find_goal(
    vkc: Vkc,
    final: FrameGoal,
    pre: FrameGoal | None,
    x_start: np.ndarray,
    collisions: CollisionModel,
    bases: list[np.ndarray],
    fixed: dict[int, float] | None = None,
    max_tries: int = 48,
    min_clearance: float = -0.05,
    unwind: bool = True,
) -> GoalConfig | None:
    """IK of ``final`` (and ``pre`` from it, base fixed) from the candidate bases; with
    ``unwind``, each at the arm's turns nearest ``x_start``."""
    fixed = fixed or {}
    active_all = np.ones(vkc.nq, bool)
    for i in fixed:
        active_all[i] = False
    active_arm = active_all.copy()
    active_arm[:3] = False
    best: GoalConfig | None = None
    tries = 0
    # the arm alone from each base placement first: the whole body would drift the base
    # towards the target, into the furniture the target stands in
    postures = _postures_for(vkc, final)[:2]
    starts = [
        (b, arm, active) for active in (active_arm, active_all) for b in bases for arm in postures
    ]
    for base, arm, active in starts:
        if tries >= max_tries:
            break
        tries += 1
        q0 = x_start.copy()
        q0[:3] = base
        q0[2] = _nearest_angle(base[2], x_start[2])
        q0[BASE_DOF:ROBOT_DOF] = arm
        for i, v in fixed.items():
            q0[i] = v
        res = solve_ik(
            vkc.model,
            vkc.ik_data,
            final.frame,
            final.target,
            q0,
            IK_OPTIONS,
            active,
            goal_mask(final),
        )
        if not res.success:
            continue
        # the same pose at the turns nearest the start: the IK's iterations may wind a joint
        # a turn away, and the path would unwind it
        x_goal = nearest_turns(res.q, x_start, vkc.lower, vkc.upper) if unwind else res.q
        at_goal = collisions.clearance(x_goal)
        if at_goal[0] < 0 and best is not None and at_goal[0] <= best.clearance:
            continue  # in collision at its goal, and no better than the best so far
        x_pre = x_goal
        if pre is not None:
            pre_res = solve_ik(
                vkc.model,
                vkc.ik_data,
                pre.frame,
                pre.target,
                x_goal,
                IK_OPTIONS,
                active_arm,
                goal_mask(pre),
            )
            if not pre_res.success:
                continue
            x_pre = pre_res.q
        clearance, label = min(at_goal, collisions.clearance(x_pre))
        candidate = GoalConfig(x_goal, x_pre, clearance, label)
        if clearance >= 0:
            return candidate
        if best is None or clearance > best.clearance:
            best = candidate
    if best is not None and best.clearance >= min_clearance:
        return best
    return None
