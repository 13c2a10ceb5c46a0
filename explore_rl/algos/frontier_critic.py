"""Actor-critic with a per-frontier critic (``algo.critic=frontier``).

The paper writes the critic as V(G) = max_f Q(G, f); the reference code used a separate graph-level V
(SPEC §6.3). Here the critic is a second frontier-scoring GNN, Q(G, f), learnt by expected-SARSA
regression on the decisions taken, y = r + γ·(1 − terminated)·V(G') with V(G') = Σ_f π(f|G')·Q(G', f)
(or the paper's max_f Q(G', f)). The actor is improved on *all* valid frontiers of each state (the
all-action policy gradient Σ_f ∇π(f|G)·A(G, f), A = Q − V held fixed), not only on the one it sampled.

Why: the training reward is close to a contextual bandit whose best arm is the nearest frontier in
most states. A sampled-action policy gradient (A2C, PPO) collapses onto the nearest frontier early and
then rarely samples the candidates that win the loop-closure states, so it never learns them; here
every candidate gets a gradient in every state, and the critic learns their values by regression the
way DQN does. Both losses use only (s, a, r, s'), so reusing a batch for several passes is sound.
"""

from __future__ import annotations

import torch
from tensordict import TensorDict, TensorDictBase
from torchrl.objectives import LossModule

from explore_rl.models import POLICY_KEYS, FrontierNet


def masked_policy(logits: torch.Tensor, mask: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """(π, log π) over the valid frontier slots; both exactly 0 on invalid slots."""
    logp = torch.log_softmax(logits.masked_fill(~mask, float("-inf")), -1)
    logp = logp.masked_fill(~mask, 0.0)
    return logp.exp() * mask, logp


def state_value(q: torch.Tensor, pi: torch.Tensor, mask: torch.Tensor, kind: str) -> torch.Tensor:
    """V(G) from the frontier values: Σ_f π(f)·Q(f) (``expected``) or max over valid f (``max``)."""
    if kind == "max":
        return q.masked_fill(~mask, float("-inf")).amax(-1)
    return (pi * q.masked_fill(~mask, 0.0)).sum(-1)


class FrontierCriticLoss(LossModule):
    """Critic, actor and entropy terms of the frontier-critic actor-critic (see the module docstring).

    Reads the POLICY_KEYS, ``action_mask``, ``action`` and ``("next", ...)`` reward / terminated /
    observation of a batch; returns ``loss_objective``, ``loss_critic``, ``loss_entropy``, ``entropy`` and
    the mean ``chosen_q``."""

    _schedulable_buffers = frozenset({"entropy_coeff"})

    def __init__(self, actor_net: FrontierNet, critic_net: FrontierNet, gamma: float, entropy_coeff: float,
                 critic_coeff: float, bootstrap: str = "expected"):
        super().__init__()
        if bootstrap not in ("expected", "max"):
            raise ValueError(f"algo.critic_bootstrap must be 'expected' or 'max' (got {bootstrap!r})")
        self.actor_net, self.critic_net = actor_net, critic_net
        self.gamma, self.critic_coeff, self.bootstrap = gamma, critic_coeff, bootstrap
        self.register_buffer("entropy_coeff", torch.tensor(float(entropy_coeff)))

    def forward(self, td: TensorDictBase) -> TensorDict:
        obs = [td[k] for k in POLICY_KEYS]
        mask = td["action_mask"]
        pi, logp = masked_policy(self.actor_net(*obs), mask)
        q = self.critic_net(*obs)
        with torch.no_grad():
            nxt = td["next"]
            next_obs = [nxt[k] for k in POLICY_KEYS]
            next_mask = nxt["action_mask"]
            next_pi, _ = masked_policy(self.actor_net(*next_obs), next_mask)
            v_next = state_value(self.critic_net(*next_obs), next_pi, next_mask, self.bootstrap)
            # a state without frontiers has no value (the episode ended there)
            v_next = torch.where(next_mask.any(-1), v_next, torch.zeros_like(v_next))
            alive = 1.0 - nxt["terminated"].float().squeeze(-1)
            target = nxt["reward"].squeeze(-1) + self.gamma * alive * v_next
        action = td["action"].long()
        chosen_q = q.gather(-1, action.unsqueeze(-1)).squeeze(-1)
        loss_critic = self.critic_coeff * torch.mean((chosen_q - target) ** 2)
        # −Σ_f π(f)·Q(f) with Q fixed: its gradient is the all-action policy gradient Σ_f ∇π(f)·A(f)
        # (the baseline V drops out because Σ_f ∇π(f) = 0); its value is minus the policy's expected Q
        loss_objective = -(pi * q.detach().masked_fill(~mask, 0.0)).sum(-1).mean()
        entropy = -(pi * logp).sum(-1)
        return TensorDict({"loss_objective": loss_objective, "loss_critic": loss_critic,
                           "loss_entropy": -self.entropy_coeff * entropy.mean(), "entropy": entropy.detach(),
                           "chosen_q": chosen_q.detach().mean()}, batch_size=[])
