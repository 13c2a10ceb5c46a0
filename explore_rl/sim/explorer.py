"""``Explorer``: one exploration episode — ground truth, SLAM, maps, candidates, graph, reward, metrics."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .config import ExplorerConfig
from .frontiers import Candidates, candidates, frontier_cells
from .graph import ExplorationGraph, build_graph
from .maps import MapContext
from .metrics import binary_map_entropy, landmark_error, max_localisation_uncertainty, reference_map_entropy
from .occupancy import explored_fraction
from .paths import line_plan, path_cost
from .prediction import BeliefPredictor
from .reward import CandidateRewards, normalise
from .slam import Marginals, Slam
from .timing import phase
from .world import World

INITIAL_SCAN = np.array([1.0, 1.0, math.pi / 2])  # the reference's 4-step "360° scan" (a diamond)


@dataclass
class _Decision:
    """What is computed once per decision point and shared (cleared by every low-level step)."""

    candidates: Candidates | None = None
    traces: np.ndarray | None = None
    graph: ExplorationGraph | None = None
    rewards: CandidateRewards | None = None


def advance(world: World, slam: Slam, odom: np.ndarray) -> None:
    """One low-level step on a world and its SLAM: true motion, odometry factor, scan, iSAM2 update."""
    world.move(odom)
    slam.add_odometry(odom)
    slam.add_measurements(world.measure())
    slam.update()


class Explorer:
    """Owns one episode. ``reset(seed)``, then repeatedly ``candidates()`` / ``graph()`` /
    ``candidate_rewards()`` and ``execute(i)`` until ``done``."""

    def __init__(self, cfg: ExplorerConfig | None = None):
        self.cfg = cfg or ExplorerConfig()
        self.maps = MapContext.for_config(self.cfg)
        self.world: World | None = None

    # ------------------------------------------------------------------ episode
    def reset(self, seed: int) -> Explorer:
        """Start a new episode; retry with a derived world while the initial scan maps no landmark."""
        for attempt in range(self.cfg.world.max_start_retries):
            self._start(seed, attempt)
            if len(self.slam.landmark_keys):
                return self
        raise RuntimeError(f"seed {seed}: no landmark mapped after {self.cfg.world.max_start_retries} starts; "
                           "raise world.landmark_density or world.max_start_retries")

    def _start(self, seed: int, attempt: int) -> None:
        self.seed, self.attempt = seed, attempt
        self.world = World(self.cfg, seed, attempt)
        self.slam = Slam(self.cfg, self.world.start_pose)
        self.steps, self.distance, self.decisions = 0, 0.0, 0
        self.records: list[dict] = []
        self.slam.add_measurements(self.world.measure())
        self.slam.update()
        self.steps = 1
        self._refresh()
        for _ in range(4):
            self._step(INITIAL_SCAN)

    def _require(self) -> None:
        if self.world is None:
            raise RuntimeError("call Explorer.reset(seed) first")

    def _step(self, odom: np.ndarray) -> None:
        """One low-level step: true motion, odometry factor, scan, iSAM2 update, map update."""
        before = self.world.pose[:2].copy()
        with phase("slam_update"):
            advance(self.world, self.slam, odom)
        self.distance += float(np.hypot(*(self.world.pose[:2] - before)))
        self.steps += 1
        self._refresh()

    def _refresh(self) -> None:
        with phase("occupancy"):
            self.prob = self.maps.occupancy(self.slam.poses, self.slam.landmarks)
        self.explored = explored_fraction(self.maps.grid, self.cfg, self.prob, self.maps.inner)
        self._decision = _Decision()
        if self.cfg.track_step_metrics:
            self.records.append(self.metrics())

    @property
    def explored_enough(self) -> bool:
        """The explored fraction of the inner map exceeds ``explored_fraction``."""
        return self.explored > self.cfg.explored_fraction

    @property
    def terminated(self) -> bool:
        """Explored enough, or no frontier is left."""
        self._require()
        return self.explored_enough or len(self.candidates()) == 0

    @property
    def truncated(self) -> bool:
        """The step limit was reached (and the episode did not terminate)."""
        self._require()
        return self.steps >= self.cfg.max_steps and not self.terminated

    @property
    def done(self) -> bool:
        """Terminated or truncated."""
        return self.terminated or self.truncated

    # ------------------------------------------------------------------ decision point
    def marginals(self) -> Marginals:
        """Marginal covariances of every pose and landmark (cached per step)."""
        self._require()
        if self.slam.has_marginals:
            return self.slam.marginals()
        with phase("marginals"):
            return self.slam.marginals()

    def candidates(self) -> Candidates:
        """Candidate frontiers of the current belief (no ground truth)."""
        self._require()
        d = self._decision
        if d.candidates is None:
            with phase("frontiers"):
                cells = frontier_cells(self.maps.grid, self.cfg, self.prob, self.maps.inner)
                d.candidates = candidates(self.maps.grid, cells, self.maps.centres, self.slam.pose[:2],
                                          self.slam.landmarks)
        return d.candidates

    def virtual_map_traces(self) -> np.ndarray:
        """tr(Σ) of every virtual landmark (flat over the grid) for the current belief."""
        d = self._decision
        if d.traces is None:
            pose_cov = self.marginals().pose_cov
            with phase("virtual_map"):
                _, d.traces = self.maps.build(self.slam.poses, pose_cov, self.slam.landmarks)
        return d.traces

    def graph(self) -> ExplorationGraph:
        """The exploration graph of the current state (SLAM estimates, marginals and candidates only)."""
        d = self._decision
        if d.graph is None:
            cands, marg, traces, s = self.candidates(), self.marginals(), self.virtual_map_traces(), self.slam
            with phase("graph_build"):
                d.graph = build_graph(
                    s.poses, marg.pose_cov, s.landmarks, s.landmark_keys, marg.landmark_cov, s.odometry_array(),
                    *s.measurement_arrays(), cands, traces[cands.cells],
                    lambda pts: self.prob[self.maps.grid.cell_of(pts)], self.cfg.graph.angle_convention)
        return d.graph

    def plan(self, i: int) -> np.ndarray:
        """Odometry commands to reach candidate ``i`` from the estimated pose."""
        cands = self.candidates()
        if not 0 <= i < len(cands):
            raise IndexError(f"candidate index {i} out of range [0, {len(cands)})")
        return line_plan(self.slam.pose, cands.positions[i], self.cfg.motion.max_edge_length)

    def candidate_rewards(self, mode: str | None = None) -> CandidateRewards:
        """Raw and normalised training reward of every candidate (an oracle: uses ground truth)."""
        mode = mode or self.cfg.reward.mode
        d = self._decision
        if d.rewards is not None and mode == self.cfg.reward.mode:
            return d.rewards
        cands = self.candidates()
        if len(cands) == 0:
            raise RuntimeError("no candidate frontier: the episode is over")
        if mode == "none":
            raise ValueError("reward.mode is 'none': candidate rewards are not computed")
        u0 = self.maps.utility(self.prob, self.virtual_map_traces(), 0.0)
        plans = [self.plan(i) for i in range(len(cands))]
        with phase(f"reward_{mode}"):
            raw = self._raw_rewards(mode, u0, plans)
        out = normalise(raw)
        if mode == self.cfg.reward.mode:
            d.rewards = out
        return out

    def _raw_rewards(self, mode: str, u0: float, plans: list[np.ndarray]) -> np.ndarray:
        """U0 − U1 of every candidate plan, U1 from the belief after the plan in the given mode."""
        if mode == "predict":
            pred = BeliefPredictor(self.cfg, self.slam.poses, self.slam.landmarks, self.slam.landmark_keys,
                                   self.marginals())
            past = self.maps.visibility(self.slam.poses)  # past poses do not move in belief space
            t = self.slam.num_poses
            after = []
            for p in plans:
                b = pred.predict(p, (self.world.pose, self.world.landmarks))
                vis = self.maps.visibility(b.poses[t:], first_index=t, base=past)
                after.append(self.maps.build(b.poses, b.pose_cov, b.landmarks, vis))
        elif mode == "simulate":
            after = [self._simulate(p) for p in plans]
        else:
            raise ValueError(f"reward.mode must be one of ('predict', 'simulate', 'none') (got {mode!r})")
        aw = self.cfg.reward.angle_weight
        return np.array([u0 - self.maps.utility(prob, tr, path_cost(p, aw))
                         for (prob, tr), p in zip(after, plans, strict=True)])

    def simulated_slam(self, plan: np.ndarray) -> Slam:
        """SLAM after running ``plan`` on copies of the true world (noise streams copied) and of SLAM,
        re-solved (the faithful ``simulate`` reward; ground truth). The episode itself is untouched."""
        world, slam = self.world.copy(), self.slam.copy_resolved()
        for odom in plan:
            advance(world, slam, odom)
        return slam

    def _simulate(self, plan: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Maps after the simulated plan."""
        slam = self.simulated_slam(plan)
        return self.maps.build(slam.poses, slam.marginals().pose_cov, slam.landmarks)

    def execute(self, i: int) -> int:
        """Drive to candidate ``i`` step by step, stopping early when the episode ends; returns the steps."""
        plan = self.plan(i)
        n = 0
        for odom in plan:
            self._step(odom)
            n += 1
            if self.explored_enough or self.steps >= self.cfg.max_steps:
                break
        self.decisions += 1
        return n

    # ------------------------------------------------------------------ metrics
    def metrics(self) -> dict:
        """SPEC §8.2 metrics of the current step (landmark error uses ground truth: scoring only)."""
        s = self.slam
        return {
            "step": self.steps,
            "landmark_error": landmark_error(self.world.landmarks, s.landmark_keys, s.landmarks),
            "max_localisation_uncertainty": max_localisation_uncertainty(self.marginals().pose_cov),
            "map_entropy": reference_map_entropy(self.prob, self.maps.inner),
            "binary_map_entropy": binary_map_entropy(self.prob, self.maps.inner),
            "explored": self.explored,
            "distance": self.distance,
            "mapped_landmarks": len(s.landmark_keys),
        }
