import math

import numpy as np
import pytest

from explore_rl.sim.config import ExplorerConfig
from explore_rl.sim.geometry import Grid
from explore_rl.sim.kernels import covariance_intersection
from explore_rl.sim.occupancy import visibility
from explore_rl.sim.virtual_map import covariance_traces, virtual_map_information

CFG = ExplorerConfig()


def _h(pose, point):
    """Bearing-range of ``point`` from ``pose`` (independent, textbook form)."""
    dx, dy = point[0] - pose[0], point[1] - pose[1]
    return np.array([math.atan2(dy, dx) - pose[2], math.hypot(dx, dy)])


def _numeric_jacobians(pose, point, eps=1e-6):
    """Jacobians by central differences: pose perturbed on the right (local frame), point globally."""
    def retract(p, d):
        c, s = math.cos(p[2]), math.sin(p[2])
        th = d[2]
        if abs(th) < 1e-12:
            v = d[:2]
        else:  # Pose2 exponential map
            v = np.array([(math.sin(th) * d[0] - (1 - math.cos(th)) * d[1]) / th,
                          ((1 - math.cos(th)) * d[0] + math.sin(th) * d[1]) / th])
        return np.array([p[0] + c * v[0] - s * v[1], p[1] + s * v[0] + c * v[1], p[2] + th])

    hx = np.zeros((2, 3))
    for k in range(3):
        d = np.zeros(3)
        d[k] = eps
        hx[:, k] = (_h(retract(pose, d), point) - _h(retract(pose, -d), point)) / (2 * eps)
    hl = np.zeros((2, 2))
    for k in range(2):
        d = np.zeros(2)
        d[k] = eps
        hl[:, k] = (_h(pose, point + d) - _h(pose, point - d)) / (2 * eps)
    return hx, hl


def test_single_pose_virtual_landmark_matches_closed_form():
    grid = Grid.for_map(40, 20, 2.0)
    centres = grid.centres()
    pose = np.array([[1.3, -0.4, 0.7]])
    a = np.array([[0.02, 0.004, 0.001], [0.004, 0.03, -0.002], [0.001, -0.002, 0.0004]])
    vis = visibility(grid, CFG, pose, centres)
    info = virtual_map_information(CFG, grid.size, pose, a[None], vis, centres)
    cell = int(grid.cell_of(np.array([4.0, 2.0])))
    hx, hl = _numeric_jacobians(pose[0], centres[cell])
    rm = np.diag([math.radians(0.5) ** 2, 0.02 ** 2])
    hl_inv = np.linalg.inv(hl)
    sigma = hl_inv @ (rm + hx @ a @ hx.T) @ hl_inv.T
    expected = np.linalg.inv(sigma)
    got = np.array([[info[cell, 0], info[cell, 1]], [info[cell, 1], info[cell, 2]]])
    np.testing.assert_allclose(got, expected, rtol=1e-5)
    # unseen cells keep the prior I/σ0²; the seen cell's prior is replaced, not fused
    far = int(grid.cell_of(np.array([15.0, 15.0])))
    np.testing.assert_allclose(info[far], [1.0, 0.0, 1.0])
    assert covariance_traces(info)[far] == pytest.approx(2.0)


def _random_spd(rng, scale=1.0):
    m = rng.normal(size=(2, 2))
    return scale * (m @ m.T + 0.2 * np.eye(2))


def test_covariance_intersection_properties():
    rng = np.random.default_rng(0)
    for _ in range(200):
        a, b = _random_spd(rng), _random_spd(rng)
        c = covariance_intersection(a, b)
        # a convex combination: c - min(a, b) directions stay between the inputs
        w = np.linalg.lstsq(np.stack([(a - b).ravel()], 1), (c - b).ravel(), rcond=None)[0][0]
        assert -1e-9 <= w <= 1 + 1e-9
        np.testing.assert_allclose(c, w * a + (1 - w) * b, atol=1e-9)
        # maximises the determinant over the segment (checked on a fine grid)
        ws = np.linspace(0, 1, 501)
        dets = [np.linalg.det(x * a + (1 - x) * b) for x in ws]
        assert np.linalg.det(c) >= max(dets) - 1e-9 * max(1.0, max(dets))


def test_covariance_intersection_picks_the_dominant_and_never_nan():
    rng = np.random.default_rng(1)
    a = _random_spd(rng)
    big = a + np.eye(2)  # more information in every direction
    np.testing.assert_allclose(covariance_intersection(a, big), big)
    np.testing.assert_allclose(covariance_intersection(big, a), big)
    same = covariance_intersection(a, a.copy())
    assert np.all(np.isfinite(same))
    np.testing.assert_allclose(same, a)
