"""Frontier cells and the candidate actions (SPEC §4.1): the robot's nearest frontier, then each mapped
landmark's nearest frontier, de-duplicated."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .config import ExplorerConfig
from .geometry import Grid


@dataclass
class Candidates:
    """Candidate frontiers: cell centres (F, 2), flat cells (F,), and association lists
    (0 = the robot, ip + 1 = the ip-th mapped landmark in ascending key order)."""

    positions: np.ndarray
    cells: np.ndarray
    associations: list[list[int]] = field(default_factory=list)

    def __len__(self) -> int:
        return len(self.cells)


def frontier_cells(grid: Grid, cfg: ExplorerConfig, prob: np.ndarray, inner: np.ndarray) -> np.ndarray:
    """Flat indices (row-major) of free inner cells with >= k never-seen cells in their 3×3 window."""
    m = cfg.map
    p = prob.reshape(grid.rows, grid.cols)
    unknown = ((p > m.frontier_unknown_low) & (p < m.frontier_unknown_high)).astype(np.int32)
    padded = np.pad(unknown, 1)
    count = sum(padded[1 + dr: 1 + dr + grid.rows, 1 + dc: 1 + dc + grid.cols]
                for dr in (-1, 0, 1) for dc in (-1, 0, 1)) - unknown
    ok = (p < m.frontier_free_below) & (count >= m.frontier_min_unknown_neighbours)
    return np.nonzero(ok.ravel() & inner)[0]


def candidates(grid: Grid, frontiers: np.ndarray, centres: np.ndarray, robot_xy: np.ndarray,
               landmarks: np.ndarray) -> Candidates:
    """Nearest frontier to the robot, then each landmark's nearest (first strict minimum, row-major)."""
    if len(frontiers) == 0:
        return Candidates(np.zeros((0, 2)), np.zeros(0, np.int64), [])
    fc = centres[frontiers]
    sources = np.vstack([np.asarray(robot_xy, float)[None, :2], landmarks.reshape(-1, 2)])
    nearest = np.argmin(((sources[:, None, :] - fc[None, :, :]) ** 2).sum(-1), axis=1)
    cells, assoc, slot = [], [], {}
    for src, j in enumerate(nearest.tolist()):
        if j in slot:
            assoc[slot[j]].append(src)
        else:
            slot[j] = len(cells)
            cells.append(j)
            assoc.append([src])
    idx = np.asarray(cells, np.int64)
    return Candidates(fc[idx], frontiers[idx], assoc)
