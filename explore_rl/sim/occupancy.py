"""Occupancy grid rebuilt from the SLAM estimate (SPEC §3.2), vectorised over poses × nearby cells.

There is no ray casting (point landmarks never occlude): a cell is observed by a pose when its centre
is within the sensor range and outside the rear blind wedge. Order does not matter once the per-cell
updates are counted: a free cell ends at max(MIN, n·FREE) after n observations, a landmark cell at
min(cap, OCC·(1 + n)).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .config import ExplorerConfig
from .geometry import Grid, bearing_range


def logodds(p: float) -> float:
    """log(p / (1 - p))."""
    return float(np.log(p / (1.0 - p)))


@dataclass
class Visibility:
    """(pose, cell) pairs with the cell centre in sensor range of the pose, in pose order."""

    pose: np.ndarray
    cell: np.ndarray
    bearing: np.ndarray
    range: np.ndarray

    FIELDS = ("pose", "cell", "bearing", "range")


def visibility(grid: Grid, cfg: ExplorerConfig, poses: np.ndarray, centres: np.ndarray) -> Visibility:
    """Pairs passing the range check without the minimum range (the occupancy map's check)."""
    s = cfg.sensor
    pi, ci = grid.cells_near(poses[:, :2], s.max_range)
    b, r = bearing_range(poses[pi], centres[ci])
    ok = np.abs(b) < s.max_bearing
    return Visibility(pi[ok], ci[ok], b[ok], r[ok])


def occupancy_logodds(grid: Grid, cfg: ExplorerConfig, vis: Visibility, landmarks: np.ndarray) -> np.ndarray:
    """Flat log-odds of every cell from the visibility pairs and the estimated landmark positions."""
    m = cfg.map
    free, occ = logodds(m.free_prob), -logodds(m.free_prob)
    n_obs = np.bincount(vis.cell, minlength=grid.size).astype(float)
    lo = np.maximum(logodds(m.min_prob), n_obs * free)
    if len(landmarks):
        cells = np.unique(grid.cell_of(landmarks))
        lo[cells] = np.minimum(m.occupied_logodds_cap, occ * (1.0 + n_obs[cells]))
    return lo


def probabilities(lo: np.ndarray) -> np.ndarray:
    """Occupancy probabilities from log-odds."""
    return 1.0 / (1.0 + np.exp(-lo))


def explored_fraction(grid: Grid, cfg: ExplorerConfig, prob: np.ndarray, inner: np.ndarray) -> float:
    """Fraction of inner cells known free or occupied (p < 0.49 or p > 0.6, SPEC §1.7)."""
    m = cfg.map
    known = (prob < m.explored_low) | (prob > m.explored_high)
    return float(known[inner].sum()) / float(inner.sum())
