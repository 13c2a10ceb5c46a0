import pytest
import torch
from torchrl.envs.utils import ExplorationType, set_exploration_type

from explore_rl.envs import make_env
from explore_rl.models import GRAPH_KEYS, POLICY_KEYS, FrontierNet, MCDropout, ModelConfig, ValueNet


@pytest.fixture(scope="module")
def batch():
    env = make_env({"max_nodes": 256, "max_edges": 1024})
    env.set_seed(0)
    return env.rollout(4)


def test_mc_dropout_schedule_values():
    d = MCDropout(p_init=0.9, p_end=0.1, annealing_steps=100, hold_steps=10)
    assert float(d.p) == pytest.approx(0.9)
    d.step(10)
    assert float(d.p) == pytest.approx(0.9)  # still holding
    d.step(50)
    assert float(d.p) == pytest.approx(0.9 - 0.8 * 50 / 100)
    d.step(1000)
    assert float(d.p) == pytest.approx(0.1)


def test_mc_dropout_active_only_while_acting():
    d = MCDropout(p_init=0.5, p_train=0.25)
    h = torch.ones(2000, 8)
    with set_exploration_type(ExplorationType.DETERMINISTIC):
        assert torch.equal(d(h), h)
    assert torch.equal(d(h), h)  # no exploration type: evaluation
    with set_exploration_type(ExplorationType.RANDOM):
        out = d(h)
        assert 0.45 < float((out == 0).float().mean()) < 0.55 and float(out.max()) == pytest.approx(2.0)
    with set_exploration_type(ExplorationType.MEAN):
        assert 0.2 < float((d(h) == 0).float().mean()) < 0.3


@pytest.mark.parametrize("backbone, extra", [("gcn", {}), ("ggnn", {}), ("gunet", {}),
                                             ("ggnn", {"encode_inputs": True, "aggr": "mean"})])
def test_networks_batch_equals_single_and_ignore_padding(batch, backbone, extra):
    torch.manual_seed(0)
    cfg = ModelConfig(backbone=backbone, hidden=16, layers=2, **extra)
    f, v = FrontierNet(cfg), ValueNet(cfg)
    q = f(*[batch[k] for k in POLICY_KEYS])
    assert q.shape == batch["action_mask"].shape
    val = v(*[batch[k] for k in GRAPH_KEYS])
    assert val.shape == (4, 1)
    one = batch[1]
    torch.testing.assert_close(f(*[one[k] for k in POLICY_KEYS]), q[1], atol=1e-5, rtol=1e-4)
    # garbage in the padding must not change anything
    noisy = one.clone()
    n = int(noisy["node_mask"].sum())
    noisy["x"][n:] = 123.0
    torch.testing.assert_close(f(*[noisy[k] for k in POLICY_KEYS]), q[1], atol=1e-5, rtol=1e-4)


def test_bad_model_config():
    with pytest.raises(ValueError, match="model.backbone"):
        ModelConfig(backbone="gat")
    with pytest.raises(ValueError, match="model.hidden"):
        ModelConfig(hidden=0)
    with pytest.raises(ValueError, match="model.aggr"):
        ModelConfig(aggr="max")


def _doubled_edges(one):
    """The same graph with every edge listed twice (twice the neighbours' messages under a sum)."""
    out = one.clone()
    e = int(one["edge_mask"].sum())
    assert 2 * e <= one["edge_mask"].numel()
    out["edge_index"][..., e:2 * e] = one["edge_index"][..., :e]
    out["edge_weight"][e:2 * e] = one["edge_weight"][:e]
    out["edge_mask"][e:2 * e] = True
    return out


def test_ggnn_mean_aggregation_is_independent_of_message_multiplicity(batch):
    one = batch[2]
    doubled = _doubled_edges(one)
    for aggr, same in (("mean", True), ("add", False)):
        torch.manual_seed(0)
        f = FrontierNet(ModelConfig(backbone="ggnn", hidden=16, layers=2, aggr=aggr))
        a, b = (f(*[g[k] for k in POLICY_KEYS]) for g in (one, doubled))
        assert torch.allclose(a, b, atol=1e-5) == same
