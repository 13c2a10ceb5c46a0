"""Validated configuration of the exploration simulator (SPEC §1-5, reference values as defaults).

Angles are radians inside the code; fields ending in ``_deg`` are degrees (YAML-friendly) and
are converted by the properties below. Every dataclass validates itself on construction and
raises :class:`ConfigError` naming the offending field and its allowed range.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field, fields

ANGLE_CONVENTIONS = ("reference", "paper")
REWARD_MODES = ("predict", "simulate", "none")


class ConfigError(ValueError):
    """A configuration value outside its allowed range (the message names the field)."""


def _check(ok: bool, name: str, rule: str, value) -> None:
    if not ok:
        raise ConfigError(f"{name} must be {rule} (got {value!r})")


def _positive(obj, *names: str, prefix: str) -> None:
    for n in names:
        v = getattr(obj, n)
        _check(isinstance(v, int | float) and v > 0 and math.isfinite(v), f"{prefix}.{n}", "> 0", v)


def _non_negative(obj, *names: str, prefix: str) -> None:
    for n in names:
        v = getattr(obj, n)
        _check(isinstance(v, int | float) and v >= 0 and math.isfinite(v), f"{prefix}.{n}", ">= 0", v)


@dataclass(frozen=True)
class SensorConfig:
    """Range-bearing sensor (SPEC §1.3)."""

    max_range: float = 6.0
    min_range: float = 0.1
    max_bearing_deg: float = 179.9
    bearing_sigma_deg: float = 0.5
    range_sigma: float = 0.02

    def __post_init__(self):
        _positive(self, "max_range", "max_bearing_deg", "bearing_sigma_deg", "range_sigma", prefix="sensor")
        _non_negative(self, "min_range", prefix="sensor")
        _check(self.min_range < self.max_range, "sensor.min_range", "< sensor.max_range", self.min_range)
        _check(self.max_bearing_deg <= 180.0, "sensor.max_bearing_deg", "<= 180", self.max_bearing_deg)

    @property
    def max_bearing(self) -> float:
        return math.radians(self.max_bearing_deg)

    @property
    def bearing_sigma(self) -> float:
        return math.radians(self.bearing_sigma_deg)


@dataclass(frozen=True)
class MotionConfig:
    """Odometry motion model and the SLAM prior (SPEC §1.4-1.5)."""

    translation_sigma: float = 0.1
    rotation_sigma_deg: float = 0.2
    prior_xy_sigma: float = 0.05
    prior_theta_sigma_deg: float = 0.01
    max_edge_length: float = 2.0

    def __post_init__(self):
        _positive(self, "translation_sigma", "rotation_sigma_deg", "prior_xy_sigma", "prior_theta_sigma_deg",
                  "max_edge_length", prefix="motion")

    @property
    def rotation_sigma(self) -> float:
        return math.radians(self.rotation_sigma_deg)

    @property
    def prior_theta_sigma(self) -> float:
        return math.radians(self.prior_theta_sigma_deg)


@dataclass(frozen=True)
class WorldConfig:
    """Map extent, landmark density and start-pose rules (SPEC §1.1-1.2)."""

    map_size: float = 40.0
    padding: float = 20.0
    landmark_density: float = 0.005
    start_exclusion_radius: float = 2.0
    max_start_retries: int = 20

    def __post_init__(self):
        _positive(self, "map_size", "landmark_density", prefix="world")
        _non_negative(self, "padding", "start_exclusion_radius", prefix="world")
        _check(isinstance(self.max_start_retries, int) and self.max_start_retries >= 1,
               "world.max_start_retries", "an integer >= 1", self.max_start_retries)
        _check(int(self.map_size ** 2 * self.landmark_density) >= 1, "world.landmark_density",
               "large enough for at least one landmark (map_size² · density >= 1)", self.landmark_density)

    @property
    def num_landmarks(self) -> int:
        return int(self.map_size ** 2 * self.landmark_density)


@dataclass(frozen=True)
class MapConfig:
    """Occupancy grid and virtual map (SPEC §3). ``occupied_logodds_cap`` keeps the reference's
    effective cap (log-odds 0.7211, p = 0.6729) so that the 0.6 / 0.49 thresholds keep their meaning."""

    resolution: float = 2.0
    sigma0: float = 1.0
    free_prob: float = 0.3
    min_prob: float = 0.05
    occupied_logodds_cap: float = 0.7211152
    explored_low: float = 0.49
    explored_high: float = 0.6
    frontier_free_below: float = 0.45
    frontier_unknown_low: float = 0.49
    frontier_unknown_high: float = 0.51
    frontier_min_unknown_neighbours: int = 2

    def __post_init__(self):
        _positive(self, "resolution", "sigma0", "occupied_logodds_cap", prefix="map")
        for n in ("free_prob", "min_prob", "explored_low", "explored_high", "frontier_free_below",
                  "frontier_unknown_low", "frontier_unknown_high"):
            v = getattr(self, n)
            _check(0.0 < v < 1.0, f"map.{n}", "in (0, 1)", v)
        _check(self.free_prob < 0.5, "map.free_prob", "< 0.5", self.free_prob)
        _check(self.min_prob < self.free_prob, "map.min_prob", "< map.free_prob", self.min_prob)
        _check(self.frontier_unknown_low < 0.5 < self.frontier_unknown_high, "map.frontier_unknown_low",
               "< 0.5 < map.frontier_unknown_high", self.frontier_unknown_low)
        _check(1 <= self.frontier_min_unknown_neighbours <= 8, "map.frontier_min_unknown_neighbours",
               "in [1, 8]", self.frontier_min_unknown_neighbours)


@dataclass(frozen=True)
class RewardConfig:
    """Training reward (SPEC §5). ``mode``: ``predict`` (belief space, fast), ``simulate`` (faithful
    ground-truth copy, SLAM re-solved) or ``none`` (no reward: evaluation)."""

    mode: str = "predict"
    distance_weight0: float = 5.0
    distance_weight1: float = 2.0
    angle_weight: float = 0.4
    occupancy_threshold: float = 0.4

    def __post_init__(self):
        _check(self.mode in REWARD_MODES, "reward.mode", f"one of {REWARD_MODES}", self.mode)
        _non_negative(self, "distance_weight0", "distance_weight1", "angle_weight", prefix="reward")
        _check(0.0 < self.occupancy_threshold < 1.0, "reward.occupancy_threshold", "in (0, 1)",
               self.occupancy_threshold)


@dataclass(frozen=True)
class GraphConfig:
    """Exploration-graph features (SPEC §4.4). ``angle_convention``: ``reference`` (relative to
    the heading, in [0, 2π)) or ``paper`` (global atan2 in (-π, π])."""

    angle_convention: str = "reference"

    def __post_init__(self):
        _check(self.angle_convention in ANGLE_CONVENTIONS, "graph.angle_convention",
               f"one of {ANGLE_CONVENTIONS}", self.angle_convention)


@dataclass(frozen=True)
class ExplorerConfig:
    """Everything one exploration episode needs."""

    world: WorldConfig = field(default_factory=WorldConfig)
    sensor: SensorConfig = field(default_factory=SensorConfig)
    motion: MotionConfig = field(default_factory=MotionConfig)
    map: MapConfig = field(default_factory=MapConfig)
    reward: RewardConfig = field(default_factory=RewardConfig)
    graph: GraphConfig = field(default_factory=GraphConfig)
    explored_fraction: float = 0.85
    max_steps: int = 5000
    track_step_metrics: bool = True

    def __post_init__(self):
        _check(0.0 < self.explored_fraction <= 1.0, "explored_fraction", "in (0, 1]", self.explored_fraction)
        _check(isinstance(self.max_steps, int) and self.max_steps >= 5, "max_steps", "an integer >= 5",
               self.max_steps)

    @classmethod
    def from_dict(cls, d: dict | None) -> ExplorerConfig:
        """Build from a nested plain dict (e.g. a Hydra/OmegaConf node); unknown keys are errors."""
        d = dict(d or {})
        subs = {"world": WorldConfig, "sensor": SensorConfig, "motion": MotionConfig, "map": MapConfig,
                "reward": RewardConfig, "graph": GraphConfig}
        known = {f.name for f in fields(cls)}
        for k in d:
            _check(k in known, f"explorer.{k}", f"one of {sorted(known)}", k)
        kwargs = {}
        for k, v in d.items():
            if k in subs:
                sub_known = {f.name for f in fields(subs[k])}
                for sk in v:
                    _check(sk in sub_known, f"{k}.{sk}", f"one of {sorted(sub_known)}", sk)
                kwargs[k] = subs[k](**dict(v))
            else:
                kwargs[k] = v
        return cls(**kwargs)

    def to_dict(self) -> dict:
        """Nested plain dict of all values."""
        return asdict(self)
