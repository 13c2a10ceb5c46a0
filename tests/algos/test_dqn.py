import torch
from torchrl.envs.utils import ExplorationType, set_exploration_type

from explore_rl.algos.dqn import make_dqn_parts, mark_loop_closures_terminal
from explore_rl.envs import make_env
from explore_rl.models import POLICY_KEYS


def _transitions(n=6, seed=0):
    env = make_env({"max_nodes": 256, "max_edges": 1024})
    env.set_seed(seed)
    return env, env.rollout(n, break_when_any_done=False)


def _q(net, td):
    with set_exploration_type(ExplorationType.DETERMINISTIC):
        return net(*[td[k] for k in POLICY_KEYS])


def _expected(online, target, batch, gamma, double):
    """r + γ (1 - terminated) Q_target(s', a*), a* over the next state's *valid* frontiers only."""
    q_next_t = _q(target, batch["next"]).masked_fill(~batch["next", "action_mask"], float("-inf"))
    if double:
        q_next_o = _q(online, batch["next"]).masked_fill(~batch["next", "action_mask"], float("-inf"))
        best = q_next_t.gather(-1, q_next_o.argmax(-1, keepdim=True)).squeeze(-1)
    else:
        best = q_next_t.max(-1).values
    term = batch["next", "terminated"].squeeze(-1).float()
    best = torch.where(term > 0, torch.zeros_like(best), best)
    y = batch["next", "reward"].squeeze(-1) + gamma * (1 - term) * best
    pred = _q(online, batch).gather(-1, batch["action"].view(-1, 1)).squeeze(-1)
    return torch.nn.functional.mse_loss(pred, y)


def _target_copy(net, loss):
    """An independent copy of the online net carrying the loss's target parameters."""
    import copy

    tgt = copy.deepcopy(net)
    params = loss.target_value_network_params["module", "0", "module"]
    with torch.no_grad():
        for name, p in tgt.named_parameters():
            p.copy_(params.get(tuple(name.split("."))))
    return tgt


def test_dqn_loss_uses_the_next_states_valid_frontiers(cfg):
    env, batch = _transitions()
    for double in (False, True):
        cfg.algo.double_dqn = double
        torch.manual_seed(1)
        net, policy, explore, loss, updater, schedule = make_dqn_parts(cfg, env.action_spec)
        with torch.no_grad():  # make the target differ from the online net
            for p in loss.target_value_network_params.values(True, True):
                if p.is_floating_point() and p.numel() > 1:
                    p.add_(0.1 * torch.randn_like(p))
        tgt = _target_copy(net, loss)
        got = loss(batch.clone())["loss"]
        torch.testing.assert_close(got, _expected(net, tgt, batch, cfg.algo.gamma, double), rtol=1e-5, atol=1e-6)
        # hiding the best next frontier changes the target exactly as the masked formula says
        b2 = batch.clone()
        q_next = _q(tgt, b2["next"]).masked_fill(~b2["next", "action_mask"], float("-inf"))
        many = b2["next", "action_mask"].sum(-1) >= 2
        assert many.any()
        rows = many.nonzero().squeeze(-1)
        b2["next", "action_mask"][rows, q_next[rows].argmax(-1)] = False
        got2 = loss(b2.clone())["loss"]
        torch.testing.assert_close(got2, _expected(net, tgt, b2, cfg.algo.gamma, double), rtol=1e-5, atol=1e-6)
        assert not torch.isclose(got, got2)


def test_terminal_transitions_do_not_bootstrap_and_loop_closure_switch(cfg):
    env, batch = _transitions()
    net, policy, explore, loss, updater, schedule = make_dqn_parts(cfg, env.action_spec)
    b = batch.clone()
    b["next", "terminated"][:] = True
    b["next", "action_mask"][:] = False  # a terminal state may have no frontier: still finite
    out = loss(b)["loss"]
    assert torch.isfinite(out)
    pred = _q(net, b).gather(-1, b["action"].view(-1, 1)).squeeze(-1)
    torch.testing.assert_close(out, torch.nn.functional.mse_loss(pred, b["next", "reward"].squeeze(-1)))
    c = batch.clone()
    c["next", "loop_closure"][:2] = True
    c["next", "terminated"][:] = False
    mark_loop_closures_terminal(c)
    assert c["next", "terminated"][:2].all() and not c["next", "terminated"][2:].any()
    assert torch.equal(c["next", "done"], batch["next", "done"])  # episode ends are not faked


def test_mc_dropout_target_copy_never_drops(cfg):
    env, batch = _transitions()
    cfg.exploration.p_train = 0.5
    net, policy, explore, loss, updater, schedule = make_dqn_parts(cfg, env.action_spec)
    keys = [k for k in loss.target_value_network_params.keys(True, True) if k[-1] == "p_train"]
    assert keys and all(float(loss.target_value_network_params[k]) == 0.0 for k in keys)
    assert float(net.drop.p_train) == 0.5
