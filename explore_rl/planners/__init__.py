"""Non-learning planners (and the slot for a learned policy) over an ``Explorer``."""

from __future__ import annotations

from .base import Planner
from .em import EMPlanner
from .oracle import OracleGreedy
from .policy import PolicyPlanner
from .simple import NearestFrontier, RandomFrontier

PLANNERS = {"nearest_frontier": NearestFrontier, "random": RandomFrontier, "em": EMPlanner,
            "oracle_greedy": OracleGreedy}


def make_planner(name: str, **kwargs) -> Planner:
    """Build a planner by name; an unknown name is a one-line error listing the known ones."""
    if name not in PLANNERS:
        raise ValueError(f"planner must be one of {sorted(PLANNERS)} (got {name!r})")
    return PLANNERS[name](**kwargs)


__all__ = ["PLANNERS", "EMPlanner", "NearestFrontier", "OracleGreedy", "Planner", "PolicyPlanner",
           "RandomFrontier", "make_planner"]
