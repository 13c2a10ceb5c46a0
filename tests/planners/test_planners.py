import numpy as np
import pytest

from explore_rl.planners import EMPlanner, NearestFrontier, OracleGreedy, PolicyPlanner, RandomFrontier, make_planner
from explore_rl.sim.config import ExplorerConfig
from explore_rl.sim.explorer import Explorer


@pytest.fixture()
def state():
    ex = Explorer(ExplorerConfig(track_step_metrics=False)).reset(2)
    for _ in range(6):
        ex.execute(0)
    assert len(ex.candidates()) >= 2
    return ex


def test_nearest_and_random(state):
    assert NearestFrontier().choose(state) == 0
    a, b = RandomFrontier(), RandomFrontier()
    a.reset(5)
    b.reset(5)
    ca, cb = [a.choose(state) for _ in range(30)], [b.choose(state) for _ in range(30)]
    assert ca == cb and set(ca) == set(range(len(state.candidates())))


def test_em_uses_no_ground_truth(state):
    em = EMPlanner()
    costs = em.costs(state)
    assert costs.shape == (len(state.candidates()),) and np.all(np.isfinite(costs))
    saved = state.world.landmarks.copy(), state.world.pose.copy()
    state.world.landmarks = saved[0] + 3.0  # scramble the truth: EM must not notice
    state.world.pose = saved[1] + np.array([1.0, -1.0, 0.3])
    try:
        np.testing.assert_array_equal(em.costs(state), costs)
    finally:
        state.world.landmarks, state.world.pose = saved
    assert em.choose(state) == int(np.argmin(costs))


def test_oracle_is_the_argmax_of_the_training_reward(state):
    o = OracleGreedy("predict")
    assert o.choose(state) == int(np.argmax(state.candidate_rewards("predict").raw))


def test_policy_planner_and_bad_names(state):
    g = state.graph()
    scores = np.arange(len(g.frontier_nodes))[::-1]
    assert PolicyPlanner(lambda graph: scores).choose(state) == 0
    with pytest.raises(ValueError, match="scores"):
        PolicyPlanner(lambda graph: np.zeros(99)).choose(state)
    with pytest.raises(ValueError, match="planner must be one of"):
        make_planner("greedy")
    with pytest.raises(ValueError, match="planner.mode"):
        OracleGreedy("none")


def test_a_sampling_policy_draws_from_the_softmax_of_its_scores_reproducibly(state):
    n = len(state.candidates())
    scores = np.log(np.arange(1, n + 1, dtype=float))  # softmax ∝ 1, 2, ..., n
    planner = PolicyPlanner(lambda graph: scores, sample=True)
    planner.reset(5)
    draws = np.array([planner.choose(state) for _ in range(3000)])
    freq = np.bincount(draws, minlength=n) / len(draws)
    np.testing.assert_allclose(freq, np.arange(1, n + 1) / (n * (n + 1) / 2), atol=0.03)
    planner.reset(5)
    assert [planner.choose(state) for _ in range(20)] == draws[:20].tolist()
    assert PolicyPlanner(lambda graph: scores).choose(state) == n - 1  # greedy: the argmax
