"""Decision quality: how a planner's choices score under the training reward, state by state.

Along the planner's own trajectories, every decision is scored with the (oracle) candidate rewards: the
normalised reward of the chosen candidate (what RL maximises), the regret to the best candidate, whether
the choice is the nearest frontier, and whether it is the best one — separately in *loop-closure* states
(the best candidate is not the nearest, SPEC §5.3), which are where a learned policy can beat nearest
frontier. Uses ground truth, so it is a diagnostic, never part of a planner.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from explore_rl.planners.base import Planner
from explore_rl.sim.config import ExplorerConfig
from explore_rl.sim.explorer import Explorer


@dataclass(frozen=True)
class DecisionQuality:
    """Per-decision averages over a planner's trajectories."""

    decisions: int
    loop_closure_states: int
    mean_reward: float  # normalised reward of the chosen candidate
    mean_regret: float  # normalised reward of the best candidate minus that of the chosen one
    nearest_rate: float  # share of choices that are the nearest frontier
    best_rate: float  # share of choices that are the best candidate
    loop_closure_best_rate: float  # share of loop-closure states where the best candidate was chosen

    def row(self) -> dict:
        return {k: (round(v, 4) if isinstance(v, float) else v) for k, v in self.__dict__.items()}


def decision_quality(planner: Planner, seeds, map_size: float = 40, mode: str = "predict",
                     max_decisions: int | None = None) -> DecisionQuality:
    """Run ``planner`` on each seeded world (to done) and score each multi-candidate decision."""
    cfg = ExplorerConfig.from_dict({"world": {"map_size": map_size}, "reward": {"mode": mode},
                                    "track_step_metrics": False})
    ex = Explorer(cfg)
    chosen_r, best_r, nearest, best, loop = [], [], [], [], []
    for seed in seeds:
        ex.reset(int(seed))
        planner.reset(int(seed))
        while not ex.done and (max_decisions is None or len(chosen_r) < max_decisions):
            ex.graph()
            rewards = ex.candidate_rewards(mode)
            a = planner.choose(ex)
            if len(rewards.raw) > 1:
                top = int(np.argmax(rewards.raw))
                chosen_r.append(rewards.normalised[a])
                best_r.append(rewards.normalised[top])
                nearest.append(a == 0)
                best.append(a == top)
                loop.append(rewards.loop_closure)
            ex.execute(a)
    if not chosen_r:
        raise ValueError("no decision with two or more candidates: run more seeds")
    loop_a, best_a = np.array(loop), np.array(best)
    return DecisionQuality(
        decisions=len(chosen_r), loop_closure_states=int(loop_a.sum()), mean_reward=float(np.mean(chosen_r)),
        mean_regret=float(np.mean(np.array(best_r) - np.array(chosen_r))), nearest_rate=float(np.mean(nearest)),
        best_rate=float(best_a.mean()),
        loop_closure_best_rate=float(best_a[loop_a].mean()) if loop_a.any() else float("nan"))
