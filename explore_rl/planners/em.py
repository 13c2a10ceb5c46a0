"""Expectation-maximisation exploration (Wang & Englot) over the frontier candidates.

For every candidate, the plan is forward-simulated in belief space using only what the robot knows
(estimated landmarks, expected noise-free measurements, no ground truth); the chosen candidate minimises
the virtual-map uncertainty after the plan plus the weighted path distance.

As in Wang & Englot's planner (SPEC §8.3), the occupancy map is *not* updated along the plan: the cost
sums tr(Σ) over the cells that are unknown or occupied *now* (p > 0.49, ``calculateUncertainty_EM``),
re-predicted from the plan's poses. So seeing unknown ground pays off in proportion to how well the
robot is localised when it sees it, which is the trade-off EM makes. ``uncertainty_cells="all"`` sums
every cell instead (like the training reward).
"""

from __future__ import annotations

import numpy as np

from explore_rl.sim.explorer import Explorer
from explore_rl.sim.paths import path_cost
from explore_rl.sim.prediction import BeliefPredictor

UNCERTAINTY_CELLS = ("unknown", "all")


class EMPlanner:
    """argmin over candidates of U(predicted virtual map) + w_d · distance (no ground truth)."""

    name = "em"

    def __init__(self, uncertainty_cells: str = "unknown", unknown_above: float = 0.49):
        if uncertainty_cells not in UNCERTAINTY_CELLS:
            raise ValueError(f"planner.uncertainty_cells must be one of {UNCERTAINTY_CELLS} "
                             f"(got {uncertainty_cells!r})")
        self.uncertainty_cells, self.unknown_above = uncertainty_cells, unknown_above

    def reset(self, seed: int) -> None:
        """Deterministic: nothing to reset."""

    def costs(self, ex: Explorer) -> np.ndarray:
        """EM cost of every candidate."""
        cands = ex.candidates()
        pred = BeliefPredictor(ex.cfg, ex.slam.poses, ex.slam.landmarks, ex.slam.landmark_keys, ex.marginals())
        past = ex.maps.visibility(ex.slam.poses)
        t = ex.slam.num_poses
        keep = ex.prob > self.unknown_above if self.uncertainty_cells == "unknown" else slice(None)
        w_d = ex.maps.distance_weight(ex.prob)
        out = np.empty(len(cands))
        for i in range(len(cands)):
            plan = ex.plan(i)
            b = pred.predict(plan, truth=None)
            vis = ex.maps.visibility(b.poses[t:], first_index=t, base=past)
            _, traces = ex.maps.build(b.poses, b.pose_cov, b.landmarks, vis)
            out[i] = traces[keep].sum() + w_d * path_cost(plan, ex.cfg.reward.angle_weight)
        return out

    def choose(self, explorer: Explorer) -> int:
        """The minimum-cost candidate (first on ties)."""
        return int(np.argmin(self.costs(explorer)))
