"""Policy and value networks over padded exploration graphs: a GNN backbone, MC-dropout, and a
per-frontier head (Q-values or logits) or a graph-level value head."""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch
from torch import nn

from .backbones import BACKBONES, make_backbone
from .flatten import FlatGraph, flatten_padded
from .mc_dropout import MCDropout

GRAPH_KEYS = ("x", "node_mask", "edge_index", "edge_weight", "edge_mask")
POLICY_KEYS = (*GRAPH_KEYS, "frontier_index")
EDGE_WEIGHTS = ("raw", "inverse")
AGGREGATIONS = ("add", "mean")


@dataclass
class ModelConfig:
    """GNN shape and input normalisation (SPEC §9.12 improvements behind flags)."""

    backbone: str = "gcn"
    hidden: int = 64
    layers: int = 2
    in_features: int = 5
    edge_weight: str = "raw"  # raw distances (reference) or 1 / (1 + d)
    normalise_features: bool = False  # log1p(uncertainty), distance / 10, angle / 2π
    aggr: str = "add"  # GG-NN messages: summed (reference) or averaged over the neighbours
    encode_inputs: bool = False  # GG-NN: embed the features (Linear + ReLU) instead of zero-padding them

    def __post_init__(self):
        if self.backbone not in BACKBONES:
            raise ValueError(f"model.backbone must be one of {BACKBONES} (got {self.backbone!r})")
        if self.aggr not in AGGREGATIONS:
            raise ValueError(f"model.aggr must be one of {AGGREGATIONS} (got {self.aggr!r})")
        if self.edge_weight not in EDGE_WEIGHTS:
            raise ValueError(f"model.edge_weight must be one of {EDGE_WEIGHTS} (got {self.edge_weight!r})")
        for name in ("hidden", "layers"):
            v = getattr(self, name)
            if not isinstance(v, int) or v < 1:
                raise ValueError(f"model.{name} must be an integer >= 1 (got {v!r})")


class GraphEncoder(nn.Module):
    """Input normalisation + backbone: padded tensors → node embeddings on the flat graph."""

    def __init__(self, cfg: ModelConfig):
        super().__init__()
        self.cfg = cfg
        self.backbone = make_backbone(cfg.backbone, cfg.in_features, cfg.hidden, cfg.layers, cfg.aggr,
                                      cfg.encode_inputs)

    def forward(self, x, node_mask, edge_index, edge_weight, edge_mask) -> tuple[torch.Tensor, FlatGraph]:
        g = flatten_padded(x, node_mask, edge_index, edge_weight, edge_mask)
        feats, w = g.x, g.edge_weight
        if self.cfg.normalise_features:
            feats = torch.stack([torch.log1p(feats[:, 0].clamp_min(0)), feats[:, 1] / 10.0,
                                 feats[:, 2] / (2 * math.pi), feats[:, 3], feats[:, 4]], -1)
        if self.cfg.edge_weight == "inverse":
            w = 1.0 / (1.0 + w)
        return self.backbone(feats, g.edge_index, w, g.batch), g


class FrontierNet(nn.Module):
    """Scores of the frontier slots ``[*, A]`` (Q-values for DQN, logits for A2C/PPO/supervised)."""

    def __init__(self, cfg: ModelConfig, dropout: MCDropout | None = None):
        super().__init__()
        self.encoder = GraphEncoder(cfg)
        self.drop = dropout if dropout is not None else MCDropout(0.0, 0.0, 1, 0, 0.0)
        self.head = nn.Linear(cfg.hidden, 1)

    def forward(self, x, node_mask, edge_index, edge_weight, edge_mask, frontier_index) -> torch.Tensor:
        h, g = self.encoder(x, node_mask, edge_index, edge_weight, edge_mask)
        node_scores = g.to_padded(self.head(self.drop(h))).squeeze(-1)  # (*lead, M)
        return node_scores.gather(-1, frontier_index.long())


class ValueNet(nn.Module):
    """Graph-level value V(G): mean over the real nodes' embeddings, then an MLP."""

    def __init__(self, cfg: ModelConfig, value_hidden: int = 64):
        super().__init__()
        self.encoder = GraphEncoder(cfg)
        self.head = nn.Sequential(nn.Linear(cfg.hidden, value_hidden), nn.ReLU(), nn.Linear(value_hidden, 1))

    def forward(self, x, node_mask, edge_index, edge_weight, edge_mask) -> torch.Tensor:
        h, g = self.encoder(x, node_mask, edge_index, edge_weight, edge_mask)
        sums = h.new_zeros(g.num_graphs, h.shape[-1]).index_add_(0, g.batch, h)
        counts = torch.bincount(g.batch, minlength=g.num_graphs).clamp_min(1).unsqueeze(-1)
        return self.head(sums / counts).view(*g.lead, 1)
