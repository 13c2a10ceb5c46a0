import torch

from explore_rl.algos.a2c import make_a2c_parts
from explore_rl.envs import make_env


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
