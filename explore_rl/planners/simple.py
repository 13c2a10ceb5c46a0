"""Nearest-frontier and random-frontier baselines."""

from __future__ import annotations

import numpy as np

from explore_rl.sim.explorer import Explorer


class NearestFrontier:
    """Always the robot's nearest frontier (candidate 0, SPEC §4.1)."""

    name = "nearest_frontier"

    def reset(self, seed: int) -> None:
        """Nothing to reset."""

    def choose(self, explorer: Explorer) -> int:
        """Candidate 0."""
        return 0


class RandomFrontier:
    """Uniform over the candidates, from its own Generator seeded per trial."""

    name = "random"

    def __init__(self, seed_offset: int = 7919):
        self.seed_offset = seed_offset
        self.rng = np.random.default_rng(seed_offset)

    def reset(self, seed: int) -> None:
        """Seed the planner's stream from the trial seed (independent of the world's streams)."""
        self.rng = np.random.default_rng([int(seed), self.seed_offset])

    def choose(self, explorer: Explorer) -> int:
        """A uniform random candidate."""
        return int(self.rng.integers(len(explorer.candidates())))
