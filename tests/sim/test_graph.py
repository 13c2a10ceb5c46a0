import math

import numpy as np
import pytest

from explore_rl.sim.frontiers import Candidates
from explore_rl.sim.graph import build_graph, node_angles


def _scene(convention="reference"):
    poses = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 0.0, math.pi / 2]])
    pose_cov = np.stack([np.diag([0.1, 0.2, 0.01]) * (i + 1) for i in range(3)])
    landmarks = np.array([[1.0, 3.0], [4.0, 0.0]])
    keys = np.array([2, 5])
    lm_cov = np.stack([np.diag([0.3, 0.4]), np.diag([0.5, 0.5])])
    odometry = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, math.pi / 2]])
    meas_pose, meas_key, meas_range = np.array([0, 1, 2]), np.array([5, 5, 2]), np.array([4.01, 2.98, 3.02])
    cands = Candidates(np.array([[1.0, 5.0], [6.0, 0.0]]), np.array([7, 9]), [[0, 1], [2]])
    return build_graph(poses, pose_cov, landmarks, keys, lm_cov, odometry, meas_pose, meas_key, meas_range, cands,
                       np.array([1.5, 2.0]), lambda pts: np.full(len(pts), 0.3), convention)


def test_node_order_features_and_edges():
    g = _scene()
    assert g.num_nodes == 2 + 3 + 2 and g.frontier_nodes.tolist() == [5, 6]
    # indicator: landmarks and past poses -1, current pose 0, frontiers +1
    assert g.x[:, 4].tolist() == [-1, -1, -1, -1, 0, 1, 1]
    # uncertainty: landmark / pose marginal traces, frontier virtual-map trace
    np.testing.assert_allclose(g.x[:, 0], [0.7, 1.0, 0.31, 0.62, 0.93, 1.5, 2.0], rtol=1e-6)
    # distance to the robot (1, 0)
    np.testing.assert_allclose(g.x[:, 1], [3, 3, 1, 0, 0, 5, 5], rtol=1e-6)
    edges = {(int(a), int(b)): float(w) for a, b, w in zip(*g.edge_index, g.edge_weight, strict=True)}
    expected = {(2, 3): 1.001, (3, 4): 0.001, (2, 1): 4.01, (3, 1): 2.98, (4, 0): 3.02,
                (4, 5): 5.0, (0, 5): 2.0, (1, 6): 2.0}
    assert len(edges) == 2 * len(expected)
    for (a, b), w in expected.items():
        assert edges[(a, b)] == pytest.approx(w) and edges[(b, a)] == pytest.approx(w)


def test_angle_conventions():
    ref, paper = _scene("reference"), _scene("paper")
    # robot at (1, 0) heading +90°: landmark (1, 3) is straight ahead, landmark (4, 0) to the right
    np.testing.assert_allclose(ref.x[:2, 2], [0.0, 1.5 * math.pi], atol=1e-6)
    np.testing.assert_allclose(paper.x[:2, 2], [math.pi / 2, 0.0], atol=1e-6)
    assert ref.x[4, 2] == pytest.approx(1.5 * math.pi)  # the reference leaks -heading on the current pose
    assert np.all((ref.x[:, 2] >= 0) & (ref.x[:, 2] < 2 * math.pi))
    a = node_angles(np.array([[-1.0, 0.0]]), np.array([0.0, 0.0, 0.0]), "paper")
    assert a[0] == pytest.approx(math.pi)
