"""The path to a frontier (SPEC §5.1): turn towards it, then straight segments of at most
``max_edge_length``, planned open-loop from the estimated pose."""

from __future__ import annotations

import math

import numpy as np

from .geometry import wrap_angle


def line_plan(pose: np.ndarray, goal: np.ndarray, max_edge_length: float) -> np.ndarray:
    """(k, 3) odometry commands: one rotation, then ⌊D/L⌋ full segments and one remainder segment."""
    dx, dy = goal[0] - pose[0], goal[1] - pose[1]
    turn = float(wrap_angle(math.atan2(dy, dx) - pose[2]))
    dist = math.hypot(dx, dy)
    q = int(dist / max_edge_length)
    steps = [(0.0, 0.0, turn)] + [(max_edge_length, 0.0, 0.0)] * q + [(dist - q * max_edge_length, 0.0, 0.0)]
    return np.asarray(steps, dtype=float)


def path_cost(odoms: np.ndarray, angle_weight: float) -> float:
    """Reward distance Σ sqrt(dx² + dy² + w·dθ²) (the reference's angle weight multiplies θ²)."""
    return float(np.sqrt(odoms[:, 0] ** 2 + odoms[:, 1] ** 2 + angle_weight * odoms[:, 2] ** 2).sum())
