"""Occupancy grid and virtual map built together from one belief (poses, covariances, landmarks)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .config import ExplorerConfig
from .geometry import Grid
from .occupancy import Visibility, occupancy_logodds, probabilities, visibility
from .virtual_map import covariance_traces, virtual_map_information


@dataclass
class MapContext:
    """The fixed grid of an episode: geometry, cell centres and the inner-map mask."""

    cfg: ExplorerConfig
    grid: Grid
    centres: np.ndarray
    inner: np.ndarray

    @classmethod
    def for_config(cls, cfg: ExplorerConfig) -> MapContext:
        grid = Grid.for_map(cfg.world.map_size, cfg.world.padding, cfg.map.resolution)
        return cls(cfg, grid, grid.centres(), grid.inner_mask())

    def occupancy(self, poses: np.ndarray, landmarks: np.ndarray) -> np.ndarray:
        """Occupancy probabilities (flat) of the belief's mean map."""
        return self._probabilities(visibility(self.grid, self.cfg, poses, self.centres), landmarks)

    def _probabilities(self, vis: Visibility, landmarks: np.ndarray) -> np.ndarray:
        return probabilities(occupancy_logodds(self.grid, self.cfg, vis, landmarks))

    def visibility(self, poses: np.ndarray, first_index: int = 0, base: Visibility | None = None) -> Visibility:
        """(pose, cell) pairs of ``poses``, numbered from ``first_index`` and appended to ``base``."""
        vis = visibility(self.grid, self.cfg, poses, self.centres)
        vis.pose += first_index
        if base is None:
            return vis
        return Visibility(*(np.concatenate([getattr(base, f), getattr(vis, f)]) for f in Visibility.FIELDS))

    def build(self, poses: np.ndarray, pose_cov: np.ndarray, landmarks: np.ndarray,
              vis: Visibility | None = None) -> tuple[np.ndarray, np.ndarray]:
        """(occupancy probabilities, virtual-landmark covariance traces), both flat over the grid.
        ``vis`` may hold the pairs of all ``poses`` already (e.g. cached past poses + a plan's new ones)."""
        vis = visibility(self.grid, self.cfg, poses, self.centres) if vis is None else vis
        prob = self._probabilities(vis, landmarks)
        info = virtual_map_information(self.cfg, self.grid.size, poses, pose_cov, vis, self.centres)
        return prob, covariance_traces(info)

    def distance_weight(self, prob: np.ndarray) -> float:
        """w_d, decaying from w0 to w1 with the share of known-free cells (padding included)."""
        r = self.cfg.reward
        f_known = float((prob < r.occupancy_threshold).mean())
        return r.distance_weight0 - (r.distance_weight0 - r.distance_weight1) * f_known

    def utility(self, prob: np.ndarray, traces: np.ndarray, distance: float) -> float:
        """Σ tr(Σ_vl) over all cells + w_d·distance."""
        return float(traces.sum()) + self.distance_weight(prob) * distance
