"""Supervised + GCN (the paper's fourth baseline, Chen et al. ISRR 2019): label every visited state's
candidates with the EM planner's choice (binary), train a frontier classifier, act by argmax."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch
from omegaconf import DictConfig, OmegaConf
from tensordict import TensorDict
from tqdm import tqdm

from explore_rl.envs import padded_graph
from explore_rl.models import POLICY_KEYS, FrontierNet
from explore_rl.planners import make_planner
from explore_rl.sim.config import ExplorerConfig
from explore_rl.sim.explorer import Explorer

from .common import TrainingMonitor, log_evaluation, model_config, seed_everything
from .policy import save_policy


def collect_labels(cfg: DictConfig, decisions: int, behaviour_random: float = 0.2) -> TensorDict:
    """States visited by following the label planner (with ``behaviour_random`` random moves for
    coverage), each labelled with the planner's choice."""
    explorer = OmegaConf.to_container(cfg.env.explorer, resolve=True)
    explorer.setdefault("reward", {})["mode"] = "none"
    explorer["track_step_metrics"] = False
    ex_cfg = ExplorerConfig.from_dict(explorer)
    labeller = make_planner(cfg.algo.label_planner)
    rng = np.random.default_rng(cfg.seed)
    num_actions = 1 + ex_cfg.world.num_landmarks
    rows, episode = [], 0
    with tqdm(total=decisions, desc="labels", unit="state", disable=not cfg.logger.progress) as bar:
        while len(rows) < decisions:
            ex = Explorer(ex_cfg).reset(int(cfg.seed) * 100_000 + episode)
            episode += 1
            while not ex.done and len(rows) < decisions:
                label = labeller.choose(ex)
                obs, overflow = padded_graph(ex.graph(), cfg.env.max_nodes, cfg.env.max_edges, num_actions)
                if not overflow:
                    obs["label"] = torch.tensor(label)
                    rows.append(obs)
                    bar.update(1)
                n = len(ex.candidates())
                ex.execute(int(rng.integers(n)) if rng.random() < behaviour_random else label)
    return torch.stack([TensorDict(r, batch_size=()) for r in rows])


def binary_frontier_loss(logits: torch.Tensor, mask: torch.Tensor, label: torch.Tensor) -> torch.Tensor:
    """Mean binary cross-entropy over the valid frontiers: 1 for the labelled one, 0 for the others."""
    target = torch.zeros_like(logits).scatter_(-1, label.view(-1, 1), 1.0)
    per = torch.nn.functional.binary_cross_entropy_with_logits(logits, target, reduction="none")
    return (per * mask).sum() / mask.sum().clamp_min(1)


def train_supervised(cfg: DictConfig, run_dir: Path, on_eval=None) -> Path:
    """Collect EM labels, train for ``algo.epochs``, save the classifier as a policy."""
    seed_everything(cfg.seed)
    torch.set_num_threads(1)
    data = collect_labels(cfg, cfg.collector.total_frames)
    torch.save(data, run_dir / "labels.pt")
    net = FrontierNet(model_config(cfg))
    optim = torch.optim.Adam(net.parameters(), lr=cfg.optim.lr)
    monitor = TrainingMonitor(cfg, run_dir, cfg.algo.epochs)
    monitor.log_hparams()
    gen = torch.Generator().manual_seed(cfg.seed)
    n = data.shape[0]
    for epoch in range(cfg.algo.epochs):
        perm = torch.randperm(n, generator=gen)
        losses, correct = [], 0
        for i in range(0, n, cfg.algo.batch_size):
            b = data[perm[i:i + cfg.algo.batch_size]]
            logits = net(*[b[k] for k in POLICY_KEYS])
            loss = binary_frontier_loss(logits, b["action_mask"].float(), b["label"])
            optim.zero_grad()
            loss.backward()
            optim.step()
            losses.append(loss.item())
            pred = logits.masked_fill(~b["action_mask"], float("-inf")).argmax(-1)
            correct += int((pred == b["label"]).sum())
        monitor.logger.log_scalar("train/loss", float(np.mean(losses)), step=epoch)
        monitor.logger.log_scalar("train/accuracy", correct / n, step=epoch)
        monitor.bar.update(1)
        monitor.bar.set_postfix(loss=f"{np.mean(losses):.4f}", acc=f"{correct / n:.3f}")
    monitor.close()
    if cfg.eval.interval:
        log_evaluation(net, cfg, monitor.logger, cfg.algo.epochs, on_eval)
    return save_policy(run_dir / "policy.pt", net, model_config(cfg),
                       {"algo": "supervised", "decisions": n, "epochs": cfg.algo.epochs,
                        "label_planner": cfg.algo.label_planner})
