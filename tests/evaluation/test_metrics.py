import math

import numpy as np
import pytest

from explore_rl.sim.geometry import Grid
from explore_rl.sim.metrics import (
    binary_map_entropy,
    landmark_error,
    max_localisation_uncertainty,
    reference_map_entropy,
)


def test_landmark_error_charges_unmapped_landmarks_one_metre():
    true = np.array([[0.0, 0.0], [1.0, 1.0], [5.0, 5.0], [9.0, 9.0]])
    keys = np.array([0, 2])
    est = np.array([[0.3, 0.4], [5.0, 4.0]])  # errors 0.5 and 1.0
    assert landmark_error(true, keys, est) == pytest.approx((0.5 + 1.0 + 2 * 1.0) / 4)
    assert landmark_error(true, np.zeros(0, int), np.zeros((0, 2))) == pytest.approx(1.0)


def test_reference_entropy_constant_and_binary_entropy():
    grid = Grid.for_map(40, 20, 2.0)
    inner = grid.inner_mask()
    unknown = np.full(grid.size, 0.5)
    # all unknown: −Σ p ln p over 1600 cells minus ½ln2 × 1200 ring cells = 400 · ½ln2 ≈ 138.6
    assert reference_map_entropy(unknown, inner) == pytest.approx(400 * 0.5 * math.log(2))
    assert reference_map_entropy(unknown, inner) == pytest.approx(138.63, abs=0.01)
    assert binary_map_entropy(unknown, inner) == pytest.approx(400 * math.log(2))
    known = unknown.copy()
    known[inner] = 0.05
    p = 0.05
    assert binary_map_entropy(known, inner) == pytest.approx(-400 * (p * math.log(p) + (1 - p) * math.log(1 - p)))


def test_max_localisation_uncertainty_is_the_largest_trace():
    covs = np.stack([np.diag([0.1, 0.2, 0.01]), np.diag([0.5, 0.1, 0.0]), np.eye(3) * 0.25])
    assert max_localisation_uncertainty(covs) == pytest.approx(0.75)
