"""Actor-critic over frontier slots on TorchRL parts: a masked categorical actor over the frontiers, a
graph-level critic, n-step returns as in the reference (GAE with λ = 1) or GAE, and an entropy bonus that
has a gradient (the reference's was detached).

``algo.name=a2c`` is the reference's A2C (SPEC §7.2): one gradient step per rollout. ``algo.name=ppo`` is
PPO from the same parts: ``update_epochs`` passes over each rollout in shuffled minibatches with the
clipped surrogate of ``ClipPPOLoss``, so every decision is learnt from several times. ``algo.critic=frontier``
replaces the graph-level critic by a per-frontier one and the sampled-action gradient by the all-action
one (``frontier_critic.py``)."""

from __future__ import annotations

from pathlib import Path

import torch
from omegaconf import DictConfig
from tensordict.nn import TensorDictModule
from torchrl.modules import MaskedCategorical, ProbabilisticActor, ValueOperator
from torchrl.objectives import A2CLoss, ClipPPOLoss
from torchrl.objectives.value import GAE

from explore_rl.models import GRAPH_KEYS, POLICY_KEYS, FrontierNet, MCDropout, ValueNet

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
from .frontier_critic import FrontierCriticLoss
from .policy import save_policy


def make_a2c_parts(cfg: DictConfig, action_spec):
    """(actor network, actor, critic, advantage module or None, loss)."""
    ex = cfg.exploration
    drop = MCDropout(ex.p_init, ex.p_end, ex.annealing_steps, ex.hold_steps, ex.p_train) \
        if ex.kind == "mc_dropout" and ex.p_init > 0 else None
    net = FrontierNet(model_config(cfg), drop)
    actor = ProbabilisticActor(TensorDictModule(net, in_keys=list(POLICY_KEYS), out_keys=["logits"]),
                               in_keys={"logits": "logits", "mask": "action_mask"}, out_keys=["action"],
                               distribution_class=MaskedCategorical, return_log_prob=True, spec=action_spec)
    if cfg.algo.critic == "frontier":
        if cfg.algo.name != "a2c":
            raise ValueError("algo.critic=frontier goes with algo=a2c (PPO's clipped loss needs the state critic)")
        critic_net = FrontierNet(model_config(cfg))
        loss = FrontierCriticLoss(net, critic_net, cfg.algo.gamma, cfg.algo.entropy_coeff, cfg.algo.critic_coeff,
                                  cfg.algo.critic_bootstrap)
        return net, actor, critic_net, None, loss
    if cfg.algo.critic != "state":
        raise ValueError(f"algo.critic must be 'state' or 'frontier' (got {cfg.algo.critic!r})")
    if cfg.algo.name == "a2c" and cfg.algo.update_epochs != 1:
        raise ValueError("A2C with the graph-level critic is on-policy: algo.update_epochs must be 1 (use "
                         "algo=ppo or algo.critic=frontier to reuse batches)")
    critic = ValueOperator(ValueNet(model_config(cfg), cfg.model.value_hidden), in_keys=list(GRAPH_KEYS))
    if cfg.algo.value_estimator not in ("nstep", "gae"):
        raise ValueError(f"algo.value_estimator must be 'nstep' or 'gae' (got {cfg.algo.value_estimator!r})")
    lmbda = 1.0 if cfg.algo.value_estimator == "nstep" else cfg.algo.gae_lambda
    advantage = GAE(gamma=cfg.algo.gamma, lmbda=lmbda, value_network=critic, deactivate_vmap=True)
    common = dict(entropy_coeff=cfg.algo.entropy_coeff, critic_coeff=cfg.algo.critic_coeff, loss_critic_type="l2")
    if cfg.algo.name == "ppo":
        loss = ClipPPOLoss(actor, critic, clip_epsilon=cfg.algo.clip_epsilon,
                           normalize_advantage=cfg.algo.normalise_advantage, **common)
    else:
        loss = A2CLoss(actor, critic, **common)
    return net, actor, critic, advantage, loss


def minibatches(flat, size: int):
    """One shuffled pass over a flat batch in minibatches of at most ``size``."""
    order = torch.randperm(flat.numel())
    for start in range(0, flat.numel(), size):
        yield flat[order[start:start + size]]


def entropy_coeff_at(frames: int, algo) -> float:
    """The entropy bonus after ``frames`` decisions: ``entropy_coeff`` annealed linearly to
    ``entropy_coeff_end`` over ``entropy_anneal_frames`` (constant when the end is unset)."""
    if algo.entropy_coeff_end is None:
        return float(algo.entropy_coeff)
    frac = min(1.0, frames / max(1, algo.entropy_anneal_frames))
    return float(algo.entropy_coeff + frac * (algo.entropy_coeff_end - algo.entropy_coeff))


def normalised_advantage(data) -> None:
    """Standardise ``advantage`` over the batch in place (for A2C; PPO's loss does its own)."""
    adv = data["advantage"]
    if adv.numel() > 1:
        data["advantage"] = (adv - adv.mean()) / adv.std().clamp_min(1e-6)


def train_a2c(cfg: DictConfig, run_dir: Path, on_eval=None) -> Path:
    """The actor-critic loop: collect ``frames_per_batch`` decisions, then ``update_epochs`` passes of
    minibatch updates over them (A2C: one step on the whole batch); returns the policy file."""
    seed_everything(cfg.seed)
    torch.set_num_threads(1)
    factory = env_factory(cfg)
    probe = factory()
    net, actor, critic, advantage, loss = make_a2c_parts(cfg, probe.action_spec)
    probe.close()
    optim = torch.optim.Adam(loss.parameters(), lr=cfg.optim.lr)
    ckpt_path = run_dir / "checkpoint.pt"
    frames, updates, episodes = 0, 0, 0
    state = resume_state(cfg, ckpt_path, loss, optim)
    if state is not None:
        frames, updates, episodes = state["frames"], state["updates"], state["episodes"]
    monitor = TrainingMonitor(cfg, run_dir, cfg.collector.total_frames, frames)
    monitor.episodes = episodes
    if frames == 0:
        monitor.log_hparams()

    def checkpoint() -> None:
        save_checkpoint(ckpt_path, {"loss": loss.state_dict(), "optim": optim.state_dict(), "frames": frames,
                                    "updates": updates, "episodes": monitor.episodes, "rng": rng_state(),
                                    "config": dict(cfg)})

    periodic = PeriodicTasks(cfg, frames, checkpoint, net, monitor, on_eval)
    collector = make_collector(cfg, factory, actor, frames)
    if collector is not None:
        try:
            for data in collector:
                loss.entropy_coeff = entropy_coeff_at(frames, cfg.algo)
                logs = []
                for batch in updates_of(data, advantage, cfg.algo):
                    out = loss(batch)
                    total_loss = out["loss_objective"] + out["loss_critic"] + out.get("loss_entropy", 0.0)
                    optim.zero_grad()
                    total_loss.backward()
                    torch.nn.utils.clip_grad_value_(loss.parameters(), cfg.optim.grad_clip_value)
                    torch.nn.utils.clip_grad_norm_(loss.parameters(), cfg.optim.max_grad_norm)
                    optim.step()
                    updates += 1
                    logs.append(out.detach())
                flat = data.reshape(-1)
                frames += flat.numel()
                if net.drop is not None:
                    net.drop.step(flat.numel())
                collector.update_policy_weights_()
                monitor.observe(flat, frames, {**loss_logs(logs), "train/entropy_coeff": float(loss.entropy_coeff)})
                periodic(frames)
        finally:
            collector.shutdown()
    checkpoint()
    monitor.close()
    return save_policy(run_dir / "policy.pt", net, model_config(cfg),
                       {"algo": cfg.algo.name, "decisions": frames, "updates": updates, "episodes": monitor.episodes})


def updates_of(data, advantage, algo):
    """The minibatches one collected batch (time last) is learnt from: ``update_epochs`` shuffled passes
    of ``minibatch_size`` (0 = the whole batch), with advantages from the current critic before each pass
    (none for the frontier critic, whose loss bootstraps itself)."""
    for _ in range(algo.update_epochs):
        if advantage is not None:
            with torch.no_grad():
                advantage(data)
        flat = data.reshape(-1)
        if advantage is not None and algo.name == "a2c" and algo.normalise_advantage:
            normalised_advantage(flat)
        yield from minibatches(flat, algo.minibatch_size or flat.numel())


def loss_logs(outs) -> dict[str, float]:
    """Mean of the loss terms (and PPO's clip fraction, KL estimate, explained variance) over one batch's updates."""
    names = ("loss_objective", "loss_critic", "entropy", "clip_fraction", "kl_approx", "explained_variance",
             "chosen_q")
    keys = [k for k in names if k in outs[0].keys()]
    return {f"train/{k}": float(sum(o[k].float().mean() for o in outs) / len(outs)) for k in keys}
