"""DQN over frontier slots (SPEC §7.1) on TorchRL parts: ``QValueModule`` with the action mask,
``DQNLoss`` (double DQN switchable; the target's max runs over the *next* state's valid frontiers),
hard or soft target updates, a replay buffer, MC-dropout (or ε-greedy) exploration."""

from __future__ import annotations

from pathlib import Path

import torch
from omegaconf import DictConfig
from tensordict.nn import TensorDictModule, TensorDictSequential
from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer
from torchrl.envs.utils import ExplorationType
from torchrl.modules import EGreedyModule, QValueModule
from torchrl.objectives import DQNLoss, HardUpdate, SoftUpdate

from explore_rl.models import POLICY_KEYS, FrontierNet, MCDropout

from .common import (
    PeriodicTasks,
    TrainingMonitor,
    env_factory,
    make_collector,
    model_config,
    resume_state,
    rng_state,
    save_checkpoint,
    seed_everything,
)
from .policy import save_policy


def make_dqn_parts(cfg: DictConfig, action_spec):
    """(network, greedy policy, exploration policy, loss, target updater, dropout or ε module)."""
    ex = cfg.exploration
    if ex.kind not in ("mc_dropout", "egreedy"):
        raise ValueError(f"exploration.kind must be 'mc_dropout' or 'egreedy' (got {ex.kind!r})")
    drop = MCDropout(ex.p_init, ex.p_end, ex.annealing_steps, ex.hold_steps, ex.p_train) \
        if ex.kind == "mc_dropout" else None
    net = FrontierNet(model_config(cfg), drop)
    policy = TensorDictSequential(
        TensorDictModule(net, in_keys=list(POLICY_KEYS), out_keys=["action_value"]),
        QValueModule(spec=action_spec, action_mask_key="action_mask"))
    schedule = net.drop
    explore = policy
    if ex.kind == "egreedy":
        schedule = EGreedyModule(action_spec.clone(), eps_init=ex.p_init, eps_end=ex.p_end,
                                 annealing_num_steps=ex.annealing_steps, action_mask_key="action_mask")
        explore = TensorDictSequential(policy, schedule)
    loss = DQNLoss(policy, delay_value=True, double_dqn=cfg.algo.double_dqn, action_space=action_spec)
    loss.make_value_estimator(gamma=cfg.algo.gamma)
    if cfg.algo.target_update == "hard":
        updater = HardUpdate(loss, value_network_update_interval=cfg.algo.target_update_interval)
    elif cfg.algo.target_update == "soft":
        updater = SoftUpdate(loss, tau=cfg.algo.tau)
    else:
        raise ValueError(f"algo.target_update must be 'hard' or 'soft' (got {cfg.algo.target_update!r})")
    if ex.kind == "mc_dropout" and ex.p_train > 0:
        loss.deterministic_sampling_mode = ExplorationType.MEAN  # online net trains with p_train dropout
        for k in loss.target_value_network_params.keys(True, True):
            if k[-1] == "p_train":  # the target net never drops
                loss.target_value_network_params[k].zero_()
    return net, policy, explore, loss, updater, schedule


def mark_loop_closures_terminal(data) -> None:
    """SPEC §7.1: a transition whose best frontier was not the nearest one does not bootstrap. Only
    ``terminated`` is set (the TD target masks on it); ``done`` keeps marking real episode ends."""
    data["next", "terminated"] = data["next", "terminated"] | data["next", "loop_closure"]


def train_dqn(cfg: DictConfig, run_dir: Path, on_eval=None) -> Path:
    """The DQN loop, TorchRL sota style; returns the path of the final policy file."""
    seed_everything(cfg.seed)
    torch.set_num_threads(1)
    factory = env_factory(cfg)
    probe = factory()
    net, policy, explore, loss, updater, schedule = make_dqn_parts(cfg, probe.action_spec)
    probe.close()
    optim = torch.optim.Adam(loss.parameters(), lr=cfg.optim.lr)
    rb = TensorDictReplayBuffer(storage=LazyTensorStorage(cfg.buffer.size), batch_size=cfg.algo.batch_size)
    ckpt_path = run_dir / "checkpoint.pt"
    frames, updates, episodes = 0, 0, 0
    state = resume_state(cfg, ckpt_path, loss, optim)
    if state is not None:
        if "egreedy" in state:
            schedule.load_state_dict(state["egreedy"])
        frames, updates, episodes = state["frames"], state["updates"], state["episodes"]
        if state.get("buffer") is not None:
            rb.extend(state["buffer"])
    monitor = TrainingMonitor(cfg, run_dir, cfg.collector.total_frames, frames)
    monitor.episodes = episodes
    if frames == 0:
        monitor.log_hparams()

    def checkpoint(path: Path = ckpt_path) -> None:
        state = {"loss": loss.state_dict(), "optim": optim.state_dict(), "frames": frames, "updates": updates,
                 "episodes": monitor.episodes, "rng": rng_state(), "config": dict(cfg),
                 "buffer": rb[:] if cfg.buffer.save_with_checkpoint and len(rb) else None}
        if cfg.exploration.kind == "egreedy":
            state["egreedy"] = schedule.state_dict()
        save_checkpoint(path, state)

    periodic = PeriodicTasks(cfg, frames, checkpoint, net, monitor, on_eval)
    collector = make_collector(cfg, factory, explore, frames)
    if collector is not None:
        try:
            for data in collector:
                data = data.reshape(-1)
                if cfg.algo.terminal_on_loop_closure:
                    mark_loop_closures_terminal(data)
                rb.extend(data)
                frames += data.numel()
                schedule.step(data.numel())
                extra = {"explore/rate": float(schedule.p if hasattr(schedule, "p") else schedule.eps)}
                if frames >= cfg.algo.init_random_frames and len(rb) >= cfg.algo.batch_size:
                    for _ in range(cfg.algo.updates_per_batch):
                        sample = rb.sample()
                        out = loss(sample)
                        optim.zero_grad()
                        out["loss"].backward()
                        torch.nn.utils.clip_grad_value_(loss.parameters(), cfg.optim.grad_clip_value)
                        torch.nn.utils.clip_grad_norm_(loss.parameters(), cfg.optim.max_grad_norm)
                        optim.step()
                        updater.step()
                        updates += 1
                    extra["train/loss"] = out["loss"].item()
                    extra["train/chosen_q"] = float(data["chosen_action_value"].mean()) \
                        if "chosen_action_value" in data.keys() else float("nan")
                collector.update_policy_weights_()
                monitor.observe(data, frames, extra)
                periodic(frames)
        finally:
            collector.shutdown()
    checkpoint()
    monitor.close()
    return save_policy(run_dir / "policy.pt", net, model_config(cfg),
                       {"algo": "dqn", "decisions": frames, "updates": updates, "episodes": monitor.episodes})
