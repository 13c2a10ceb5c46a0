import math

import numpy as np
import pytest

from explore_rl.evaluation.summary import mean_ci95, padded_curve, steps_to_explored, summarise


def _trial(method, seed, steps, explored, errors, horizon=10, decision_s=(0.001, 0.003)):
    return {"spec": {"method": method, "map_size": 40.0, "seed": seed, "horizon": horizon}, "key": f"{method}{seed}",
            "steps": [{"step": s, "explored": e, "distance": 2.0 * s, "landmark_error": le,
                       "max_localisation_uncertainty": 0.1 * s, "map_entropy": 100.0 - s, "binary_map_entropy": 1.0}
                      for s, e, le in zip(steps, explored, errors, strict=True)],
            "decisions": [{"decision_s": d, "graph_s": 0.002} for d in decision_s], "wall_s": 1.0}


def test_mean_ci95_against_the_t_table():
    m, h, n = mean_ci95([1.0, 2.0, 3.0, 4.0])
    # t_{0.975, 3} = 3.182446; sd = sqrt(5/3)
    assert (m, n) == (2.5, 4)
    assert h == pytest.approx(3.182446 * math.sqrt(5 / 3) / 2, rel=1e-6)
    assert math.isnan(mean_ci95([3.0])[1]) and mean_ci95([])[2] == 0


def test_padded_curve_carries_the_final_value_forward():
    t = _trial("a", 0, [1, 3, 4], [0.1, 0.5, 0.9], [1.0, 0.8, 0.6])
    np.testing.assert_allclose(padded_curve(t, "landmark_error", 6), [1.0, 1.0, 0.8, 0.6, 0.6, 0.6])
    assert steps_to_explored(t, 0.85) == (4, 8.0)
    assert steps_to_explored(t, 0.95) == (None, None)


def test_summary_rows():
    trials = [_trial("a", 0, [1, 5], [0.2, 0.9], [1.0, 0.5]), _trial("a", 1, [1, 8], [0.2, 0.7], [1.0, 0.7]),
              _trial("b", 0, [1, 2], [0.2, 0.95], [1.0, 0.2])]
    rows = {r["method"]: r for r in summarise(trials)}
    a = rows["a"]
    assert a["trials"] == 2 and a["success_rate"] == 0.5
    assert a["landmark_error@end"] == pytest.approx(0.6)
    assert a["landmark_error@step5"] == pytest.approx((0.5 + 1.0) / 2)  # seed 1 is still at its step-1 value
    assert a["steps_to_explored"] == 5 and math.isnan(a["steps_to_explored_ci95"])
    assert a["decision_ms_median"] == pytest.approx(2.0) and a["decision_ms_p95"] == pytest.approx(3.0)
    assert rows["b"]["map_entropy@end"] == pytest.approx(98.0)
