import gtsam
import numpy as np
import pytest
from gtsam.symbol_shorthand import L, X

from explore_rl.sim.geometry import adjoint_inverse
from explore_rl.sim.paths import line_plan, path_cost
from explore_rl.sim.prediction import BeliefPredictor, bearing_range_jacobians
from explore_rl.sim.reward import normalise


def test_normalise_nearest_best_maps_to_minus_one_zero():
    r = normalise(np.array([5.0, 1.0, 3.0]))
    np.testing.assert_allclose(r.normalised, [0.0, -1.0, -0.5])
    assert not r.loop_closure


def test_normalise_other_best_maps_to_minus_one_one():
    r = normalise(np.array([1.0, 5.0, 3.0]))
    np.testing.assert_allclose(r.normalised, [-1.0, 1.0, 0.0])
    assert r.loop_closure


def test_normalise_single_and_flat():
    assert normalise(np.array([-7.0])).normalised.tolist() == [0.0]
    r = normalise(np.array([2.0, 2.0]))  # a tie goes to the first (nearest) candidate
    assert r.normalised.tolist() == [0.0, 0.0] and not r.loop_closure
    with pytest.raises(ValueError):
        normalise(np.array([]))


def test_line_plan_turn_then_segments():
    plan = line_plan(np.array([0.0, 0.0, np.pi / 2]), np.array([5.0, 0.0]), 2.0)
    np.testing.assert_allclose(plan, [[0, 0, -np.pi / 2], [2, 0, 0], [2, 0, 0], [1, 0, 0]], atol=1e-12)
    assert path_cost(plan, 0.4) == pytest.approx(np.sqrt(0.4) * np.pi / 2 + 5.0)


def test_jacobians_match_gtsam_linearisation():
    pose, point = np.array([0.3, -1.2, 0.9]), np.array([2.5, 1.0])
    sig = np.array([0.01, 0.02])
    g = gtsam.NonlinearFactorGraph()
    g.add(gtsam.BearingRangeFactor2D(X(0), L(0), gtsam.Rot2(0.1), 3.0, gtsam.noiseModel.Diagonal.Sigmas(sig)))
    odom = np.array([1.2, 0.3, -0.4])
    g.add(gtsam.BetweenFactorPose2(X(0), X(1), gtsam.Pose2(*odom), gtsam.noiseModel.Unit.Create(3)))
    v = gtsam.Values()
    v.insert(X(0), gtsam.Pose2(*pose))
    v.insert(L(0), gtsam.Point2(*point))
    v.insert(X(1), gtsam.Pose2(*pose).compose(gtsam.Pose2(*odom)))
    lin = g.linearize(v)
    hx, hl = bearing_range_jacobians(pose, point)
    a = lin.at(0).jacobian()[0]  # [A_x0 | A_l0], whitened by 1/σ
    np.testing.assert_allclose(a[:, :3] * sig[:, None], hx, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(a[:, 3:] * sig[:, None], hl, rtol=1e-9, atol=1e-12)
    b = lin.at(1).jacobian()[0]
    np.testing.assert_allclose(b[:, :3], -adjoint_inverse(odom), atol=1e-12)
    np.testing.assert_allclose(b[:, 3:], np.eye(3), atol=1e-12)


def test_predict_agrees_with_simulate_on_a_short_path(explored_state):
    ex = explored_state
    plan = ex.plan(0)[:3]
    pred = BeliefPredictor(ex.cfg, ex.slam.poses, ex.slam.landmarks, ex.slam.landmark_keys, ex.marginals())
    b = pred.predict(plan, (ex.world.pose, ex.world.landmarks))
    slam = ex.simulated_slam(plan)
    sim = slam.marginals()
    t_pred = np.trace(b.pose_cov, axis1=1, axis2=2)
    t_sim = np.trace(sim.pose_cov, axis1=1, axis2=2)
    assert len(t_pred) == len(t_sim)
    np.testing.assert_allclose(t_pred, t_sim, rtol=0.05)
    _, tr_pred = ex.maps.build(b.poses, b.pose_cov, b.landmarks)
    _, tr_sim = ex.maps.build(slam.poses, sim.pose_cov, slam.landmarks)
    assert tr_pred.sum() == pytest.approx(tr_sim.sum(), rel=0.02)
    # no path: the prediction is the current belief
    same = pred.predict(np.zeros((0, 3)), (ex.world.pose, ex.world.landmarks))
    np.testing.assert_allclose(same.pose_cov, ex.marginals().pose_cov, rtol=1e-6, atol=1e-10)


def test_belief_prediction_equals_gtsam_marginals_of_the_augmented_graph(explored_state):
    """Without ground truth (the EM planner's mode) the prediction is the exact linear-Gaussian
    posterior: gtsam's marginals of the graph plus the plan's zero-residual factors."""
    ex = explored_state
    plan = ex.plan(len(ex.candidates()) - 1)
    pred = BeliefPredictor(ex.cfg, ex.slam.poses, ex.slam.landmarks, ex.slam.landmark_keys, ex.marginals())
    b = pred.predict(plan, truth=None)
    graph = gtsam.NonlinearFactorGraph(ex.slam.graph)
    values = gtsam.Values(ex.slam.isam.calculateEstimate())
    s, t = ex.cfg.sensor, ex.slam.num_poses
    odom_noise = gtsam.noiseModel.Diagonal.Sigmas(np.array([0.1, 0.1, np.radians(0.2)]))
    meas_noise = gtsam.noiseModel.Diagonal.Sigmas(np.array([s.bearing_sigma, s.range_sigma]))
    n_meas = 0
    for j, odom in enumerate(plan):
        graph.add(gtsam.BetweenFactorPose2(X(t + j - 1), X(t + j), gtsam.Pose2(*odom), odom_noise))
        pose = gtsam.Pose2(*b.poses[t + j])
        values.insert(X(t + j), pose)
        for k, lm in zip(ex.slam.landmark_keys, ex.slam.landmarks, strict=True):
            bearing, rng = pose.bearing(gtsam.Point2(*lm)), pose.range(gtsam.Point2(*lm))
            if s.min_range < rng < s.max_range and abs(bearing.theta()) < s.max_bearing:
                graph.add(gtsam.BearingRangeFactor2D(X(t + j), L(int(k)), bearing, rng, meas_noise))
                n_meas += 1
    assert n_meas > 0  # the check must exercise the landmark part of the active set
    gm = gtsam.Marginals(graph, values)
    for i in list(range(0, t, 7)) + list(range(t, t + len(plan))):
        np.testing.assert_allclose(b.pose_cov[i], gm.marginalCovariance(X(i)), rtol=1e-5, atol=1e-10)
