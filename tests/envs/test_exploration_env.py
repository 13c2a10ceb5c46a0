import functools

import pytest
import torch
from torchrl.collectors import Collector, MultiSyncCollector
from torchrl.envs import ParallelEnv
from torchrl.envs.utils import check_env_specs

from explore_rl.envs import EnvConfig, ExplorationEnv, make_env
from explore_rl.sim.config import ConfigError

SMALL = {"max_nodes": 512, "max_edges": 2048}


def _random_valid_policy(td):
    """Uniform over the valid frontiers of each state (works for any batch shape)."""
    mask = td["action_mask"].float()
    td["action"] = torch.multinomial(mask.reshape(-1, mask.shape[-1]), 1).reshape(mask.shape[:-1])
    return td


def test_check_env_specs():
    check_env_specs(make_env(SMALL))


def test_observation_is_a_consistent_padded_graph():
    env = make_env(SMALL)
    td = env.reset()
    n, e = int(td["node_mask"].sum()), int(td["edge_mask"].sum())
    assert n > 0 and e > 0
    ei = td["edge_index"][:, td["edge_mask"]]
    assert int(ei.max()) < n
    f = int(td["action_mask"].sum())
    assert f >= 1
    fidx = td["frontier_index"][:f]
    assert torch.all(td["x"][fidx, 4] == 1.0)  # frontier indicator
    assert torch.all(td["x"][n:] == 0)


def test_rollout_rewards_in_range_and_done_flags():
    env = make_env({**SMALL, "explorer": {"reward": {"mode": "predict"}}})
    torch.manual_seed(0)
    td = env.rollout(12, _random_valid_policy, break_when_any_done=True)
    r = td["next", "reward"]
    assert r.shape[-1] == 1 and torch.all(r >= -1.0) and torch.all(r <= 1.0)
    # normalised: the chosen frontier's reward is 1 only when it was the best non-nearest candidate
    lc = td["next", "loop_closure"].squeeze(-1)
    assert torch.all((r.squeeze(-1) <= 0) | lc)
    assert not td["next", "truncated"].any()


def test_truncation_when_the_graph_outgrows_the_padding():
    env = make_env({"max_nodes": 60, "max_edges": 200})
    td = env.rollout(60, _random_valid_policy, break_when_any_done=True)
    last = td[-1]["next"]
    assert bool(last["truncated"]) and not bool(last["terminated"]) and bool(last["done"])


def test_invalid_action_and_bad_config_are_clear_errors():
    env = ExplorationEnv(SMALL)
    env.reset()
    with pytest.raises(ValueError, match="not a valid frontier slot"):
        env.step(env.reset().set("action", torch.tensor(env.num_actions - 1)))
    with pytest.raises(ConfigError, match="env.max_nodes"):
        EnvConfig(max_nodes=0)
    with pytest.raises(ConfigError, match="world.map_size"):
        make_env({"explorer": {"world": {"map_size": -5}}})


def test_seeding_reproduces_episodes():
    a, b = make_env(SMALL), make_env(SMALL)
    a.set_seed(3)
    b.set_seed(3)
    ta, tb = a.reset(), b.reset()
    assert torch.equal(ta["x"], tb["x"])


@pytest.mark.timeout(240)
def test_single_collector():
    collector = Collector(functools.partial(make_env, SMALL), _random_valid_policy, frames_per_batch=8,
                          total_frames=16)
    try:
        batches = [b for b in collector]
    finally:
        collector.shutdown()
    assert len(batches) == 2 and batches[0].numel() == 8
    assert torch.all(batches[0]["action_mask"].gather(-1, batches[0]["action"].unsqueeze(-1)))


@pytest.mark.timeout(400)
def test_multisync_collector_two_workers():
    collector = MultiSyncCollector([functools.partial(make_env, SMALL)] * 2, _random_valid_policy,
                                   frames_per_batch=8, total_frames=16)
    collector.set_seed(11)
    try:
        batches = [b for b in collector]
    finally:
        collector.shutdown()
    assert sum(b.numel() for b in batches) == 16
    b = batches[0].reshape(-1)
    assert torch.all(b["action_mask"].gather(-1, b["action"].unsqueeze(-1)))


@pytest.mark.timeout(400)
def test_parallel_env_two_workers():
    env = ParallelEnv(2, functools.partial(make_env, SMALL))
    try:
        env.set_seed(5)
        td = env.rollout(3, _random_valid_policy)
    finally:
        env.close()
    assert td.batch_size == torch.Size([2, 3])
    assert not torch.equal(td[0, 0]["x"], td[1, 0]["x"])  # workers explore different worlds


def test_a_degenerate_slam_truncates_the_env_episode_instead_of_crashing(monkeypatch):
    from explore_rl.envs import make_env
    from explore_rl.sim import slam as slam_mod

    env = make_env({"max_nodes": 256, "max_edges": 1024, "explorer": {"reward": {"mode": "none"}}})
    env.set_seed(0)
    td = env.reset()
    td["action"] = torch.tensor(0)

    def fail(self):
        raise slam_mod.SlamFailure("SLAM could not be solved even in batch: test")

    monkeypatch.setattr(slam_mod.Slam, "update", fail)
    with pytest.warns(RuntimeWarning, match="episode truncated"):
        out = env.step(td)["next"]
    assert bool(out["truncated"]) and bool(out["done"]) and not bool(out["terminated"])
    assert float(out["reward"]) == 0.0 and torch.equal(out["x"], td["x"])
