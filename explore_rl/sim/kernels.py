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
def fold_virtual_landmarks(info, pair_pose, pair_cell, pair_info, pose_ok):
    """Fuse per-(pose, cell) predicted information matrices into the cells' information, pairs in pose
    order: the first observation replaces the prior, later ones are fused by covariance intersection.
    ``info`` (C, 3) holds (i00, i01, i11) and is updated in place."""
    updated = np.zeros(info.shape[0], dtype=np.bool_)
    for k in range(pair_pose.shape[0]):
        if not pose_ok[pair_pose[k]]:
            continue
        c = pair_cell[k]
        if not updated[c]:
            info[c, 0] = pair_info[k, 0]
            info[c, 1] = pair_info[k, 1]
            info[c, 2] = pair_info[k, 2]
            updated[c] = True
        else:
            r = _ci(info[c, 0], info[c, 1], info[c, 2], pair_info[k, 0], pair_info[k, 1], pair_info[k, 2])
            info[c, 0] = r[0]
            info[c, 1] = r[1]
            info[c, 2] = r[2]
    return info
