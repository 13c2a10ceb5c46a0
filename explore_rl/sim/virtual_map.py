"""The EM virtual map (SPEC §3.3-3.4): one virtual landmark per grid cell whose covariance is the
best (covariance-intersection fused) prediction from the observing poses' marginal covariances."""

from __future__ import annotations

import numpy as np

from .config import ExplorerConfig
from .kernels import fold_virtual_landmarks
from .occupancy import Visibility


def virtual_map_information(cfg: ExplorerConfig, n_cells: int, poses: np.ndarray, pose_cov: np.ndarray,
                            vis: Visibility, centres: np.ndarray) -> np.ndarray:
    """(cells, 3) packed 2×2 information (i00, i01, i11) of every virtual landmark, rebuilt from all
    poses in order (the kernel predicts each pose's view of each cell and fuses them)."""
    s = cfg.sensor
    info = np.zeros((n_cells, 3))
    info[:, 0] = info[:, 2] = 1.0 / cfg.map.sigma0 ** 2
    keep = vis.range > s.min_range  # the virtual map uses the full check (with the minimum range)
    if not keep.any():
        return info
    # poses whose information determinant is < 1e-10 are skipped, as in the reference
    pose_ok = np.linalg.det(pose_cov) < 1e10
    return fold_virtual_landmarks(info, np.ascontiguousarray(poses, dtype=float),
                                  np.ascontiguousarray(pose_cov, dtype=float), pose_ok,
                                  vis.pose[keep].astype(np.int64), vis.cell[keep].astype(np.int64), centres,
                                  s.bearing_sigma ** 2, s.range_sigma ** 2)


def covariance_traces(info: np.ndarray) -> np.ndarray:
    """tr(Σ) of each packed 2×2 information matrix."""
    return (info[:, 0] + info[:, 2]) / (info[:, 0] * info[:, 2] - info[:, 1] ** 2)
