import numpy as np

from explore_rl.sim.config import ExplorerConfig, WorldConfig
from explore_rl.sim.frontiers import candidates, frontier_cells
from explore_rl.sim.geometry import Grid

# a 4×4 grid over [-4, 4]² without padding; rows go with y
GRID = Grid(-4.0, 4.0, 2.0, 0.0)
CFG = ExplorerConfig(world=WorldConfig(map_size=8, padding=0, landmark_density=0.02))
PROB = np.array([
    [0.3, 0.3, 0.5, 0.5],
    [0.3, 0.3, 0.5, 0.5],
    [0.3, 0.3, 0.3, 0.5],
    [0.5, 0.5, 0.5, 0.5],
]).ravel()


def test_frontier_cells_on_a_hand_built_grid():
    # free cells with at least two never-seen cells in their 3×3 window, in row-major order
    got = frontier_cells(GRID, CFG, PROB, GRID.inner_mask())
    assert got.tolist() == [1, 5, 8, 9, 10]


def test_frontier_needs_two_unknown_neighbours_and_the_inner_map():
    prob = np.full(16, 0.3)
    prob[15] = 0.5  # one unknown corner: its neighbours see only one unknown cell
    assert frontier_cells(GRID, CFG, prob, GRID.inner_mask()).size == 0
    prob[14] = 0.5
    assert set(frontier_cells(GRID, CFG, prob, GRID.inner_mask()).tolist()) == {10, 11}
    inner = GRID.inner_mask().copy()
    inner[10] = False
    assert frontier_cells(GRID, CFG, prob, inner).tolist() == [11]


def test_candidates_deduplicate_and_keep_associations():
    fr = frontier_cells(GRID, CFG, PROB, GRID.inner_mask())
    landmarks = np.array([[-3.2, 1.5], [1.2, 1.4], [-1.1, -3.3]])
    c = candidates(GRID, fr, GRID.centres(), np.array([0.9, 0.9]), landmarks)
    assert c.cells.tolist() == [10, 8, 1]
    assert c.associations == [[0, 2], [1], [3]]
    np.testing.assert_allclose(c.positions, [[1, 1], [-3, 1], [-1, -3]])


def test_no_frontier_gives_no_candidate():
    c = candidates(GRID, np.zeros(0, np.int64), GRID.centres(), np.zeros(2), np.zeros((2, 2)))
    assert len(c) == 0
