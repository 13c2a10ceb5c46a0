import math

import numpy as np
import pytest

from explore_rl.sim.config import ExplorerConfig
from explore_rl.sim.geometry import Grid
from explore_rl.sim.occupancy import explored_fraction, occupancy_logodds, probabilities, visibility

CFG = ExplorerConfig()
GRID = Grid.for_map(40, 20, 2.0)
CENTRES = GRID.centres()


def _prob(poses, landmarks=()):
    poses = np.asarray(poses, float)
    landmarks = np.asarray(landmarks, float).reshape(-1, 2)
    vis = visibility(GRID, CFG, poses, CENTRES)
    return probabilities(occupancy_logodds(GRID, CFG, vis, landmarks))


def test_grid_sizes_match_the_reference():
    for size, cells, inner in ((40, 1600, 400), (60, 2500, 900), (80, 3600, 1600), (100, 4900, 2500)):
        g = Grid.for_map(size, 20, 2.0)
        assert g.size == cells and g.inner_mask().sum() == inner


def test_free_cell_probability_after_one_two_three_observations():
    target = int(GRID.cell_of(np.array([3.0, 1.0])))
    pose = [0.0, 0.0, 0.0]
    # independent log-odds arithmetic: FREE = log(0.3/0.7), clamped at log(0.05/0.95)
    free, low = math.log(0.3 / 0.7), math.log(0.05 / 0.95)
    for n, expected in ((1, 0.3), (2, 0.1552), (3, 0.0730), (4, 0.05), (6, 0.05)):
        p = _prob([pose] * n)
        assert p[target] == pytest.approx(expected, abs=5e-4)
        assert p[target] == pytest.approx(1 / (1 + math.exp(-max(low, n * free))))
    far = int(GRID.cell_of(np.array([15.0, 15.0])))
    assert _prob([pose])[far] == 0.5


def test_landmark_cell_is_capped_and_range_is_strict():
    p = _prob([[0.0, 0.0, 0.0]] * 3, landmarks=[[3.1, 1.1]])
    assert p[int(GRID.cell_of(np.array([3.1, 1.1])))] == pytest.approx(0.672853, abs=1e-6)
    # the cell centred at (7, 1) is at 7.07 m: unseen; the one at (5, 1) at 5.1 m: seen
    assert p[int(GRID.cell_of(np.array([7.0, 1.0])))] == 0.5
    assert p[int(GRID.cell_of(np.array([5.0, 1.0])))] == pytest.approx(0.0730, abs=5e-4)


def test_explored_fraction_counts_known_inner_cells():
    prob = np.full(GRID.size, 0.5)
    inner = GRID.inner_mask()
    idx = np.nonzero(inner)[0]
    prob[idx[:100]] = 0.3
    prob[idx[100:110]] = 0.6729
    prob[idx[110:120]] = 0.55  # neither free nor occupied enough
    prob[~inner] = 0.05  # padding never counts
    assert explored_fraction(GRID, CFG, prob, inner) == pytest.approx(110 / 400)
