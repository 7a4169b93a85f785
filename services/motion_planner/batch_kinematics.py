"""Where the chain's geometries are, for a whole batch of configurations at once.

The broadphase needs the world origin of every chain geometry at every configuration an SCO
iteration looks at (its waypoints and interior samples: about 100-170). Pinocchio's forward
pass is C++, but its placements come back one ``SE3`` object per geometry, so reading them
costs Python per geometry: about 40 us a configuration, 12 % of the household's action plans
(sampled with py-spy). Here the forward pass runs joint by joint over all configurations with
numpy: for joint i with parent p, placement ``M_i`` in its parent and motion ``X_i(q)``,

    oMi = oMp * M_i * X_i(q),

and a geometry's origin is ``oMi * t_g``, ``t_g`` its translation in its joint's frame. A
revolute joint's motion about the unit axis a by q is Rodrigues' rotation
``I + sin q [a]x + (1 - cos q) [a]x^2``; a prismatic joint's is the translation ``a q``.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

__all__ = ["GeometryOrigins", "UnsupportedJoint"]

_AXES = {"X": (1.0, 0.0, 0.0), "Y": (0.0, 1.0, 0.0), "Z": (0.0, 0.0, 1.0)}


class UnsupportedJoint(ValueError):
    """The chain has a joint this batch pass does not model (``name``: pinocchio's)."""

    def __init__(self, name: str) -> None:
        super().__init__(f"no batch forward kinematics for a {name}")
        self.name = name


def _motion(joint: pin.JointModel) -> tuple[str, np.ndarray]:
    """("revolute" | "prismatic", its unit axis in the joint's frame)."""
    name = joint.shortname()
    for kind, prefix in (("revolute", "JointModelR"), ("prismatic", "JointModelP")):
        if name in (f"{prefix}X", f"{prefix}Y", f"{prefix}Z"):
            return kind, np.array(_AXES[name[-1]])
    if name in ("JointModelRevoluteUnaligned", "JointModelPrismaticUnaligned"):
        axis = np.array(joint.extract().axis, float)
        kind = "revolute" if "Revolute" in name else "prismatic"
        return kind, axis / np.linalg.norm(axis)
    raise UnsupportedJoint(name)


class GeometryOrigins:
    """The world origins of ``geometries`` (attached to ``model``'s joints) at a batch of
    configurations. Raises :class:`UnsupportedJoint` for a chain with another joint type
    than the one-degree-of-freedom revolute and prismatic ones."""

    def __init__(self, model: pin.Model, geometries: list[pin.GeometryObject]) -> None:
        self.parents = [int(p) for p in model.parents]
        self.placements = [(m.rotation.copy(), m.translation.copy()) for m in model.jointPlacements]
        self.motions = [_motion(j) if i else ("", np.zeros(3)) for i, j in enumerate(model.joints)]
        # [a]x and [a]x^2 of each revolute axis, for Rodrigues' formula
        self.cross = []
        for _kind, a in self.motions:
            K = np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])
            self.cross.append((K, K @ K))
        self.index_q = [int(j.idx_q) for j in model.joints]
        self.nq = model.nq
        self.joint_of = np.array([g.parentJoint for g in geometries], dtype=int)
        self.local = np.array([g.placement.translation for g in geometries]).reshape(-1, 3)

    def joint_placements(self, configurations: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Every joint's world rotation (T, J, 3, 3) and origin (T, J, 3) at each of the
        (T, nq) ``configurations``."""
        X = np.asarray(configurations, float).reshape(-1, self.nq)
        T = len(X)
        # (T, 3, 3) stacks times a constant matrix or vector as one (3T x 3) product
        R = [np.broadcast_to(np.eye(3), (T, 3, 3)).reshape(3 * T, 3)]
        p = [np.zeros((T, 3))]
        for i in range(1, len(self.parents)):
            parent = self.parents[i]
            rotation, translation = self.placements[i]
            in_parent = R[parent] @ rotation
            origin = (R[parent] @ translation).reshape(T, 3) + p[parent]
            kind, a = self.motions[i]
            q = X[:, self.index_q[i]]
            if kind == "prismatic":
                R.append(in_parent)
                p.append(origin + (in_parent @ a).reshape(T, 3) * q[:, None])
                continue
            K, K2 = self.cross[i]
            s = np.repeat(np.sin(q), 3)[:, None]
            c = np.repeat(1.0 - np.cos(q), 3)[:, None]
            R.append(in_parent + s * (in_parent @ K) + c * (in_parent @ K2))
            p.append(origin)
        rows = np.stack(R, axis=1).reshape(T, 3, len(R), 3)  # [t, row, joint, column]
        return rows.transpose(0, 2, 1, 3), np.stack(p, axis=1)

    def __call__(self, configurations: np.ndarray) -> np.ndarray:
        """(T, n_geometries, 3): each geometry's world origin (m) at each configuration."""
        R, p = self.joint_placements(configurations)
        j = self.joint_of
        return np.einsum("tgij,gj->tgi", R[:, j], self.local) + p[:, j]
