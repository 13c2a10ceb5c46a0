"""Saving and loading a trained frontier-scoring network as a self-describing file, and turning it into
a planner for the evaluation protocol."""

from __future__ import annotations

import os
from pathlib import Path

import torch
from torchrl.envs.utils import ExplorationType, set_exploration_type

from explore_rl.envs import padded_graph
from explore_rl.models import POLICY_KEYS, FrontierNet, ModelConfig
from explore_rl.planners import PolicyPlanner
from explore_rl.sim.graph import ExplorationGraph

FORMAT = "explore-rl-policy/1"


def save_policy(path: str | os.PathLike, net: FrontierNet, model_cfg: ModelConfig, meta: dict) -> Path:
    """Write {format, model config, weights, meta} atomically (temp file, then rename)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    torch.save({"format": FORMAT, "model": vars(model_cfg), "state_dict": net.state_dict(), "meta": meta}, tmp)
    os.replace(tmp, path)
    return path


def load_policy(path: str | os.PathLike) -> tuple[FrontierNet, dict]:
    """The network (eval mode, CPU) and the saved meta data."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"checkpoint {str(path)!r} does not exist")
    blob = torch.load(path, map_location="cpu", weights_only=False)
    if not isinstance(blob, dict) or blob.get("format") != FORMAT:
        raise ValueError(f"{path} is not an explore-rl policy file (expected format {FORMAT})")
    net = FrontierNet(ModelConfig(**blob["model"]))
    net.load_state_dict(blob["state_dict"])
    net.eval()
    return net, blob["meta"]


def graph_scorer(net: FrontierNet):
    """A function graph → frontier scores, greedy (no dropout), sized to each graph."""

    @torch.no_grad()
    def score(graph: ExplorationGraph):
        n_front = len(graph.frontier_nodes)
        td, _ = padded_graph(graph, graph.num_nodes, graph.edge_index.shape[1], max(n_front, 1))
        with set_exploration_type(ExplorationType.DETERMINISTIC):
            out = net(*[td[k] for k in POLICY_KEYS])
        return out[:n_front].numpy()

    return score


def policy_planner(checkpoint: str | os.PathLike, name: str = "policy", sample: bool = False) -> PolicyPlanner:
    """A planner that acts by argmax of the saved network's frontier scores (``sample``: draws from their
    softmax, for actor-critic policies)."""
    torch.set_num_threads(1)
    net, meta = load_policy(checkpoint)
    if sample and meta.get("algo") not in ("a2c", "ppo"):
        raise ValueError(f"sampling needs an actor-critic policy (logits); {checkpoint} is {meta.get('algo')!r}")
    return PolicyPlanner(graph_scorer(net), name=name, sample=sample)
