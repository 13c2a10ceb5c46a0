"""The training reward (SPEC §5.2-5.3, paper Alg. 1-3): drop in virtual-map uncertainty minus the
weighted path distance, per candidate, then normalised per state.

Both modes use ground truth (the reward is an oracle quantity): ``simulate`` runs a copy of the
simulator with true landmarks and copied noise streams and re-solves SLAM; ``predict`` propagates the
belief linearly along the same path with visibility taken from ground truth and no noise.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class CandidateRewards:
    """Raw and normalised rewards of every candidate; ``loop_closure`` = the nearest frontier is not best."""

    raw: np.ndarray
    normalised: np.ndarray
    loop_closure: bool


def normalise(raw: np.ndarray) -> CandidateRewards:
    """Map to [-1, 0] when candidate 0 (the nearest frontier) is best, else to [-1, 1]; a flat set gets
    the upper end (so a single candidate scores 0)."""
    raw = np.asarray(raw, dtype=float)
    if len(raw) == 0:
        raise ValueError("normalise needs at least one candidate reward")
    best = int(np.argmax(raw))
    upper = 0.0 if best == 0 else 1.0
    lo, hi = raw.min(), raw.max()
    if hi - lo <= 0.0:
        norm = np.full(len(raw), upper)
    else:
        norm = -1.0 + (raw - lo) / (hi - lo) * (upper + 1.0)
    return CandidateRewards(raw, norm, best != 0)
