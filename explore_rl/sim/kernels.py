"""Compiled inner loops (numba) for the two sequential computations on the per-step path:
the banded selected inverse used by the SLAM marginals and the virtual map's covariance-intersection
fold, which is order-dependent over poses."""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True)
def banded_inverse_band(cb, b):
    """Entries of A⁻¹ inside the band, from A's lower banded Cholesky factor ``cb``
    (``cb[d, j] = L[j+d, j]``). Returns ``Z`` with ``Z[d, i] = (A⁻¹)[i, i+d]`` (Takahashi recursion)."""
    n = cb.shape[1]
    z = np.zeros((b + 1, n))
    for i in range(n - 1, -1, -1):
        uii = cb[0, i]
        kmax = min(i + b, n - 1)
        for j in range(kmax, i - 1, -1):
            s = 0.0
            for k in range(i + 1, kmax + 1):
                if k <= j:
                    zk = z[j - k, k]
                else:
                    zk = z[k - j, j]
                s += cb[k - i, i] * zk
            if j == i:
                z[0, i] = (1.0 / uii - s) / uii
            else:
                z[j - i, i] = -s / uii
    return z


@njit(cache=True)
def _ci(a00, a01, a11, b00, b01, b11):
    """Covariance intersection of two 2×2 information matrices: the convex combination w·A + (1-w)·B,
    w in [0, 1], of maximum determinant. Never NaN (a flat or convex det curve picks an endpoint)."""
    da = a00 * a11 - a01 * a01
    db = b00 * b11 - b01 * b01
    # det(wA + (1-w)B) = da w² + db (1-w)² + c w (1-w), with c = tr(adj(A) B)
    c = a11 * b00 + a00 * b11 - 2.0 * a01 * b01
    d = da + db - c
    if da >= db:
        w, best = 1.0, da
    else:
        w, best = 0.0, db
    if d < 0.0:  # concave: interior stationary point is the maximum
        ws = 0.5 * (2.0 * db - c) / d
        if 0.0 < ws < 1.0:
            val = da * ws * ws + db * (1 - ws) * (1 - ws) + c * ws * (1 - ws)
            if val > best:
                w = ws
    return (w * a00 + (1 - w) * b00, w * a01 + (1 - w) * b01, w * a11 + (1 - w) * b11)


def covariance_intersection(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Python entry to the 2×2 covariance intersection of information matrices ``a`` and ``b``."""
    r = _ci(a[0, 0], a[0, 1], a[1, 1], b[0, 0], b[0, 1], b[1, 1])
    return np.array([[r[0], r[1]], [r[1], r[2]]])


@njit(cache=True)
def fold_virtual_landmarks(info, poses, pose_cov, pose_ok, pair_pose, pair_cell, centres, var_b, var_r):
    """Predict each (pose, cell) virtual landmark's information and fuse it into the cell, pairs in pose
    order: the first observation replaces the prior, later ones are fused by covariance intersection.

    Prediction (gtsam's bearing-range Jacobians, pose perturbed in its local frame):
    Σ = Hl⁻¹ (Rm + Hx Σx Hxᵀ) Hl⁻ᵀ with Hx = [[dy/r², -dx/r², -1], [-dx/r, -dy/r, 0]] and
    Hl⁻¹ = R · [[-dy, dx/r], [dx, dy/r]], (dx, dy) the cell in the robot frame.
    ``info`` (C, 3) holds packed (i00, i01, i11) and is updated in place."""
    updated = np.zeros(info.shape[0], dtype=np.bool_)
    for k in range(pair_pose.shape[0]):
        p = pair_pose[k]
        if not pose_ok[p]:
            continue
        cl = pair_cell[k]
        c, s = np.cos(poses[p, 2]), np.sin(poses[p, 2])
        gx, gy = centres[cl, 0] - poses[p, 0], centres[cl, 1] - poses[p, 1]
        dx, dy = c * gx + s * gy, -s * gx + c * gy
        r2 = dx * dx + dy * dy
        r = np.sqrt(r2)
        h0 = (dy / r2, -dx / r2, -1.0)
        h1 = (-dx / r, -dy / r, 0.0)
        s00, s01, s11 = var_b, 0.0, var_r
        for i in range(3):
            for j in range(3):
                q = pose_cov[p, i, j]
                s00 += h0[i] * q * h0[j]
                s01 += h0[i] * q * h1[j]
                s11 += h1[i] * q * h1[j]
        k00, k01 = -c * dy - s * dx, (c * dx - s * dy) / r
        k10, k11 = -s * dy + c * dx, (s * dx + c * dy) / r
        # Σ = K S Kᵀ
        a00 = k00 * s00 + k01 * s01
        a01 = k00 * s01 + k01 * s11
        a10 = k10 * s00 + k11 * s01
        a11 = k10 * s01 + k11 * s11
        c00 = a00 * k00 + a01 * k01
        c01 = a00 * k10 + a01 * k11
        c11 = a10 * k10 + a11 * k11
        det = c00 * c11 - c01 * c01
        i00, i01, i11 = c11 / det, -c01 / det, c00 / det
        if not updated[cl]:
            info[cl, 0], info[cl, 1], info[cl, 2] = i00, i01, i11
            updated[cl] = True
        else:
            f = _ci(info[cl, 0], info[cl, 1], info[cl, 2], i00, i01, i11)
            info[cl, 0], info[cl, 1], info[cl, 2] = f[0], f[1], f[2]
    return info


@njit(cache=True)
def banded_cholesky_solve(cb, rhs):
    """Solve A X = rhs for many right-hand sides at once, given A's lower banded Cholesky factor ``cb``
    (``cb[d, j] = L[j+d, j]``). LAPACK's pbtrs loops over the columns; this sweeps all of them per row."""
    b = cb.shape[0] - 1
    n, k = rhs.shape
    x = rhs.copy()
    for i in range(n):  # L y = rhs
        for j in range(max(0, i - b), i):
            lij = cb[i - j, j]
            for c in range(k):
                x[i, c] -= lij * x[j, c]
        inv = 1.0 / cb[0, i]
        for c in range(k):
            x[i, c] *= inv
    for i in range(n - 1, -1, -1):  # Lᵀ x = y
        for j in range(i + 1, min(n, i + b + 1)):
            lji = cb[j - i, i]
            for c in range(k):
                x[i, c] -= lji * x[j, c]
        inv = 1.0 / cb[0, i]
        for c in range(k):
            x[i, c] *= inv
    return x
