import gtsam
import numpy as np
import pytest
from gtsam.symbol_shorthand import L, X

from explore_rl.sim.config import ExplorerConfig
from explore_rl.sim.explorer import advance
from explore_rl.sim.slam import Slam
from explore_rl.sim.world import World


def _trajectory(steps=60, seed=5):
    cfg = ExplorerConfig()
    w = World(cfg, seed)
    s = Slam(cfg, w.start_pose)
    s.add_measurements(w.measure())
    s.update()
    rng = np.random.default_rng(seed)
    for _ in range(steps):
        advance(w, s, np.array([rng.uniform(0, 2), 0.0, rng.uniform(-0.6, 0.6)]))
    return w, s


def test_marginals_equal_gtsam_marginals():
    _, s = _trajectory()
    assert len(s.landmark_keys) >= 1
    m = s.marginals()
    gm = gtsam.Marginals(s.graph, s.isam.calculateEstimate())
    for i in range(s.num_poses):
        np.testing.assert_allclose(m.pose_cov[i], gm.marginalCovariance(X(i)), rtol=1e-7, atol=1e-12)
    for j, k in enumerate(s.landmark_keys):
        np.testing.assert_allclose(m.landmark_cov[j], gm.marginalCovariance(L(int(k))), rtol=1e-7, atol=1e-12)


def test_active_joint_and_cross_covariances_equal_gtsam():
    _, s = _trajectory(40, seed=8)
    m = s.marginals()
    gm = gtsam.Marginals(s.graph, s.isam.calculateEstimate())
    active = [X(s.num_poses - 1)] + [L(int(k)) for k in s.landmark_keys]
    for i in (0, 7, s.num_poses - 2):
        keys = gtsam.KeyVector(active + [X(i)])
        joint = gm.jointMarginalCovariance(keys).fullMatrix()
        na = m.active_cov.shape[0]
        np.testing.assert_allclose(m.active_cov, joint[:na, :na], rtol=1e-7, atol=1e-12)
        np.testing.assert_allclose(m.pose_active_cross[i], joint[na:, :na], rtol=1e-6, atol=1e-11)


def test_landmarks_sorted_and_initialised_from_first_sighting():
    w, s = _trajectory(30)
    assert np.all(np.diff(s.landmark_keys) > 0)
    assert np.all(np.hypot(*(s.landmarks - w.landmarks[s.landmark_keys]).T) < 1.5)


def test_copy_resolved_is_independent_and_equivalent():
    _, s = _trajectory(20)
    c = s.copy_resolved()
    np.testing.assert_allclose(c.marginals().pose_cov[-1], s.marginals().pose_cov[-1], rtol=1e-6)
    c.add_odometry(np.array([1.0, 0.0, 0.0]))
    c.update()
    assert c.num_poses == s.num_poses + 1 and len(s.odometry) == s.num_poses - 1


class _FailingOnce:
    """Stands in for an iSAM2 whose next update throws gtsam's indeterminate-system error."""

    def __init__(self, isam, message="Indeterminate linear system detected while working near variable l4"):
        self.isam, self.message, self.failed = isam, message, False

    def update(self, graph, values):
        if not self.failed:
            self.failed = True
            raise RuntimeError(self.message)
        return self.isam.update(graph, values)

    def __getattr__(self, name):
        return getattr(self.isam, name)


def _explorers(seed=3, decisions=4):
    from explore_rl.sim.config import ExplorerConfig
    from explore_rl.sim.explorer import Explorer

    return [Explorer(ExplorerConfig(track_step_metrics=False)).reset(seed) for _ in range(2)], decisions


def test_an_indeterminate_incremental_update_is_recovered_by_a_batch_resolve():
    (plain, patched), decisions = _explorers()
    for _ in range(decisions):
        plain.execute(0)
        patched.execute(0)
    patched.slam.isam = _FailingOnce(patched.slam.isam)
    plain.execute(0)
    patched.execute(0)
    assert patched.slam.resolves == 1 and not isinstance(patched.slam.isam, _FailingOnce)
    # iSAM2 is approximate (relinearisation threshold): the batch optimum differs by millimetres
    np.testing.assert_allclose(patched.slam.poses, plain.slam.poses, atol=1e-2)
    np.testing.assert_allclose(patched.slam.landmarks, plain.slam.landmarks, atol=1e-2)
    patched.execute(0)  # and it carries on incrementally
    assert patched.slam.resolves == 1


def test_other_isam_errors_are_not_swallowed():
    (ex, _), _ = _explorers()
    ex.slam.isam = _FailingOnce(ex.slam.isam, "some other gtsam error")
    with pytest.raises(RuntimeError, match="some other"):
        ex.execute(0)

