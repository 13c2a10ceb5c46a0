"""Expectation-maximisation exploration (Wang & Englot) over the frontier candidates.

For every candidate, the plan is forward-simulated in belief space using only what the robot knows
(estimated landmarks, expected noise-free measurements, no ground truth); the chosen candidate minimises
the virtual-map uncertainty after the plan plus the weighted path distance. By default the uncertainty
counts only cells with p > 0.49 (unknown and landmark cells, the reference's ``calculateUncertainty_EM``),
so seeing new ground lowers it too.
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
        r = ex.cfg.reward
        out = np.empty(len(cands))
        for i in range(len(cands)):
            plan = ex.plan(i)
            b = pred.predict(plan, truth=None)
            vis = ex.maps.visibility(b.poses[t:], first_index=t, base=past)
            prob, traces = ex.maps.build(b.poses, b.pose_cov, b.landmarks, vis)
            keep = prob > self.unknown_above if self.uncertainty_cells == "unknown" else slice(None)
            f_known = float((prob < r.occupancy_threshold).mean())
            w_d = r.distance_weight0 - (r.distance_weight0 - r.distance_weight1) * f_known
            out[i] = traces[keep].sum() + w_d * path_cost(plan, r.angle_weight)
        return out

    def choose(self, explorer: Explorer) -> int:
        """The minimum-cost candidate (first on ties)."""
        return int(np.argmin(self.costs(explorer)))
