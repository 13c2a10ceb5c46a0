"""A learned policy as a planner: any callable that scores the frontier nodes of an exploration graph."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from explore_rl.sim.explorer import Explorer
from explore_rl.sim.graph import ExplorationGraph


class PolicyPlanner:
    """argmax of ``score(graph)`` over the frontier slots (the learning layer supplies ``score``)."""

    def __init__(self, score: Callable[[ExplorationGraph], np.ndarray], name: str = "policy"):
        self.score, self.name = score, name

    def reset(self, seed: int) -> None:
        """Policies act greedily at evaluation: nothing to reset."""

    def choose(self, explorer: Explorer) -> int:
        """The best-scored valid frontier."""
        g = explorer.graph()
        scores = np.asarray(self.score(g), dtype=float).reshape(-1)
        if len(scores) != len(g.frontier_nodes):
            raise ValueError(f"policy returned {len(scores)} scores for {len(g.frontier_nodes)} frontiers")
        return int(np.argmax(scores))
