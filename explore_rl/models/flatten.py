"""Padded graph tensors (the env's observation) → one disjoint PyG graph, and back."""

from __future__ import annotations

from dataclasses import dataclass

import torch


@dataclass
class FlatGraph:
    """A batch of padded graphs as one disjoint graph: node features of the real nodes, their edges
    (compact ids), edge weights, the graph id of each node, and what is needed to scatter back."""

    x: torch.Tensor
    edge_index: torch.Tensor
    edge_weight: torch.Tensor
    batch: torch.Tensor
    node_ids: torch.Tensor  # flat padded id of each real node
    lead: torch.Size  # leading batch dims of the padded input
    num_graphs: int
    max_nodes: int

    def to_padded(self, h: torch.Tensor) -> torch.Tensor:
        """(n_real, C) node values → (*lead, max_nodes, C), zeros at padding."""
        out = h.new_zeros(self.num_graphs * self.max_nodes, h.shape[-1])
        out[self.node_ids] = h
        return out.view(*self.lead, self.max_nodes, h.shape[-1])


def flatten_padded(x: torch.Tensor, node_mask: torch.Tensor, edge_index: torch.Tensor, edge_weight: torch.Tensor,
                   edge_mask: torch.Tensor) -> FlatGraph:
    """Accepts any leading batch dims ([] when acting, [B] in a loss, [B, T] for advantages)."""
    lead = x.shape[:-2]
    m, f = x.shape[-2], x.shape[-1]
    e = edge_index.shape[-1]
    xb = x.reshape(-1, m, f)
    b = xb.shape[0]
    nm = node_mask.reshape(-1)
    em = edge_mask.reshape(-1)
    compact = torch.cumsum(nm.long(), 0) - 1  # padded flat id -> compact id
    offsets = (torch.arange(b, device=x.device) * m).view(b, 1, 1)
    ei = (edge_index.reshape(b, 2, e).long() + offsets).permute(1, 0, 2).reshape(2, -1)[:, em]
    node_ids = nm.nonzero().squeeze(-1)
    batch = torch.arange(b, device=x.device).repeat_interleave(m)[nm]
    return FlatGraph(xb.reshape(-1, f)[nm], compact[ei], edge_weight.reshape(-1)[em], batch, node_ids, lead, b, m)
