"""Oracle greedy: the argmax of the training reward. It uses ground truth (true landmarks and pose),
so it is an upper reference for comparison, never a deployable method."""

from __future__ import annotations

import numpy as np

from explore_rl.sim.config import REWARD_MODES
from explore_rl.sim.explorer import Explorer


class OracleGreedy:
    """argmax of ``Explorer.candidate_rewards(mode)`` (ground truth: an upper reference only)."""

    name = "oracle_greedy"

    def __init__(self, mode: str = "predict"):
        if mode not in REWARD_MODES or mode == "none":
            raise ValueError(f"planner.mode must be 'predict' or 'simulate' (got {mode!r})")
        self.mode = mode

    def reset(self, seed: int) -> None:
        """Deterministic given the explorer (simulate mode copies the explorer's own noise streams)."""

    def choose(self, explorer: Explorer) -> int:
        """The candidate with the largest raw training reward."""
        return int(np.argmax(explorer.candidate_rewards(self.mode).raw))
