"""The EM virtual map (SPEC §3.3-3.4): one virtual landmark per grid cell whose covariance is the
best (covariance-intersection fused) prediction from the observing poses' marginal covariances."""

from __future__ import annotations

import numpy as np

from .config import ExplorerConfig
from .kernels import fold_virtual_landmarks
from .occupancy import Visibility


def predicted_information(cfg: ExplorerConfig, poses: np.ndarray, pose_cov: np.ndarray, vis: Visibility,
                          centres: np.ndarray) -> np.ndarray:
    """(pairs, 3) packed 2×2 information (i00, i01, i11) of each cell's virtual landmark as predicted from
    one pose: Σ = Hl⁻¹ (Rm + Hx Σx Hxᵀ) Hl⁻ᵀ with gtsam's bearing-range Jacobians (local pose frame)."""
    s = cfg.sensor
    p = poses[vis.pose]
    c, sn = np.cos(p[:, 2]), np.sin(p[:, 2])
    gx, gy = centres[vis.cell, 0] - p[:, 0], centres[vis.cell, 1] - p[:, 1]
    dx, dy = c * gx + sn * gy, -sn * gx + c * gy  # cell in the robot frame
    r2 = dx * dx + dy * dy
    r = np.sqrt(r2)
    n = len(r)
    hx = np.zeros((n, 2, 3))
    hx[:, 0, 0], hx[:, 0, 1], hx[:, 0, 2] = dy / r2, -dx / r2, -1.0
    hx[:, 1, 0], hx[:, 1, 1] = -dx / r, -dy / r
    cov = np.einsum("nij,njk,nlk->nil", hx, pose_cov[vis.pose], hx)
    cov[:, 0, 0] += s.bearing_sigma ** 2
    cov[:, 1, 1] += s.range_sigma ** 2
    # Hl⁻¹ = R · [[-dy, dx/r], [dx, dy/r]]
    minv = np.empty((n, 2, 2))
    minv[:, 0, 0], minv[:, 0, 1], minv[:, 1, 0], minv[:, 1, 1] = -dy, dx / r, dx, dy / r
    rot = np.empty((n, 2, 2))
    rot[:, 0, 0], rot[:, 0, 1], rot[:, 1, 0], rot[:, 1, 1] = c, -sn, sn, c
    hl_inv = np.einsum("nij,njk->nik", rot, minv)
    sig = np.einsum("nij,njk,nlk->nil", hl_inv, cov, hl_inv)
    det = sig[:, 0, 0] * sig[:, 1, 1] - sig[:, 0, 1] * sig[:, 1, 0]
    return np.stack([sig[:, 1, 1] / det, -0.5 * (sig[:, 0, 1] + sig[:, 1, 0]) / det, sig[:, 0, 0] / det], -1)


def virtual_map_information(cfg: ExplorerConfig, n_cells: int, poses: np.ndarray, pose_cov: np.ndarray,
                            vis: Visibility, centres: np.ndarray) -> np.ndarray:
    """(cells, 3) packed information of every virtual landmark, rebuilt from all poses in order."""
    s = cfg.sensor
    info = np.zeros((n_cells, 3))
    info[:, 0] = info[:, 2] = 1.0 / cfg.map.sigma0 ** 2
    keep = vis.range > s.min_range  # the virtual map uses the full check (with the minimum range)
    vm_vis = Visibility(vis.pose[keep], vis.cell[keep], vis.bearing[keep], vis.range[keep])
    if len(vm_vis.pose) == 0:
        return info
    pair_info = predicted_information(cfg, poses, pose_cov, vm_vis, centres)
    # poses whose information determinant is < 1e-10 are skipped, as in the reference
    pose_ok = np.linalg.det(pose_cov) < 1e10
    return fold_virtual_landmarks(info, vm_vis.pose.astype(np.int64), vm_vis.cell.astype(np.int64),
                                  np.ascontiguousarray(pair_info), pose_ok)


def covariance_traces(info: np.ndarray) -> np.ndarray:
    """tr(Σ) of each packed 2×2 information matrix."""
    return (info[:, 0] + info[:, 2]) / (info[:, 0] * info[:, 2] - info[:, 1] ** 2)
