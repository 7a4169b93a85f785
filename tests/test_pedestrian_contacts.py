"""The simulator's robot-sphere against pedestrian-cylinder distances, in closed form (the
signed distance of the sphere's centre to the upright cylinder, less its radius): coal's
answer for the pairs apart, and for the pairs that overlap the least translation that
separates them, min over directions u of h_cyl(u) + r - u . c (h the cylinder's support
function), with people beside, above, below and inside the spheres. coal's EPA overstates
deep overlaps with a cylinder (0.33 m where moving the sphere up by 0.17 m frees it)."""

from __future__ import annotations

import coal
import numpy as np
import pinocchio as pin
import pytest

from services.core.collision import pair_distance
from services.core.robot_model import load_robot
from services.sim.contacts import ContactChecker


def _directions(count: int = 40000) -> np.ndarray:
    """Unit vectors spread evenly over the sphere (a Fibonacci lattice)."""
    k = np.arange(count) + 0.5
    z = 1 - 2 * k / count
    phi = np.pi * (1 + 5**0.5) * k
    rho = np.sqrt(1 - z * z)
    return np.stack([rho * np.cos(phi), rho * np.sin(phi), z], axis=1)


# the support function has kinks along the axis and across the equator, where the least
# translation lies for a sphere freed through a cap or through the side: those directions
# exactly, besides the lattice
_RING = np.linspace(0.0, 2 * np.pi, 3600, endpoint=False)
DIRECTIONS = np.vstack(
    [
        _directions(),
        [[0.0, 0.0, 1.0], [0.0, 0.0, -1.0]],
        np.stack([np.cos(_RING), np.sin(_RING), np.zeros_like(_RING)], axis=1),
    ]
)


def _overlap(centre, r, xy, radius, height) -> float:
    """The least translation (m) that separates a sphere from an upright cylinder it overlaps:
    over every direction u, the cylinder's support h(u) = u . p + R |u_xy| + h / 2 |u_z|,
    plus r, less u . c."""
    u = DIRECTIONS
    p = np.array([xy[0], xy[1], height / 2])
    support = u @ p + radius * np.hypot(u[:, 0], u[:, 1]) + height / 2 * np.abs(u[:, 2])
    return float((support + r - u @ centre).min())


def _reference_pairs(robot, q, pedestrians):
    """Per (person, sphere), the signed distance: coal's for pairs apart, minus the least
    separating translation for pairs that overlap."""
    centres = robot.sphere_centers(q)
    out = np.empty((len(pedestrians), len(robot.spheres)))
    for p, (_, xy, radius, height) in enumerate(pedestrians):
        cylinder = coal.Cylinder(radius, height)
        at = pin.SE3(np.eye(3), np.array([xy[0], xy[1], height / 2]))
        for k, sphere in enumerate(robot.spheres):
            res = pair_distance(
                coal.Sphere(sphere.radius), pin.SE3(np.eye(3), centres[k]), cylinder, at
            )
            out[p, k] = res.distance
            if res.distance < 0.0:
                out[p, k] = -_overlap(centres[k], sphere.radius, xy, radius, height)
    return out


@pytest.mark.parametrize("nearest", [True, False])
def test_the_pedestrian_contacts_and_nearest_distance_are_coals(nearest):
    robot = load_robot()
    checker = ContactChecker(robot)
    rng = np.random.default_rng(7)
    touched = 0
    for _ in range(60):
        q = np.concatenate([[0.0, 0.0, rng.uniform(-np.pi, np.pi)], rng.uniform(-2.5, 2.5, 6)])
        centres = robot.sphere_centers(q)
        people = []
        for p in range(int(rng.integers(1, 7))):
            near = centres[rng.integers(len(centres))][:2]  # by some sphere, or further off
            xy = near + rng.normal(scale=rng.choice([0.1, 0.4, 1.0]), size=2)
            height = float(rng.choice([1.7, 0.4]))  # a short one: spheres above its top
            people.append((f"p{p}", xy, float(rng.uniform(0.15, 0.3)), height))
        exact = _reference_pairs(robot, q, people)
        contacts, smallest = checker.check(q, [], people, nearest=nearest)
        expected = {
            (f"{robot.spheres[k].link}#{k}", f"pedestrian:{people[p][0]}")
            for p, k in zip(*np.nonzero(exact < checker.threshold), strict=True)
        }
        assert {(c.a, c.b) for c in contacts} == expected
        for c in contacts:
            k, p = int(c.a.split("#")[1]), int(c.b.split(":p")[1])
            # the sampled directions miss the least one by a little: they overstate the depth
            assert exact[p, k] - 1e-9 <= c.distance <= exact[p, k] + 1e-3
        touched += bool(expected)
        if nearest:
            assert smallest == pytest.approx(min(checker.horizon, exact.min()), abs=1e-3)
        elif expected:
            assert smallest == pytest.approx(exact.min(), abs=1e-3)
    assert 5 < touched < 55  # some configurations touch someone, some do not
