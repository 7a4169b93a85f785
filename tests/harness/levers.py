"""The sweep bounds' lever arms checked against the chain's motion (``lever_arms.py``)."""

from __future__ import annotations

import numpy as np

from services.core.collision import bounding_radius

__all__ = ["fastest_over_lever"]


def fastest_over_lever(vkc, levers: np.ndarray, configurations, step: float = 1e-5) -> float:
    """Assert that at each configuration every point on each shape's bounding sphere moves,
    per unit of one coordinate, no faster than ``levers[g, k]`` (central differences); return
    the largest speed over its lever arm seen (near 1: the bound is tight somewhere)."""
    shapes = list(vkc.geom.geometryObjects)
    rng = np.random.default_rng(5)
    unit = rng.normal(size=(len(shapes), 6, 3))
    unit /= np.linalg.norm(unit, axis=2, keepdims=True)
    # points on each shape's bounding sphere, in its own frame
    offsets = [bounding_radius(g.geometry) * unit[i] for i, g in enumerate(shapes)]

    def points(x: np.ndarray) -> list[np.ndarray]:
        vkc.kinematics(x)
        return [offsets[g] @ m.rotation.T + m.translation for g, m in enumerate(vkc.geom_data.oMg)]

    fastest = 0.0
    for x in configurations:
        for k in range(vkc.nq):
            dx = np.zeros(vkc.nq)
            dx[k] = step
            ahead, behind = points(x + dx), points(x - dx)
            for g in range(len(shapes)):
                speed = np.linalg.norm(ahead[g] - behind[g], axis=1).max() / (2 * step)
                assert speed <= levers[g, k] * (1 + 1e-6) + 1e-9, (shapes[g].name, k)
                fastest = max(fastest, speed / max(levers[g, k], 1e-9))
    return fastest
