"""The planner protocol: ``choose(explorer) -> candidate index``; ``reset(seed)`` before each trial."""

from __future__ import annotations

from typing import Protocol, runtime_checkable

from explore_rl.sim.explorer import Explorer


@runtime_checkable
class Planner(Protocol):
    """A decision maker over an ``Explorer``'s candidates."""

    name: str

    def reset(self, seed: int) -> None:
        """Prepare for a new trial (seed any internal randomness)."""

    def choose(self, explorer: Explorer) -> int:
        """Index of the candidate frontier to visit next."""
