"""GNN models over padded exploration graphs."""

from .mc_dropout import MCDropout
from .networks import GRAPH_KEYS, POLICY_KEYS, FrontierNet, ModelConfig, ValueNet

__all__ = ["GRAPH_KEYS", "POLICY_KEYS", "FrontierNet", "MCDropout", "ModelConfig", "ValueNet"]
