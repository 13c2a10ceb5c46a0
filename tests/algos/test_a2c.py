import torch
from torchrl.modules import MaskedCategorical

from explore_rl.algos.a2c import entropy_coeff_at, make_a2c_parts, normalised_advantage, updates_of
from explore_rl.envs import make_env
from explore_rl.models import POLICY_KEYS


def test_nstep_returns_and_advantages_match_a_hand_computation(cfg):
    env = make_env({"max_nodes": 256, "max_edges": 1024, "explorer": {"reward": {"mode": "predict"}}})
    env.set_seed(4)
    torch.manual_seed(0)
    net, actor, critic, advantage, loss = make_a2c_parts(cfg, env.action_spec)
    data = env.rollout(6, actor, break_when_any_done=False)
    data["next", "terminated"][3] = True  # an episode end inside the batch
    data["next", "done"][3] = True
    with torch.no_grad():
        advantage(data)
        v = critic(data.clone())["state_value"].squeeze(-1)
        v_next = critic(data["next"].clone())["state_value"].squeeze(-1)
    r = data["next", "reward"].squeeze(-1)
    term = data["next", "terminated"].squeeze(-1).float()
    done = data["next", "done"].squeeze(-1)
    g = cfg.algo.gamma
    returns = torch.zeros(6)
    nxt = v_next[-1]
    for i in range(5, -1, -1):
        if i == 5 or done[i]:
            nxt = v_next[i]
        returns[i] = r[i] + g * (1 - term[i]) * nxt
        nxt = returns[i]
    torch.testing.assert_close(data["value_target"].squeeze(-1), returns, rtol=1e-5, atol=1e-5)
    torch.testing.assert_close(data["advantage"].squeeze(-1), returns - v, rtol=1e-5, atol=1e-5)


def test_entropy_bonus_has_a_gradient(cfg):
    env = make_env({"max_nodes": 256, "max_edges": 1024})
    net, actor, critic, advantage, loss = make_a2c_parts(cfg, env.action_spec)
    data = env.rollout(4, actor)
    with torch.no_grad():
        advantage(data)
    out = loss(data)
    net.zero_grad()
    out["loss_entropy"].backward()
    assert any(p.grad is not None and p.grad.abs().sum() > 0 for p in net.parameters())


def _rollout(env, actor, steps):
    with torch.no_grad():  # as in the collector: the stored log-probabilities carry no graph
        return env.rollout(steps, actor, break_when_any_done=False)


def test_ppo_passes_cover_every_decision_once_per_epoch(cfg):
    cfg.algo.name, cfg.algo.update_epochs, cfg.algo.minibatch_size = "ppo", 3, 4
    env = make_env({"max_nodes": 256, "max_edges": 1024})
    env.set_seed(2)
    net, actor, critic, advantage, loss = make_a2c_parts(cfg, env.action_spec)
    data = _rollout(env, actor, 10)
    data["step_id"] = torch.arange(10)
    batches = list(updates_of(data, advantage, cfg.algo))
    assert [b.numel() for b in batches] == [4, 4, 2] * 3
    for epoch in range(3):
        seen = torch.cat([b["step_id"] for b in batches[3 * epoch:3 * epoch + 3]])
        assert sorted(seen.tolist()) == list(range(10))
    assert "advantage" in batches[0].keys() and "value_target" in batches[0].keys()


def test_ppo_updates_raise_the_probability_of_advantaged_actions_and_keep_the_mask(cfg):
    cfg.algo.name, cfg.algo.normalise_advantage, cfg.algo.entropy_coeff = "ppo", False, 0.0
    env = make_env({"max_nodes": 256, "max_edges": 1024})
    env.set_seed(3)
    torch.manual_seed(0)
    net, actor, critic, advantage, loss = make_a2c_parts(cfg, env.action_spec)
    data = _rollout(env, actor, 8)
    data["advantage"] = torch.ones(8, 1)
    data["value_target"] = torch.zeros(8, 1)
    optim = torch.optim.Adam(loss.parameters(), lr=1e-2)
    for _ in range(30):
        out = loss(data)
        optim.zero_grad()
        (out["loss_objective"] + out["loss_critic"]).backward()
        optim.step()
    with torch.no_grad():
        after = actor(data.clone().exclude("action", "action_log_prob"))
        logits = net(*[data[k] for k in POLICY_KEYS])
    dist = MaskedCategorical(logits=logits, mask=data["action_mask"])
    gain = dist.log_prob(data["action"]) - data["action_log_prob"]
    assert (gain > 0).all() and out["clip_fraction"] > 0  # pushed up, and the clip engaged
    assert data["action_mask"][torch.arange(8), after["action"]].all()
    assert (dist.probs[~data["action_mask"]] == 0).all()


def test_a2c_advantages_can_be_standardised():
    from tensordict import TensorDict

    td = TensorDict({"advantage": torch.tensor([[1.0], [2.0], [6.0]])}, batch_size=[3])
    normalised_advantage(td)
    torch.testing.assert_close(td["advantage"].mean(), torch.tensor(0.0), atol=1e-6, rtol=0)
    torch.testing.assert_close(td["advantage"].std(), torch.tensor(1.0))


def test_entropy_bonus_anneals_linearly_and_holds(cfg):
    cfg.algo.entropy_coeff = 0.2
    assert entropy_coeff_at(5000, cfg.algo) == 0.2  # no end set: constant
    cfg.algo.entropy_coeff_end, cfg.algo.entropy_anneal_frames = 0.0, 1000
    assert [round(entropy_coeff_at(f, cfg.algo), 6) for f in (0, 500, 1000, 4000)] == [0.2, 0.1, 0.0, 0.0]
