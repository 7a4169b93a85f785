"""The collision model's linearized signed distances, one row per pair: as a batch at one
configuration (:class:`DistanceRows`) and stacked along a trajectory for the SCO's QP
(:class:`TrajectoryRows`, each row at a waypoint t or at the fraction w of segment t).

A row is d(x) ~ d + g . dx with g = n^T (J_a(p_a) - J_b(p_b)): n the unit normal from b to a,
p_a and p_b the witness points. Kept as arrays, not one object per row: a plan linearizes about
10^5 rows, and their Python objects were a fifth of an open-door plan.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass

import numpy as np

__all__ = ["DistanceRow", "DistanceRows", "TrajectoryRows"]


@dataclass(frozen=True)
class DistanceRow:
    """One signed distance of the collision model at a configuration: ``distance`` (m, negative in
    penetration), its gradient d/dx (per unit of each coordinate), the pair's margin (m) and a
    label naming the pair."""

    distance: float
    gradient: np.ndarray  # d distance / d x
    margin: float
    label: str
    pair: int = -1


@dataclass(frozen=True)
class DistanceRows:
    """The rows of the pairs within range at one configuration: ``distances`` (k,) m,
    ``gradients`` (k, nv), ``margins`` (k,) m, ``pairs`` (k,) the collision model's pair
    indices, and ``names`` every pair's name by index (the model's, shared: the rows' own
    :attr:`labels` are looked up only when asked, as a failed plan's message does)."""

    distances: np.ndarray
    gradients: np.ndarray
    margins: np.ndarray
    pairs: np.ndarray
    names: Sequence[str]

    @staticmethod
    def empty(nv: int) -> DistanceRows:
        """No rows (of a chain with ``nv`` coordinates)."""
        return DistanceRows(np.zeros(0), np.zeros((0, nv)), np.zeros(0), np.zeros(0, int), ())

    @property
    def labels(self) -> list[str]:
        """The rows' pair names, in order."""
        return [self.names[i] for i in self.pairs.tolist()]

    def __len__(self) -> int:
        return len(self.distances)

    def __iter__(self) -> Iterator[DistanceRow]:
        for k in range(len(self)):
            yield DistanceRow(
                float(self.distances[k]),
                self.gradients[k],
                float(self.margins[k]),
                self.names[int(self.pairs[k])],
                int(self.pairs[k]),
            )

    def near(self) -> dict[int, float]:
        """Pair index -> distance (m), in the rows' order."""
        return dict(zip(self.pairs.tolist(), self.distances.tolist(), strict=True))

    def select(self, keep: np.ndarray) -> DistanceRows:
        """The rows where the boolean ``keep`` holds."""
        return DistanceRows(
            self.distances[keep],
            self.gradients[keep],
            self.margins[keep],
            self.pairs[keep],
            self.names,
        )

    def with_margins(self, margins: np.ndarray) -> DistanceRows:
        """The same rows held to ``margins`` (per pair of the collision model) instead."""
        return DistanceRows(
            self.distances, self.gradients, margins[self.pairs], self.pairs, self.names
        )


@dataclass(frozen=True)
class TrajectoryRows:
    """Rows along a trajectory: row i is at waypoint ``ts[i]`` (``ws[i]`` = 0) or at the point
    (1 - w) x_t + w x_{t+1} of segment t; ``gaps`` = distance - margin (m)."""

    ts: np.ndarray
    ws: np.ndarray
    gradients: np.ndarray
    gaps: np.ndarray

    @staticmethod
    def stack(parts: Sequence[tuple[int, float, DistanceRows]], nv: int) -> TrajectoryRows:
        """The rows of ``parts``, each a batch found at (t, w)."""
        parts = [(t, w, rows) for t, w, rows in parts if len(rows)]
        if not parts:
            return TrajectoryRows(np.zeros(0, int), np.zeros(0), np.zeros((0, nv)), np.zeros(0))
        sizes = [len(rows) for _, _, rows in parts]
        return TrajectoryRows(
            np.repeat(np.array([t for t, _, _ in parts], int), sizes),
            np.repeat(np.array([w for _, w, _ in parts], float), sizes),
            np.concatenate([rows.gradients for _, _, rows in parts]),
            np.concatenate([rows.distances - rows.margins for _, _, rows in parts]),
        )

    def __len__(self) -> int:
        return len(self.ts)
