"""Landmark SLAM on gtsam iSAM2 (SPEC §2), with the marginal covariances of every pose and landmark
recovered in one joint solve of the linearised graph.

Variables are ``x_i`` (poses) and ``l_k`` (landmarks, k = ground-truth key). Covariances are in gtsam's
local (body) frame for poses, [x, y, θ] order, as in the reference.
"""

from __future__ import annotations

import gtsam
import numpy as np
import scipy.sparse as sp
from gtsam.symbol_shorthand import L, X
from scipy.linalg import cholesky_banded

from .config import ExplorerConfig
from .geometry import compose, transform_from
from .kernels import banded_cholesky_solve, banded_inverse_band
from .world import Measurements

POSE_BAND = 5  # a chain of 3×3 blocks is banded with half-bandwidth 5


class Marginals:
    """Marginal covariances at the current estimate; the joint covariance of the active set (current
    pose, landmarks) and its cross-covariance with every pose — what belief-space prediction needs —
    are computed on first use only (per-step metrics need just the marginals)."""

    def __init__(self, pose_cov: np.ndarray, landmark_cov: np.ndarray, cross_fn):
        self.pose_cov = pose_cov  # (T, 3, 3)
        self.landmark_cov = landmark_cov  # (L, 2, 2), landmarks in ascending key order
        self._cross_fn, self._cross = cross_fn, None

    def _ensure(self) -> tuple[np.ndarray, np.ndarray]:
        if self._cross is None:
            self._cross = self._cross_fn()
            self._cross_fn = None
        return self._cross

    @property
    def active_cov(self) -> np.ndarray:
        """(3 + 2L, 3 + 2L): joint covariance of (current pose, landmarks)."""
        return self._ensure()[0]

    @property
    def pose_active_cross(self) -> np.ndarray:
        """(T, 3, 3 + 2L): Cov(pose_i, (current pose, landmarks))."""
        return self._ensure()[1]


class SlamFailure(RuntimeError):
    """The SLAM problem is degenerate even when re-solved in batch (the episode cannot continue)."""


class Slam:
    """iSAM2 back end: prior, odometry and bearing-range factors, one update per step."""

    def __init__(self, cfg: ExplorerConfig, start_pose: np.ndarray):
        self.cfg = cfg
        m, s = cfg.motion, cfg.sensor
        self.odom_noise = gtsam.noiseModel.Diagonal.Sigmas(
            np.array([m.translation_sigma, m.translation_sigma, m.rotation_sigma]))
        self.meas_noise = gtsam.noiseModel.Diagonal.Sigmas(np.array([s.bearing_sigma, s.range_sigma]))
        self.isam = gtsam.ISAM2()
        self.graph = gtsam.NonlinearFactorGraph()  # every factor, for linearisation and copies
        prior_info = np.diag([1 / m.prior_xy_sigma ** 2, 1 / m.prior_xy_sigma ** 2, 1 / m.prior_theta_sigma ** 2])
        prior = gtsam.PriorFactorPose2(X(0), gtsam.Pose2(*start_pose),
                                       gtsam.noiseModel.Gaussian.Information(prior_info))
        self.graph.add(prior)
        values = gtsam.Values()
        values.insert(X(0), gtsam.Pose2(*start_pose))
        self._pending = (gtsam.NonlinearFactorGraph(), values)
        self._pending[0].add(prior)
        self.odometry: list[np.ndarray] = []  # commanded odom of edge (i-1, i)
        self.meas_pose: list[int] = []  # per bearing-range factor: pose index, landmark key, measured range
        self.meas_key: list[int] = []
        self.meas_range: list[float] = []
        self.landmark_keys = np.zeros(0, np.int64)  # mapped, ascending
        self.poses = np.asarray(start_pose, float)[None, :].copy()
        self.landmarks = np.zeros((0, 2))
        self._marginals: Marginals | None = None
        self._estimate: gtsam.Values | None = None
        self.resolves = 0  # batch re-solves after an indeterminate incremental update

    @property
    def num_poses(self) -> int:
        return len(self.poses)

    @property
    def has_marginals(self) -> bool:
        """Whether the marginals of the current estimate are already computed."""
        return self._marginals is not None

    def odometry_array(self) -> np.ndarray:
        """(T-1, 3) commanded odometry of the pose chain."""
        return np.asarray(self.odometry, dtype=float).reshape(-1, 3)

    def measurement_arrays(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Per bearing-range factor: pose index, landmark key, measured range."""
        return (np.asarray(self.meas_pose, np.int64), np.asarray(self.meas_key, np.int64),
                np.asarray(self.meas_range, float))

    @property
    def pose(self) -> np.ndarray:
        """Current pose estimate (x, y, θ)."""
        return self.poses[-1]

    def add_odometry(self, odom: np.ndarray) -> None:
        """New pose x_t with a Between factor on the commanded odometry."""
        t = self.num_poses
        graph, values = self._pending
        f = gtsam.BetweenFactorPose2(X(t - 1), X(t), gtsam.Pose2(*odom), self.odom_noise)
        graph.add(f)
        self.graph.add(f)
        guess = compose(self.poses[-1], odom)
        values.insert(X(t), gtsam.Pose2(*guess))
        self.poses = np.vstack([self.poses, guess])
        self.odometry.append(np.asarray(odom, float))

    def add_measurements(self, z: Measurements) -> None:
        """Bearing-range factors from the newest pose; first sightings initialise the landmark."""
        t = self.num_poses - 1
        graph, values = self._pending
        known = set(self.landmark_keys.tolist())
        new_keys, new_pts = [], []
        for k, b, r in zip(z.keys.tolist(), z.bearings.tolist(), z.ranges.tolist(), strict=True):
            f = gtsam.BearingRangeFactor2D(X(t), L(k), gtsam.Rot2(b), r, self.meas_noise)
            graph.add(f)
            self.graph.add(f)
            self.meas_pose.append(t)
            self.meas_key.append(k)
            self.meas_range.append(r)
            if k not in known:
                p = transform_from(self.poses[-1], np.array([r * np.cos(b), r * np.sin(b)]))
                values.insert(L(k), gtsam.Point2(*p))
                known.add(k)
                new_keys.append(k)
                new_pts.append(p)
        if new_keys:
            keys = np.concatenate([self.landmark_keys, new_keys])
            pts = np.vstack([self.landmarks, new_pts])
            order = np.argsort(keys, kind="stable")
            self.landmark_keys, self.landmarks = keys[order], pts[order]

    def update(self) -> None:
        """One iSAM2 update with the pending factors, then read the estimate back. If iSAM2 finds the
        incremental system indeterminate (ill-conditioned after partial relinearisation), the whole graph
        is re-solved: Levenberg-Marquardt from the current estimate, then a fresh iSAM2 at that point."""
        graph, values = self._pending
        try:
            self.isam.update(graph, values)
        except RuntimeError as e:
            if "ndeterminate" not in str(e):
                raise
            self._resolve(values)
            self.resolves += 1
        self._pending = (gtsam.NonlinearFactorGraph(), gtsam.Values())
        est = self.isam.calculateEstimate()
        self.poses = gtsam.utilities.extractPose2(est)
        if len(self.landmark_keys):
            self.landmarks = gtsam.utilities.extractPoint2(est)
        self._estimate = est
        self._marginals = None

    def _resolve(self, new_values: gtsam.Values) -> None:
        """Batch re-solve of all factors (the recovery path of ``update``); raises ``SlamFailure`` if the
        full problem is degenerate too."""
        initial = gtsam.Values(self._estimate) if self._estimate is not None else gtsam.Values()
        initial.insert(new_values)
        try:
            params = gtsam.LevenbergMarquardtParams()
            params.setMaxIterations(20)
            est = gtsam.LevenbergMarquardtOptimizer(self.graph, initial, params).optimize()
            self.isam = gtsam.ISAM2()
            self.isam.update(self.graph, est)
        except RuntimeError as e:
            raise SlamFailure(f"SLAM could not be solved even in batch: {e}") from e

    def copy_resolved(self) -> Slam:
        """An independent copy on a fresh iSAM2 batch-solved from all factors (SPEC §2.6)."""
        new = Slam.__new__(Slam)
        new.__dict__.update(self.__dict__)
        new.isam = gtsam.ISAM2()
        new.isam.update(self.graph, self._estimate)
        new.graph = gtsam.NonlinearFactorGraph(self.graph)
        new._pending = (gtsam.NonlinearFactorGraph(), gtsam.Values())
        new.odometry = list(self.odometry)
        new.meas_pose, new.meas_key, new.meas_range = list(self.meas_pose), list(self.meas_key), list(self.meas_range)
        new._marginals = self._marginals
        return new

    # ------------------------------------------------------------------ marginals
    def information_matrix(self) -> sp.csr_matrix:
        """Λ = JᵀJ of the graph linearised at the estimate, variables ordered [poses x0..xt, landmarks]."""
        jac = self.graph.linearize(self._estimate).sparseJacobian_()
        rows, cols, vals = jac[0].astype(np.int64) - 1, jac[1].astype(np.int64) - 1, jac[2]
        nl, npose = 2 * len(self.landmark_keys), 3 * self.num_poses
        keep = cols < nl + npose  # the last column is the right-hand side b
        rows, cols, vals = rows[keep], cols[keep], vals[keep]
        # gtsam orders columns by key: landmarks ('l') before poses ('x'); move poses first
        cols = np.where(cols >= nl, cols - nl, cols + npose)
        j = sp.csr_matrix((vals, (rows, cols)), shape=(int(rows.max()) + 1, nl + npose))
        return (j.T @ j).tocsr()

    def marginals(self) -> Marginals:
        """Marginal covariances of every pose and landmark (cached until the next update).

        Schur complement onto the landmarks: the pose block A is block-tridiagonal, so it is factorised
        as a banded Cholesky; its in-band inverse (selected inversion) gives the pose blocks, and a small
        dense 2L×2L solve gives the landmark part and its correction."""
        if self._marginals is not None:
            return self._marginals
        lam = self.information_matrix()
        t, nl = self.num_poses, 2 * len(self.landmark_keys)
        n3 = 3 * t
        a = lam[:n3, :n3]
        ab = np.zeros((POSE_BAND + 1, n3))
        for d in range(min(POSE_BAND + 1, n3)):
            ab[d, : n3 - d] = a.diagonal(-d)
        cb = cholesky_banded(ab, lower=True)
        zb = banded_inverse_band(cb, POSE_BAND)
        idx = 3 * np.arange(t)
        pose_cov = np.empty((t, 3, 3))
        for r in range(3):
            for c in range(r, 3):
                pose_cov[:, r, c] = pose_cov[:, c, r] = zb[c - r, idx + r]
        e_t = np.zeros((n3, 3))
        e_t[n3 - 3:, :] = np.eye(3)
        if nl == 0:
            def cross_no_landmarks():
                c = banded_cholesky_solve(cb, e_t).reshape(t, 3, 3)  # A⁻¹ columns of the current pose
                return c[-1].copy(), c

            self._marginals = Marginals(pose_cov, np.zeros((0, 2, 2)), cross_no_landmarks)
            return self._marginals
        b = lam[:n3, n3:].tocsc()
        c = lam[n3:, n3:].toarray()
        xm = banded_cholesky_solve(cb, b.toarray())  # A⁻¹B
        s_ll = np.linalg.inv(c - np.asarray(b.T @ xm))
        s_ll = 0.5 * (s_ll + s_ll.T)
        w = (xm @ np.linalg.cholesky(s_ll)).reshape(t, 3, nl)
        pose_cov += np.einsum("tak,tbk->tab", w, w)
        landmark_cov = np.stack([s_ll[2 * i:2 * i + 2, 2 * i:2 * i + 2] for i in range(nl // 2)])

        def cross():  # Cov(pose_i, x_t) and Cov(pose_i, landmarks)
            xs = xm @ s_ll  # (3T, 2L)
            cov_px = banded_cholesky_solve(cb, e_t) + xs @ xm[n3 - 3:, :].T
            cov_pl = -xs
            both = np.concatenate([cov_px, cov_pl], axis=1).reshape(t, 3, 3 + nl)
            active = np.empty((3 + nl, 3 + nl))
            active[:3, :] = both[-1]
            active[3:, :3] = cov_pl[n3 - 3:, :].T
            active[3:, 3:] = s_ll
            return active, both

        self._marginals = Marginals(pose_cov, landmark_cov, cross)
        return self._marginals
