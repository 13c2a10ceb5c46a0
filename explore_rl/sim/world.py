"""Ground truth: landmarks, the true robot pose, the range-bearing sensor and the motion model.

Everything here is privileged: it is used to simulate, to compute the (oracle) training reward and
to score metrics, never as an observation or by a non-oracle planner.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass

import numpy as np

from .config import ExplorerConfig
from .geometry import bearing_range, compose


@dataclass
class Measurements:
    """One scan: landmark keys (ground-truth data association), noisy bearings and ranges."""

    keys: np.ndarray
    bearings: np.ndarray
    ranges: np.ndarray

    def __len__(self) -> int:
        return len(self.keys)


def seed_streams(seed: int, attempt: int = 0) -> dict[str, np.random.Generator]:
    """Independent Generators for the world, sensor and motion streams of one episode."""
    if not isinstance(seed, int | np.integer) or seed < 0:
        raise ValueError(f"seed must be an integer >= 0 (got {seed!r})")
    ss = np.random.SeedSequence([int(seed), int(attempt)])
    world, sensor, motion = ss.spawn(3)
    return {"world": np.random.default_rng(world), "sensor": np.random.default_rng(sensor),
            "motion": np.random.default_rng(motion)}


class World:
    """The true world of one episode, generated from one seed."""

    def __init__(self, cfg: ExplorerConfig, seed: int, attempt: int = 0):
        self.cfg = cfg
        rngs = seed_streams(seed, attempt)
        self.sensor_rng, self.motion_rng = rngs["sensor"], rngs["motion"]
        w = cfg.world
        half = w.map_size / 2.0
        # Start pose as in the reference: integer x0, y0 in [-MX/2, MX/2 - 1] with MX the padded max,
        # integer heading in degrees; but from its own stream (no correlated starts across seeds).
        mx = int(half + w.padding)
        rng = rngs["world"]
        x0 = int(rng.integers(mx)) - mx // 2 if mx >= 1 else 0
        y0 = int(rng.integers(mx)) - mx // 2 if mx >= 1 else 0
        th0 = np.radians(int(rng.integers(360)))
        self.start_pose = np.array([x0, y0, (th0 + np.pi) % (2 * np.pi) - np.pi], dtype=float)
        n = w.num_landmarks
        pts = np.empty((0, 2))
        while len(pts) < n:  # rejection of points near the start, redrawn in order of generation
            cand = rng.uniform(-half, half, size=(2 * (n - len(pts)) + 4, 2))
            keep = np.hypot(*(cand - self.start_pose[:2]).T) >= w.start_exclusion_radius
            pts = np.concatenate([pts, cand[keep]])[:n]
        self.landmarks = pts
        self.pose = self.start_pose.copy()

    def copy(self) -> World:
        """Deep copy, RNG states included (common random numbers for forward simulation)."""
        return copy.deepcopy(self)

    def move(self, odom: np.ndarray) -> None:
        """Apply a commanded odometry with additive noise in the new frame (SPEC §1.4)."""
        m = self.cfg.motion
        noise = self.motion_rng.normal(0.0, [m.translation_sigma, m.translation_sigma, m.rotation_sigma])
        self.pose = compose(compose(self.pose, odom), noise)

    def visible(self, pose: np.ndarray | None = None) -> np.ndarray:
        """Keys of landmarks whose noise-free measurement from ``pose`` passes the sensor's checks."""
        pose = self.pose if pose is None else pose
        s = self.cfg.sensor
        b, r = bearing_range(pose[None, :], self.landmarks)
        return np.nonzero((r > s.min_range) & (r < s.max_range) & (np.abs(b) < s.max_bearing))[0]

    def measure(self) -> Measurements:
        """Noisy range-bearing scan from the true pose; noise is drawn before the validity check."""
        s = self.cfg.sensor
        b, r = bearing_range(self.pose[None, :], self.landmarks)
        near = np.nonzero(r < s.max_range)[0]
        nb = b[near] + self.sensor_rng.normal(0.0, s.bearing_sigma, len(near))
        nr = r[near] + self.sensor_rng.normal(0.0, s.range_sigma, len(near))
        ok = (nb > -s.max_bearing) & (nb < s.max_bearing) & (nr > s.min_range) & (nr < s.max_range)
        return Measurements(near[ok], nb[ok], nr[ok])
