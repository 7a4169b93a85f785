"""Damped least-squares inverse kinematics on a pinocchio model.

Used to seed the VKC optimizer, by the arm follower of the MPC's lead-follower scheme, and by
tests that need the gripper at a given pose. Errors are the SE(3) log of the frame's pose
relative to the target, in the frame (m, rad).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

__all__ = ["IkOptions", "IkResult", "solve_ik"]


@dataclass(frozen=True)
class IkOptions:
    max_iterations: int = 200
    damping: float = 1e-3
    step: float = 1.0
    position_tolerance: float = 1e-4  # m
    rotation_tolerance: float = 1e-3  # rad
    posture_weight: float = 0.0  # pull toward the seed, in the null space of the task
    # give up once the error's best has not fallen by 1 % over this many iterations (None:
    # never): a target out of reach ends at a stretched arm long before max_iterations
    stall_iterations: int | None = None


@dataclass(frozen=True)
class IkResult:
    q: np.ndarray
    success: bool
    position_error: float
    rotation_error: float
    iterations: int


def solve_ik(
    model: pin.Model,
    data: pin.Data,
    frame_id: int,
    target: pin.SE3,
    q0: np.ndarray,
    options: IkOptions | None = None,
    active: np.ndarray | None = None,
    mask: np.ndarray | None = None,
) -> IkResult:
    """Bring ``frame_id`` to ``target`` from ``q0``; ``active`` selects the joints that move.

    ``mask`` (6 booleans: vx vy vz wx wy wz in the frame) selects the task components.
    """
    opts = options or IkOptions()
    q = q0.copy()
    active = np.ones(model.nv, bool) if active is None else np.asarray(active, bool)
    rows = np.ones(6, bool) if mask is None else np.asarray(mask, bool)
    lo, hi = model.lowerPositionLimit, model.upperPositionLimit
    err = np.zeros(6)
    it = 0
    best, best_at = np.inf, 0
    local = pin.ReferenceFrame.LOCAL
    for it in range(1, opts.max_iterations + 1):
        # one forward pass gives the frame's pose and the joint Jacobians its own comes from
        pin.computeJointJacobians(model, data, q)
        current = pin.updateFramePlacement(model, data, frame_id)
        offset = current.actInv(target)
        err = pin.log6(offset).vector
        e = err[rows]
        pos_err = np.linalg.norm(err[:3][rows[:3]])
        rot_err = np.linalg.norm(err[3:][rows[3:]])
        if pos_err < opts.position_tolerance and rot_err < opts.rotation_tolerance:
            return IkResult(q, True, float(pos_err), float(rot_err), it)
        if opts.stall_iterations is not None:
            size = float(np.linalg.norm(e))
            if size < 0.99 * best:
                best, best_at = size, it
            elif it - best_at >= opts.stall_iterations:
                break
        J = pin.Jlog6(offset) @ pin.getFrameJacobian(model, data, frame_id, local)
        J = J[rows][:, active]
        JJt = J @ J.T + opts.damping * np.eye(J.shape[0])
        dq_active = J.T @ np.linalg.solve(JJt, e)
        if opts.posture_weight > 0:
            null = np.eye(J.shape[1]) - J.T @ np.linalg.solve(JJt, J)
            dq_active += opts.posture_weight * null @ (q0 - q)[active]
        dq = np.zeros(model.nv)
        dq[active] = dq_active
        q = np.clip(pin.integrate(model, q, opts.step * dq), lo, hi)
    pos_err = np.linalg.norm(err[:3][rows[:3]])
    rot_err = np.linalg.norm(err[3:][rows[3:]])
    return IkResult(q, False, float(pos_err), float(rot_err), it)
