"""Where a carried object can go: placements on a support's top or a container's shelves."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from services.core.scene import SceneObject

__all__ = ["placement_candidates"]

RELEASE_HEIGHT = 0.015  # m above the surface (beyond the 1 cm margin); it settles when released


def placement_candidates(
    target: SceneObject,
    target_pose: pin.SE3,
    target_joints: dict[str, float],
    half_height: float,
    radius: float,
    toward: np.ndarray,
    occupied: list[np.ndarray],
    spacing: float = 0.08,
    edge: float = 0.06,
    limit: int = 8,
) -> list[pin.SE3]:
    """Upright poses of the object's centre on ``target``, nearest to ``toward`` first.

    Points keep ``radius + edge`` from the surface's edges and 2 radii + 4 cm from
    ``occupied`` (other objects' centres).
    """
    # (frame, height, min, max): a container's regions are in its own frame (a drawer's box)
    regions: list[tuple[pin.SE3, float, np.ndarray, np.ndarray]] = []
    if target.support is not None:
        s = target.support
        regions.append((target_pose, s.height, s.min, s.max))
    if target.container is not None:
        c = target.container
        frame = target.container_frame(target_pose, target_joints)
        regions.append((frame, float(c.min[2]), c.min[:2], c.max[:2]))
        regions += [(frame, shelf.height, shelf.min, shelf.max) for shelf in c.surfaces]
    out: list[tuple[float, pin.SE3]] = []
    margin = radius + edge
    for frame, height, lo, hi in regions:
        xs = np.arange(lo[0] + margin, hi[0] - margin + 1e-9, spacing)
        ys = np.arange(lo[1] + margin, hi[1] - margin + 1e-9, spacing)
        if xs.size == 0 or ys.size == 0:
            xs, ys = np.array([(lo[0] + hi[0]) / 2]), np.array([(lo[1] + hi[1]) / 2])
        for x in xs:
            for y in ys:
                local = np.array([x, y, height + half_height + RELEASE_HEIGHT])
                world = frame.act(local)
                if any(np.linalg.norm(world[:2] - o[:2]) < 2 * radius + 0.04 for o in occupied):
                    continue
                if target.container is not None and target.support is None:
                    ceiling = min(
                        [
                            h
                            for h in (
                                *target.container.surface_heights,
                                float(target.container.max[2]),
                            )
                            if h > height
                        ],
                        default=float(target.container.max[2]),
                    )
                    if ceiling - height < 2 * half_height + 0.05:
                        continue
                yaw = pin.rpy.matrixToRpy(frame.rotation)[2]
                pose = pin.SE3(pin.rpy.rpyToMatrix(0, 0, yaw), world)
                out.append((float(np.linalg.norm(world[:2] - toward[:2])), pose))
    out.sort(key=lambda item: item[0])
    return [pose for _, pose in out[:limit]]
