"""Symbolic kinematics for the MPC: collision-sphere centres as a casadi function of
z = [x, y, theta, q_1..q_6], from the robot URDF through adam-robotics (the PyPI pinocchio
wheel has no casadi bindings). tests/test_mpc.py checks it against pinocchio."""

from __future__ import annotations

import casadi as ca
import numpy as np
from adam.casadi import KinDynComputations

from services.core.robot_model import ARM_JOINTS, BASE_DOF, ROBOT_DOF, RobotModel

__all__ = ["planar_base", "sphere_function"]


def planar_base(x: ca.SX, y: ca.SX, theta: ca.SX) -> ca.SX:
    """The homogeneous transform of the virtual planar base at (x, y, theta), symbolic."""
    c, s = ca.cos(theta), ca.sin(theta)
    return ca.vertcat(
        ca.horzcat(c, -s, 0, x),
        ca.horzcat(s, c, 0, y),
        ca.horzcat(0, 0, 1, 0),
        ca.horzcat(0, 0, 0, 1),
    )


def sphere_function(robot: RobotModel, indices: list[int] | None = None) -> ca.Function:
    """``spheres(z) -> (3 x n)`` world centres of the chosen collision spheres."""
    kd = KinDynComputations(robot.urdf.read_text(), list(ARM_JOINTS), root_link="base_footprint")
    chosen = list(range(len(robot.spheres))) if indices is None else indices
    z = ca.SX.sym("z", ROBOT_DOF)
    base = planar_base(z[0], z[1], z[2])
    fk_cache: dict[str, ca.Function] = {}
    cols = []
    for i in chosen:
        sphere = robot.spheres[i]
        if sphere.link not in fk_cache:
            fk_cache[sphere.link] = kd.forward_kinematics_fun(sphere.link)
        T = fk_cache[sphere.link](base, z[BASE_DOF:ROBOT_DOF])
        c = np.array(sphere.center)
        cols.append(T[:3, :3] @ c + T[:3, 3])
    return ca.Function("spheres", [z], [ca.horzcat(*cols)], ["z"], ["centres"])
