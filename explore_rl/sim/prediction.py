"""Belief-space forward simulation of a candidate path (the fast ``predict`` reward and the EM planner).

The path's new poses and expected (noise-free) measurements are added, linearised at the predicted
estimates, to the information of the *active* set a = (current pose, the mapped landmarks the path
sees); nothing is re-solved. Past poses are conditionally independent of the new factors given a, so their marginals
shrink by a low-rank correction through Cov(pose_i, a):  Σ'_ii = Σ_ii − G_i (Σ_aa − Σ'_aa) G_iᵀ,
G = Cov(·, a) Σ_aa⁻¹.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .config import ExplorerConfig
from .geometry import adjoint_inverse, bearing_range, compose, transform_from
from .slam import Marginals


@dataclass
class PredictedBelief:
    """Poses (old + new), their marginal covariances, and landmarks (mapped + newly seen)."""

    poses: np.ndarray
    pose_cov: np.ndarray
    landmarks: np.ndarray


class BeliefPredictor:
    """Belief-space prediction of candidate plans from one decision point's estimates and marginals.

    Only the active variables a plan touches (the current pose and the mapped landmarks it sees) enter
    the small joint solve; every other variable is conditionally independent of the new factors given
    them, so the restricted correction is exact for the linear-Gaussian model."""

    def __init__(self, cfg: ExplorerConfig, poses: np.ndarray, landmarks: np.ndarray, landmark_keys: np.ndarray,
                 marg: Marginals):
        self.cfg = cfg
        self.poses, self.landmarks, self.landmark_keys, self.marg = poses, landmarks, landmark_keys, marg
        m, s = cfg.motion, cfg.sensor
        self.odom_w = np.diag([1 / m.translation_sigma ** 2, 1 / m.translation_sigma ** 2, 1 / m.rotation_sigma ** 2])
        self.meas_w = np.diag([1 / s.bearing_sigma ** 2, 1 / s.range_sigma ** 2])

    def predict(self, odoms: np.ndarray, truth: tuple[np.ndarray, np.ndarray] | None) -> PredictedBelief:
        """Predict the belief after executing ``odoms``. ``truth`` = (true pose, true landmarks) decides
        which landmarks are seen (the oracle reward); ``None`` uses only the estimates (EM planner)."""
        s = self.cfg.sensor
        nl, k = len(self.landmarks), len(odoms)
        est = np.empty((k, 3))
        prev = self.poses[-1]
        for j in range(k):
            prev = compose(prev, odoms[j])
            est[j] = prev
        # which landmark each new pose sees, and where a newly seen one would be initialised
        lm_est = list(self.landmarks)
        lm_index: dict[int, int] = {}  # truth key (or estimate index) -> variable slot among landmarks
        meas: list[tuple[int, int]] = []  # (new pose j, landmark slot)
        if truth is not None:
            true_pose, true_lm = truth
            lm_index = {int(key): i for i, key in enumerate(self.landmark_keys)}
            tp = true_pose
            for j in range(k):
                tp = compose(tp, odoms[j])
                b, r = bearing_range(tp[None, :], true_lm)
                for key in np.nonzero((r > s.min_range) & (r < s.max_range) & (np.abs(b) < s.max_bearing))[0]:
                    key = int(key)
                    if key not in lm_index:
                        lm_index[key] = len(lm_est)
                        lm_est.append(transform_from(est[j], np.array([r[key] * np.cos(b[key]),
                                                                       r[key] * np.sin(b[key])])))
                    meas.append((j, lm_index[key]))
        elif nl:
            for j in range(k):
                b, r = bearing_range(est[j][None, :], self.landmarks)
                for i in np.nonzero((r > s.min_range) & (r < s.max_range) & (np.abs(b) < s.max_bearing))[0]:
                    meas.append((j, int(i)))
        # the touched active set a': current pose + mapped landmarks seen on the path
        touched = sorted({i for _, i in meas if i < nl})
        ix = np.array([0, 1, 2] + [3 + 2 * i + d for i in touched for d in (0, 1)], dtype=np.int64)
        slot_of = {i: 3 + 2 * n for n, i in enumerate(touched)}
        na = len(ix)
        n_new_lm = len(lm_est) - nl
        dim = na + 3 * k + 2 * n_new_lm
        prior_cov = self.marg.active_cov[np.ix_(ix, ix)]
        prior_info = np.linalg.inv(prior_cov)
        lam = np.zeros((dim, dim))
        lam[:na, :na] = 0.5 * (prior_info + prior_info.T)

        def pose_slot(j: int) -> int:  # j = -1 is the current pose
            return 0 if j < 0 else na + 3 * j

        def lm_slot(i: int) -> int:
            return slot_of[i] if i < nl else na + 3 * k + 2 * (i - nl)

        for j in range(k):
            h1 = -adjoint_inverse(odoms[j])
            a, b_ = pose_slot(j - 1), pose_slot(j)
            lam[a:a + 3, a:a + 3] += h1.T @ self.odom_w @ h1
            lam[a:a + 3, b_:b_ + 3] += h1.T @ self.odom_w
            lam[b_:b_ + 3, a:a + 3] += self.odom_w @ h1
            lam[b_:b_ + 3, b_:b_ + 3] += self.odom_w
        for j, i in meas:
            hx, hl = bearing_range_jacobians(est[j], lm_est[i])
            a, b_ = pose_slot(j), lm_slot(i)
            lam[a:a + 3, a:a + 3] += hx.T @ self.meas_w @ hx
            lam[a:a + 3, b_:b_ + 2] += hx.T @ self.meas_w @ hl
            lam[b_:b_ + 2, a:a + 3] += hl.T @ self.meas_w @ hx
            lam[b_:b_ + 2, b_:b_ + 2] += hl.T @ self.meas_w @ hl
        cov = np.linalg.inv(lam)
        drop = prior_cov - cov[:na, :na]
        gain = self.marg.pose_active_cross[:, :, ix] @ prior_info  # (T, 3, na)
        old = self.marg.pose_cov - np.einsum("tia,ab,tjb->tij", gain, drop, gain)
        new = np.zeros((k, 3, 3))
        for j in range(k):
            new[j] = cov[na + 3 * j: na + 3 * j + 3, na + 3 * j: na + 3 * j + 3]
        return PredictedBelief(np.vstack([self.poses, est]), np.concatenate([old, new]),
                               np.asarray(lm_est).reshape(-1, 2))


def bearing_range_jacobians(pose: np.ndarray, point: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """gtsam's bearing-range Jacobians: wrt the pose (local perturbation, 2×3) and the point (2×2)."""
    c, s = np.cos(pose[2]), np.sin(pose[2])
    gx, gy = point[0] - pose[0], point[1] - pose[1]
    dx, dy = c * gx + s * gy, -s * gx + c * gy
    r2 = dx * dx + dy * dy
    r = np.sqrt(r2)
    hx = np.array([[dy / r2, -dx / r2, -1.0], [-dx / r, -dy / r, 0.0]])
    m = np.array([[-dy / r2, dx / r2], [dx / r, dy / r]])
    return hx, m @ np.array([[c, s], [-s, c]])
