"""Episode metrics (SPEC §8.2). Landmark error uses ground truth: scoring only."""

from __future__ import annotations

import math

import numpy as np

HALF_LN2 = 0.5 * math.log(2.0)


def landmark_error(true_landmarks: np.ndarray, keys: np.ndarray, estimates: np.ndarray,
                   unmapped_charge: float = 1.0) -> float:
    """Mean Euclidean landmark error, each unmapped landmark charged ``unmapped_charge`` metres."""
    n = len(true_landmarks)
    err = np.hypot(*(true_landmarks[keys] - estimates).T).sum() if len(keys) else 0.0
    return float((err + unmapped_charge * (n - len(keys))) / n)


def reference_map_entropy(prob: np.ndarray, inner: np.ndarray) -> float:
    """The reference's −Σ p ln p over the padded grid minus ½ln2 per padding-ring cell."""
    p = np.clip(prob, 1e-300, 1.0)
    return float(-(p * np.log(p)).sum() - HALF_LN2 * (~inner).sum())


def binary_map_entropy(prob: np.ndarray, inner: np.ndarray) -> float:
    """True binary entropy (nats) of the inner map's cells."""
    p = np.clip(prob[inner], 1e-12, 1 - 1e-12)
    return float(-(p * np.log(p) + (1 - p) * np.log(1 - p)).sum())


def max_localisation_uncertainty(pose_cov: np.ndarray) -> float:
    """max_i tr(Σ_xi) over the trajectory (local frame; mixes m² and rad² like the reference)."""
    return float(np.trace(pose_cov, axis1=1, axis2=2).max())
