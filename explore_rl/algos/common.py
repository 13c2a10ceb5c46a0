"""Pieces shared by the training loops: env factory, seeding, logging, checkpoints, periodic evaluation."""

from __future__ import annotations

import functools
import json
import os
import random
import time
from collections import deque
from pathlib import Path

import numpy as np
import torch
from omegaconf import DictConfig, OmegaConf
from torchrl.record.loggers.tensorboard import TensorboardLogger
from tqdm import tqdm

from explore_rl.envs import EnvConfig, make_env
from explore_rl.models import ModelConfig


def env_config(cfg: DictConfig) -> dict:
    """Plain dict for ``make_env`` (validated by ``EnvConfig``)."""
    d = {"explorer": OmegaConf.to_container(cfg.env.explorer, resolve=True), "max_nodes": cfg.env.max_nodes,
         "max_edges": cfg.env.max_edges, "seed": cfg.seed}
    EnvConfig.from_dict(d)  # fail fast, naming the field
    return d


def env_factory(cfg: DictConfig):
    """A picklable env factory (module-level function + plain dict) for collectors."""
    return functools.partial(make_env, env_config(cfg))


def model_config(cfg: DictConfig) -> ModelConfig:
    """The GNN config from the ``model`` group."""
    m = cfg.model
    return ModelConfig(backbone=m.backbone, hidden=m.hidden, layers=m.layers, edge_weight=m.edge_weight,
                       normalise_features=m.normalise_features, aggr=m.aggr,
                       encode_inputs=m.encode_inputs)


def seed_everything(seed: int) -> None:
    """Seed torch and python's RNG of the training process (envs have their own Generators)."""
    torch.manual_seed(seed)
    random.seed(seed)
    np.random.seed(seed)  # only third-party code reads the global numpy RNG; ours never does


def flat_hparams(cfg: DictConfig) -> dict:
    """The config flattened to scalar leaves, for TensorBoard's hparams."""
    out = {}

    def walk(prefix, node):
        if isinstance(node, dict):
            for k, v in node.items():
                walk(f"{prefix}.{k}" if prefix else str(k), v)
        else:
            out[prefix] = node if isinstance(node, int | float | str | bool) else json.dumps(node)

    walk("", OmegaConf.to_container(cfg, resolve=True))
    return out


class TrainingMonitor:
    """TensorBoard scalars, the reference's windowed average reward, episode metrics and a progress bar."""

    def __init__(self, cfg: DictConfig, run_dir: Path, total: int, initial: int = 0):
        self.cfg = cfg
        self.logger = TensorboardLogger(exp_name="tb", log_dir=str(run_dir))
        self.rewards: deque[float] = deque(maxlen=cfg.logger.avg_window)
        self.episodes = 0
        self.bar = tqdm(total=total, initial=initial, unit="dec", desc="train", disable=not cfg.logger.progress,
                        mininterval=2.0)
        self.t0, self.f0 = time.perf_counter(), initial
        self.last_log = initial

    def log_hparams(self) -> None:
        try:
            self.logger.log_hparams(flat_hparams(self.cfg))
        except Exception as e:  # hparams are a convenience; never stop a run for them
            print(f"warning: could not log hparams: {e}")

    def observe(self, data, frames: int, extra: dict) -> dict:
        """Record a collected batch (flat [N]); log every ``log_interval`` decisions; returns episode rows."""
        self.rewards.extend(data["next", "reward"].reshape(-1).tolist())
        done = data["next", "done"].reshape(-1)
        rows = []
        if done.any():
            nxt = data["next"][done]
            for i in range(nxt.shape[0]):
                self.episodes += 1
                rows.append({k: float(nxt[k][i]) for k in ("explored", "landmark_error",
                                                          "max_localisation_uncertainty", "distance", "env_steps")})
                for k, v in rows[-1].items():
                    self.logger.log_scalar(f"episode/{k}", v, step=frames)
        self.bar.update(frames - self.bar.n)
        rate = (frames - self.f0) / max(time.perf_counter() - self.t0, 1e-9)
        avg = float(np.mean(self.rewards)) if self.rewards else 0.0
        self.bar.set_postfix(dec_s=f"{rate:.1f}", avg_r=f"{avg:+.3f}", ep=self.episodes)
        if frames - self.last_log >= self.cfg.logger.log_interval:
            self.last_log = frames
            self.logger.log_scalar("train/avg_reward", avg, step=frames)
            self.logger.log_scalar("train/decisions_per_s", rate, step=frames)
            for k, v in extra.items():
                self.logger.log_scalar(k, float(v), step=frames)
        return rows

    def close(self) -> None:
        self.bar.close()


def save_checkpoint(path: Path, state: dict) -> None:
    """torch.save to a temp file, then rename: a kill at any moment leaves the previous checkpoint."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    torch.save(state, tmp)
    os.replace(tmp, path)


def resume_state(cfg: DictConfig, path: Path, loss, optim) -> dict | None:
    """With ``checkpoint.resume`` and a checkpoint at ``path``: restore the loss (networks, target,
    schedule buffers), the optimiser and the RNG states, and return the checkpoint (counters, extras)."""
    if not (cfg.checkpoint.resume and path.exists()):
        return None
    state = torch.load(path, map_location="cpu", weights_only=False)
    loss.load_state_dict(state["loss"])
    optim.load_state_dict(state["optim"])
    set_rng_state(state["rng"])
    print(f"resumed from {path} at {state['frames']} decisions, {state['updates']} updates")
    return state


def rng_state() -> dict:
    """RNG states of the training process."""
    return {"torch": torch.get_rng_state(), "python": random.getstate(), "numpy": np.random.get_state()}


def set_rng_state(s: dict) -> None:
    """Restore ``rng_state()``."""
    torch.set_rng_state(s["torch"])
    random.setstate(s["python"])
    np.random.set_state(s["numpy"])


def evaluate_policy(score, cfg: DictConfig):
    """Greedy episodes of a scorer on the fixed ``eval.seeds`` (nearest to the test protocol): the mean
    final metrics and the first episode's final ``Explorer`` (for a map image)."""
    from explore_rl.planners import PolicyPlanner
    from explore_rl.sim.config import ExplorerConfig
    from explore_rl.sim.explorer import Explorer

    explorer = OmegaConf.to_container(cfg.env.explorer, resolve=True)
    explorer.setdefault("reward", {})["mode"] = "none"
    explorer["track_step_metrics"] = False
    planner = PolicyPlanner(score)
    finals, first = [], None
    for seed in cfg.eval.seeds:
        ex = Explorer(ExplorerConfig.from_dict(explorer)).reset(int(seed))
        while not ex.done:
            ex.execute(planner.choose(ex))
        m = ex.metrics()
        m["success"] = float(ex.explored_enough)
        finals.append(m)
        first = first or ex
    means = {f"eval/{k}": float(np.mean([f[k] for f in finals]))
             for k in ("landmark_error", "max_localisation_uncertainty", "explored", "distance", "step", "success")}
    return means, first


def log_evaluation(net, cfg: DictConfig, logger, step: int, on_eval=None) -> None:
    """Evaluate ``net`` greedily (``evaluate_policy``), log the means as scalars at ``step`` and hand the
    first episode's ``Explorer`` to ``on_eval(explorer, logger, step)``."""
    from .policy import graph_scorer

    means, ex = evaluate_policy(graph_scorer(net), cfg)
    for k, v in means.items():
        logger.log_scalar(k, v, step=step)
    if ex is not None and on_eval is not None:
        on_eval(ex, logger, step)


def make_collector(cfg: DictConfig, factory, policy, frames_done: int):
    """A ``Collector`` (``collector.workers`` = 1) or ``MultiSyncCollector`` for the remaining decisions
    (rounded up to whole batches), seeded from (seed, decisions done) so a resumed run sees fresh worlds."""
    from torchrl.collectors import Collector, MultiSyncCollector

    fpb = cfg.collector.frames_per_batch
    remaining = max(0, cfg.collector.total_frames - frames_done)
    if remaining == 0:
        return None
    kwargs = dict(frames_per_batch=fpb, total_frames=((remaining + fpb - 1) // fpb) * fpb,
                  auto_register_policy_transforms=False)
    if cfg.collector.workers > 1:
        collector = MultiSyncCollector([factory] * cfg.collector.workers, policy, **kwargs)
    else:
        collector = Collector(factory, policy, **kwargs)
    collector.set_seed(cfg.seed + frames_done)
    return collector


class PeriodicTasks:
    """Checkpoint every ``checkpoint.interval`` decisions; every ``eval.interval`` decisions evaluate
    greedily on the fixed seeds and hand the first seed's final ``Explorer`` to ``on_eval(explorer, logger,
    decisions)`` (the CLI logs its map image; plotting lives in a later layer)."""

    def __init__(self, cfg: DictConfig, frames: int, checkpoint, net, monitor: TrainingMonitor, on_eval=None):
        self.cfg, self.checkpoint, self.net, self.monitor, self.on_eval = cfg, checkpoint, net, monitor, on_eval
        self.last_ckpt = self.last_eval = frames

    def __call__(self, frames: int) -> None:
        if frames - self.last_ckpt >= self.cfg.checkpoint.interval:
            self.checkpoint()
            self.last_ckpt = frames
        if self.cfg.eval.interval and frames - self.last_eval >= self.cfg.eval.interval:
            self.last_eval = frames
            log_evaluation(self.net, self.cfg, self.monitor.logger, frames, self.on_eval)
