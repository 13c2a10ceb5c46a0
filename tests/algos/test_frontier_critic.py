import pytest
import torch
from torch import nn

from explore_rl.algos.a2c import make_a2c_parts
from explore_rl.algos.frontier_critic import FrontierCriticLoss, masked_policy, state_value
from explore_rl.envs import make_env


class Table(nn.Module):
    """A 'network' that returns fixed frontier scores per graph (picked by the first node feature)."""

    def __init__(self, scores):
        super().__init__()
        self.scores = nn.Parameter(torch.as_tensor(scores, dtype=torch.float32))

    def forward(self, x, node_mask, edge_index, edge_weight, edge_mask, frontier_index):
        return self.scores[x[..., 0, 0].long()]


def _batch():
    """Two transitions over 3 slots; graph id in x[...,0,0]: s0 → s1 (not terminal), s1 → s2 (terminal)."""
    def obs(ids, masks):
        n = len(ids)
        x = torch.zeros(n, 4, 5)
        x[:, 0, 0] = torch.tensor(ids, dtype=torch.float32)
        return {"x": x, "node_mask": torch.ones(n, 4, dtype=torch.bool),
                "edge_index": torch.zeros(n, 2, 2, dtype=torch.long), "edge_weight": torch.ones(n, 2),
                "edge_mask": torch.zeros(n, 2, dtype=torch.bool), "frontier_index": torch.tensor([[1, 2, 3]] * n),
                "action_mask": torch.tensor(masks)}
    from tensordict import TensorDict

    td = TensorDict(obs([0, 1], [[True, True, False], [True, True, True]]), batch_size=[2])
    td["action"] = torch.tensor([1, 2])
    td["next"] = TensorDict({**obs([1, 2], [[True, True, True], [False, False, False]]),
                             "reward": torch.tensor([[0.5], [-1.0]]),
                             "terminated": torch.tensor([[False], [True]])}, batch_size=[2])
    return td


ACTOR = [[0.0, 1.0, 5.0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0]]  # slot 2 of s0 is invalid despite its logit
CRITIC = [[1.0, 2.0, 9.0], [4.0, 0.0, 6.0], [0.0, 0.0, 0.0]]


@pytest.mark.parametrize("bootstrap", ["expected", "max"])
def test_critic_target_bootstraps_from_the_next_states_valid_frontiers(bootstrap):
    loss = FrontierCriticLoss(Table(ACTOR), Table(CRITIC), gamma=0.9, entropy_coeff=0.0, critic_coeff=1.0,
                              bootstrap=bootstrap)
    out = loss(_batch())
    pi1 = torch.softmax(torch.tensor([1.0, 0.0, 0.0]), -1)
    v1 = float((pi1 * torch.tensor([4.0, 0.0, 6.0])).sum()) if bootstrap == "expected" else 6.0
    targets = torch.tensor([0.5 + 0.9 * v1, -1.0])  # the terminal transition does not bootstrap
    chosen = torch.tensor([2.0, 6.0])  # Q(s0, 1), Q(s1, 2)
    torch.testing.assert_close(out["loss_critic"], torch.mean((chosen - targets) ** 2))
    torch.testing.assert_close(out["chosen_q"], chosen.mean())


def test_actor_gradient_reaches_every_valid_frontier_and_no_invalid_one():
    actor = Table(ACTOR)
    loss = FrontierCriticLoss(actor, Table(CRITIC), gamma=0.9, entropy_coeff=0.0, critic_coeff=1.0)
    loss(_batch())["loss_objective"].backward()
    g = actor.scores.grad
    assert (g[0, :2] != 0).all() and g[0, 2] == 0  # s0: both valid slots move, although only slot 1 was taken
    assert (g[1] != 0).all()
    # descent raises the logit of the frontier with the higher value: Q(s0) = (1, 2) → slot 1 up, slot 0 down
    assert g[0, 1] < 0 < g[0, 0]


def test_masked_policy_and_values_ignore_invalid_slots():
    mask = torch.tensor([[True, False, True], [False, False, False]])
    pi, logp = masked_policy(torch.tensor([[0.0, 50.0, 0.0], [1.0, 2.0, 3.0]]), mask)
    torch.testing.assert_close(pi[0], torch.tensor([0.5, 0.0, 0.5]))
    assert torch.isfinite(logp).all() and (pi[1] == 0).all()
    q = torch.tensor([[1.0, 100.0, 3.0], [0.0, 0.0, 0.0]])
    assert float(state_value(q, pi, mask, "expected")[0]) == pytest.approx(2.0)
    assert float(state_value(q, pi, mask, "max")[0]) == 3.0


def test_frontier_critic_parts_learn_from_a_real_rollout(cfg):
    cfg.algo.name, cfg.algo.critic, cfg.algo.gamma = "a2c", "frontier", 0.0  # γ = 0: a plain regression
    env = make_env({"max_nodes": 256, "max_edges": 1024})
    env.set_seed(1)
    torch.manual_seed(0)
    net, actor, critic, advantage, loss = make_a2c_parts(cfg, env.action_spec)
    assert advantage is None
    with torch.no_grad():
        data = env.rollout(6, actor, break_when_any_done=False)
    for term, params in (("loss_critic", critic.parameters()), ("loss_objective", net.parameters())):
        optim = torch.optim.Adam(params, lr=3e-3)
        first = loss(data)[term].item()
        for _ in range(150):
            optim.zero_grad()
            loss(data)[term].backward()
            optim.step()
        # the critic fits its TD targets; then the actor raises its expected Q under that critic
        assert loss(data)[term].item() < first - 0.2 * abs(first)
    assert {n for n, _ in loss.named_parameters()} >= {f"actor_net.{n}" for n, _ in net.named_parameters()}


def test_bad_critic_settings_are_clear_errors(cfg):
    env = make_env({"max_nodes": 256, "max_edges": 1024})
    cfg.algo.name, cfg.algo.critic = "a2c", "nope"
    with pytest.raises(ValueError, match="algo.critic"):
        make_a2c_parts(cfg, env.action_spec)
    cfg.algo.critic, cfg.algo.update_epochs = "state", 3
    with pytest.raises(ValueError, match="update_epochs"):
        make_a2c_parts(cfg, env.action_spec)
    cfg.algo.name, cfg.algo.critic = "ppo", "frontier"
    with pytest.raises(ValueError, match="goes with algo=a2c"):
        make_a2c_parts(cfg, env.action_spec)
