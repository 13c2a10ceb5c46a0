"""A learned policy as a planner: any callable that scores the frontier nodes of an exploration graph."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from explore_rl.sim.explorer import Explorer
from explore_rl.sim.graph import ExplorationGraph


class PolicyPlanner:
    """argmax of ``score(graph)`` over the frontier slots (the learning layer supplies ``score``), or, with
    ``sample=True``, a draw from softmax(scores) — the stochastic policy of an actor-critic, whose scores
    are logits — seeded per trial."""

    def __init__(self, score: Callable[[ExplorationGraph], np.ndarray], name: str = "policy", sample: bool = False,
                 seed_offset: int = 104729):
        self.score, self.name, self.sample, self.seed_offset = score, name, sample, seed_offset
        self.rng = np.random.default_rng(seed_offset)

    def reset(self, seed: int) -> None:
        """Greedy: nothing to reset; sampling: a Generator from (seed, offset)."""
        self.rng = np.random.default_rng([seed, self.seed_offset])

    def choose(self, explorer: Explorer) -> int:
        """The best-scored valid frontier, or a draw from the softmax of the scores."""
        g = explorer.graph()
        scores = np.asarray(self.score(g), dtype=float).reshape(-1)
        if len(scores) != len(g.frontier_nodes):
            raise ValueError(f"policy returned {len(scores)} scores for {len(g.frontier_nodes)} frontiers")
        if not self.sample:
            return int(np.argmax(scores))
        p = np.exp(scores - scores.max())
        return int(self.rng.choice(len(p), p=p / p.sum()))
