"""GNN backbones from torch-geometric: GCN (improved self-loops), gated graph network, Graph U-Net."""

from __future__ import annotations

import torch
from torch import nn
from torch_geometric.nn import GatedGraphConv, GCNConv, GraphUNet

BACKBONES = ("gcn", "ggnn", "gunet")


class GCNBackbone(nn.Module):
    """``layers`` × GCNConv(improved=True) + ReLU (the reference: 2 layers, width 1000)."""

    def __init__(self, in_features: int, hidden: int, layers: int = 2):
        super().__init__()
        dims = [in_features] + [hidden] * layers
        self.convs = nn.ModuleList(GCNConv(a, b, improved=True) for a, b in zip(dims[:-1], dims[1:], strict=True))

    def forward(self, x, edge_index, edge_weight, batch):
        for conv in self.convs:
            x = torch.relu(conv(x, edge_index, edge_weight))
        return x


class GGNNBackbone(nn.Module):
    """GatedGraphConv(hidden, steps) + ReLU; edge weights multiply the messages, which are summed (the
    reference: 3 steps, sum) or averaged over the neighbours (``aggr="mean"``: degree-independent scale)."""

    def __init__(self, in_features: int, hidden: int, layers: int = 3, aggr: str = "add", encode: bool = False):
        super().__init__()
        if hidden < in_features:
            raise ValueError(f"model.hidden must be >= {in_features} for GG-NN (got {hidden})")
        # the reference zero-pads the 5 features to the width; ``encode`` embeds them (Linear + ReLU) instead
        self.encode = nn.Sequential(nn.Linear(in_features, hidden), nn.ReLU()) if encode else None
        self.conv = GatedGraphConv(hidden, num_layers=layers, aggr=aggr)

    def forward(self, x, edge_index, edge_weight, batch):
        if self.encode is not None:
            x = self.encode(x)
        return torch.relu(self.conv(x, edge_index, edge_weight))


class GUNetBackbone(nn.Module):
    """GraphUNet(depth, pool ratio 0.5, sum residuals) + ReLU (the reference: depth 3)."""

    def __init__(self, in_features: int, hidden: int, layers: int = 3, pool_ratio: float = 0.5):
        super().__init__()
        self.net = GraphUNet(in_features, hidden, hidden, depth=layers, pool_ratios=pool_ratio, sum_res=True)

    def forward(self, x, edge_index, edge_weight, batch):
        return torch.relu(self.net(x, edge_index, batch, edge_weight))


def make_backbone(kind: str, in_features: int, hidden: int, layers: int, aggr: str = "add",
                  encode: bool = False) -> nn.Module:
    """Build a backbone by name (``aggr`` and ``encode`` apply to GG-NN)."""
    if kind == "gcn":
        return GCNBackbone(in_features, hidden, layers)
    if kind == "ggnn":
        return GGNNBackbone(in_features, hidden, layers, aggr, encode)
    if kind == "gunet":
        return GUNetBackbone(in_features, hidden, layers)
    raise ValueError(f"model.backbone must be one of {BACKBONES} (got {kind!r})")
