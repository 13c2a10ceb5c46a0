import numpy as np

from explore_rl.sim.config import ExplorerConfig, WorldConfig
from explore_rl.sim.explorer import Explorer
from explore_rl.sim.geometry import compose, wrap_angle
from explore_rl.sim.world import World

CFG = ExplorerConfig()


def test_landmarks_count_bounds_and_start_exclusion():
    for size in (40, 60, 80, 100):
        cfg = ExplorerConfig(world=WorldConfig(map_size=size))
        for seed in range(5):
            w = World(cfg, seed)
            assert len(w.landmarks) == int(size ** 2 * 0.005)
            assert np.all(np.abs(w.landmarks) <= size / 2)
            assert np.all(np.hypot(*(w.landmarks - w.start_pose[:2]).T) >= 2.0)
            mx = size / 2 + 20
            assert -mx / 2 <= w.start_pose[0] <= mx / 2 - 1 and float(w.start_pose[0]).is_integer()


def test_sensor_noise_statistics():
    w = World(CFG, 1)
    w.landmarks = np.array([[3.0, 1.0]])
    w.pose = np.array([0.5, -0.5, 0.3])
    true_b = wrap_angle(np.arctan2(1.5, 2.5) - 0.3)
    true_r = np.hypot(2.5, 1.5)
    zs = [w.measure() for _ in range(4000)]
    b = np.array([z.bearings[0] for z in zs])
    r = np.array([z.ranges[0] for z in zs])
    assert abs(b.mean() - true_b) < 4 * np.radians(0.5) / np.sqrt(4000)
    assert abs(b.std() / np.radians(0.5) - 1) < 0.05
    assert abs(r.mean() - true_r) < 4 * 0.02 / np.sqrt(4000)
    assert abs(r.std() / 0.02 - 1) < 0.05


def test_sensor_range_and_blind_wedge():
    w = World(CFG, 1)
    w.pose = np.array([0.0, 0.0, 0.0])
    w.landmarks = np.array([[5.5, 0.0], [6.5, 0.0], [-3.0, 0.0], [0.01, 0.0], [0.0, 4.0]])
    counts = np.zeros(5, int)
    for _ in range(200):
        counts[w.measure().keys] += 1
    # beyond range and closer than 0.1 m: never; in front: always
    assert counts[1] == 0 and counts[3] == 0 and counts[0] == 200 and counts[4] == 200
    # exactly behind (180°): kept only when the bearing noise pushes it out of the ±0.1° blind wedge
    assert 0 < counts[2] < 200


def test_motion_noise_statistics():
    w = World(CFG, 2)
    odom = np.array([1.5, 0.0, 0.2])
    errs = []
    for _ in range(4000):
        w.pose = np.zeros(3)
        w.move(odom)
        # noise is composed after the command: e = odom⁻¹ ∘ pose
        c, s = np.cos(odom[2]), np.sin(odom[2])
        d = w.pose[:2] - odom[:2]
        errs.append([c * d[0] + s * d[1], -s * d[0] + c * d[1], wrap_angle(w.pose[2] - odom[2])])
    e = np.array(errs)
    np.testing.assert_allclose(e.std(0) / [0.1, 0.1, np.radians(0.2)], 1.0, atol=0.05)
    np.testing.assert_allclose(e.mean(0), 0.0, atol=4 * 0.1 / np.sqrt(4000))


def test_compose_matches_gtsam():
    import gtsam

    a, b = np.array([1.0, -2.0, 2.8]), np.array([0.4, 0.7, 1.1])
    g = gtsam.Pose2(*a).compose(gtsam.Pose2(*b))
    np.testing.assert_allclose(compose(a, b), [g.x(), g.y(), g.theta()], atol=1e-12)


def test_same_seed_same_episode_different_seed_different_world():
    def run(seed):
        ex = Explorer(ExplorerConfig(track_step_metrics=False)).reset(seed)
        for _ in range(5):
            ex.execute(0)
        return ex

    a, b, c = run(7), run(7), run(8)
    np.testing.assert_array_equal(a.world.landmarks, b.world.landmarks)
    np.testing.assert_array_equal(a.slam.poses, b.slam.poses)
    np.testing.assert_array_equal(a.prob, b.prob)
    assert not np.allclose(a.world.landmarks, c.world.landmarks)


def test_streams_are_independent():
    # the sensor stream does not depend on how many motion draws were made
    w1, w2 = World(CFG, 3), World(CFG, 3)
    w2.move(np.array([0.0, 0.0, 0.0]))
    w2.pose = w1.pose.copy()
    np.testing.assert_array_equal(w1.measure().bearings, w2.measure().bearings)
