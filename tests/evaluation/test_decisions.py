import math

import pytest

from explore_rl.evaluation.decisions import decision_quality
from explore_rl.planners import make_planner


def test_oracle_greedy_has_no_regret_and_always_picks_the_best():
    q = decision_quality(make_planner("oracle_greedy"), [0], max_decisions=12)
    assert q.decisions == 12 and q.best_rate == 1.0 and q.mean_regret == pytest.approx(0.0, abs=1e-12)
    assert q.loop_closure_best_rate == 1.0 or (q.loop_closure_states == 0 and math.isnan(q.loop_closure_best_rate))


def test_nearest_frontier_never_wins_a_loop_closure_state():
    q = decision_quality(make_planner("nearest_frontier"), [0, 1], max_decisions=30)
    assert q.nearest_rate == 1.0 and q.loop_closure_states > 0 and q.loop_closure_best_rate == 0.0
    assert q.best_rate == pytest.approx(1 - q.loop_closure_states / q.decisions)
    # the best candidate scores 1 in loop-closure states and 0 otherwise (SPEC §5.3)
    assert q.mean_reward + q.mean_regret == pytest.approx(q.loop_closure_states / q.decisions)


def test_random_scores_between_nearest_and_oracle_in_regret():
    q = decision_quality(make_planner("random"), [0], max_decisions=20)
    assert 0 < q.mean_regret <= 2.0 and 0 <= q.nearest_rate < 1
