"""TorchRL adapter: one env step = one decision (choose a frontier, drive to it).

Observation: the exploration graph as padded tensors with masks (``x``, ``node_mask``, ``edge_index``,
``edge_weight``, ``edge_mask``, ``frontier_index``, ``action_mask``) plus scalar metrics. Action: the
frontier slot (``Categorical(1 + L)``, masked by ``action_mask`` through ``ActionMask``).
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import numpy as np
import torch
from tensordict import TensorDict, TensorDictBase
from torchrl.data import Binary, Bounded, Categorical, Composite, Unbounded
from torchrl.envs import ActionMask, EnvBase, TransformedEnv

from explore_rl.sim.config import ConfigError, ExplorerConfig
from explore_rl.sim.explorer import Explorer
from explore_rl.sim.graph import ExplorationGraph
from explore_rl.sim.slam import SlamFailure

METRIC_KEYS = ("explored", "landmark_error", "max_localisation_uncertainty", "map_entropy", "distance", "env_steps")
METRIC_SOURCES = {"env_steps": "step"}


def padded_graph(graph: ExplorationGraph, max_nodes: int, max_edges: int, num_actions: int) -> tuple[dict, bool]:
    """The graph as fixed-size tensors with masks; ``overflow`` is True when it does not fit (then the
    edges and frontiers are left empty: the env truncates the episode)."""
    m, e, a = max_nodes, max_edges, num_actions
    n, ne, nf = graph.num_nodes, graph.edge_index.shape[1], len(graph.frontier_nodes)
    overflow = n > m or ne > e or nf > a
    x = torch.zeros(m, 5)
    x[:min(n, m)] = torch.from_numpy(graph.x[:m])
    nm = torch.zeros(m, dtype=torch.bool)
    nm[:min(n, m)] = True
    ei = torch.zeros(2, e, dtype=torch.int64)
    ew = torch.zeros(e)
    em = torch.zeros(e, dtype=torch.bool)
    fi = torch.zeros(a, dtype=torch.int64)
    am = torch.zeros(a, dtype=torch.bool)
    if not overflow:
        ei[:, :ne] = torch.from_numpy(graph.edge_index)
        ew[:ne] = torch.from_numpy(graph.edge_weight)
        em[:ne] = True
        fi[:nf] = torch.from_numpy(graph.frontier_nodes)
        am[:nf] = True
    return {"x": x, "node_mask": nm, "edge_index": ei, "edge_weight": ew, "edge_mask": em,
            "frontier_index": fi, "action_mask": am}, overflow


@dataclass(frozen=True)
class EnvConfig:
    """The simulator plus the padding capacity of the graph tensors and the env's base seed."""

    explorer: ExplorerConfig = field(default_factory=lambda: ExplorerConfig(track_step_metrics=False))
    max_nodes: int = 1024
    max_edges: int = 4096
    seed: int = 0

    def __post_init__(self):
        for name, low in (("max_nodes", 8), ("max_edges", 8)):
            v = getattr(self, name)
            if not isinstance(v, int) or v < low:
                raise ConfigError(f"env.{name} must be an integer >= {low} (got {v!r})")
        if not isinstance(self.seed, int) or self.seed < 0:
            raise ConfigError(f"env.seed must be an integer >= 0 (got {self.seed!r})")

    @classmethod
    def from_dict(cls, d: dict | None) -> EnvConfig:
        """Build from a nested dict: ``{"explorer": {...}, "max_nodes": ..., ...}``."""
        d = dict(d or {})
        known = {"explorer", "max_nodes", "max_edges", "seed"}
        for k in d:
            if k not in known:
                raise ConfigError(f"env.{k} is not a field (allowed: {sorted(known)})")
        ex = d.pop("explorer", None)
        base = {"track_step_metrics": False}
        base.update(dict(ex or {}))
        return cls(explorer=ExplorerConfig.from_dict(base), **d)


class ExplorationEnv(EnvBase):
    """Active-SLAM exploration as a TorchRL env over padded exploration graphs."""

    def __init__(self, cfg: EnvConfig | dict | None = None, device: str | torch.device = "cpu"):
        cfg = cfg if isinstance(cfg, EnvConfig) else EnvConfig.from_dict(cfg)
        super().__init__(device=device, batch_size=torch.Size([]))
        self.cfg = cfg
        self.explorer = Explorer(cfg.explorer)
        m, e = cfg.max_nodes, cfg.max_edges
        self.num_actions = 1 + cfg.explorer.world.num_landmarks
        a = self.num_actions
        obs = {
            "x": Unbounded(shape=(m, 5), dtype=torch.float32),
            "node_mask": Binary(n=m, shape=(m,), dtype=torch.bool),
            "edge_index": Bounded(low=0, high=m - 1, shape=(2, e), dtype=torch.int64),
            "edge_weight": Unbounded(shape=(e,), dtype=torch.float32),
            "edge_mask": Binary(n=e, shape=(e,), dtype=torch.bool),
            "frontier_index": Bounded(low=0, high=m - 1, shape=(a,), dtype=torch.int64),
            "action_mask": Binary(n=a, shape=(a,), dtype=torch.bool),
            "loop_closure": Binary(n=1, shape=(1,), dtype=torch.bool),
        }
        obs.update({k: Unbounded(shape=(1,), dtype=torch.float32) for k in METRIC_KEYS})
        self.observation_spec = Composite(obs)
        self.action_spec = Categorical(n=a, shape=(), dtype=torch.int64)
        self.reward_spec = Unbounded(shape=(1,), dtype=torch.float32)
        self.done_spec = Composite({k: Categorical(n=2, shape=(1,), dtype=torch.bool)
                                    for k in ("done", "terminated", "truncated")})
        self._rng = np.random.default_rng(cfg.seed)

    def _set_seed(self, seed: int | None) -> None:
        self._rng = np.random.default_rng(self.cfg.seed if seed is None else int(seed))

    def _observation(self, graph: ExplorationGraph, loop_closure: bool = False) -> tuple[dict, bool]:
        """Padded graph tensors plus the scalar metrics; the flag is True when the graph did not fit."""
        out, overflow = padded_graph(graph, self.cfg.max_nodes, self.cfg.max_edges, self.num_actions)
        metrics = self.explorer.metrics()
        out["loop_closure"] = torch.tensor([loop_closure])
        out.update({k: torch.tensor([metrics[METRIC_SOURCES.get(k, k)]], dtype=torch.float32) for k in METRIC_KEYS})
        return out, overflow

    def _reset(self, tensordict: TensorDictBase | None = None, **kwargs) -> TensorDictBase:
        seed = int(self._rng.integers(2 ** 31 - 1))
        self.explorer.reset(seed)
        obs, overflow = self._observation(self.explorer.graph())
        if overflow:
            g = self.explorer.graph()
            raise ConfigError(f"env.max_nodes/env.max_edges ({self.cfg.max_nodes}/{self.cfg.max_edges}) are too "
                              f"small for the first graph ({g.num_nodes} nodes, {g.edge_index.shape[1]} edges)")
        done = self.explorer.terminated
        flags = {"done": torch.tensor([done]), "terminated": torch.tensor([done]), "truncated": torch.tensor([False])}
        return TensorDict({**obs, **flags}, batch_size=())

    def _step(self, tensordict: TensorDictBase) -> TensorDictBase:
        ex = self.explorer
        action = int(tensordict["action"])
        n_cands = len(ex.candidates())
        if not 0 <= action < n_cands:
            raise ValueError(f"action {action} is not a valid frontier slot (0..{n_cands - 1}); "
                             "wrap the env in ActionMask (make_env does)")
        if ex.cfg.reward.mode == "none":
            reward, loop = 0.0, False
        else:
            r = ex.candidate_rewards()
            reward, loop = float(r.normalised[action]), r.loop_closure
        try:
            ex.execute(action)
        except SlamFailure as e:  # degenerate SLAM: end this episode, keep the run alive
            warnings.warn(f"episode truncated: {e}", RuntimeWarning, stacklevel=2)
            obs = {k: tensordict[k] for k in self.observation_spec.keys()}
            return TensorDict({**obs, "reward": torch.zeros(1), "done": torch.tensor([True]),
                               "terminated": torch.tensor([False]), "truncated": torch.tensor([True])}, batch_size=())
        obs, overflow = self._observation(ex.graph(), loop)
        terminated = ex.terminated
        truncated = (not terminated) and (ex.truncated or overflow)
        return TensorDict({**obs, "reward": torch.tensor([reward], dtype=torch.float32),
                           "done": torch.tensor([terminated or truncated]),
                           "terminated": torch.tensor([terminated]), "truncated": torch.tensor([truncated])},
                          batch_size=())


def make_env(cfg: EnvConfig | dict | None = None, device: str = "cpu") -> TransformedEnv:
    """Module-level factory (picklable for multiprocess collectors): the env inside ``ActionMask``."""
    return TransformedEnv(ExplorationEnv(cfg, device=device), ActionMask())
