"""GNN models over padded exploration graphs."""

import warnings

# torch-geometric 2.8 still scripts a few helpers at import; torch 2.15 warns about it on every run
warnings.filterwarnings("ignore", message=r"`torch.jit.script` is deprecated", category=FutureWarning)
# GraphUNet's augment_adj goes through a sparse CSR product; torch warns once per process that CSR is beta
warnings.filterwarnings("ignore", message=r"Sparse (invariant checks are implicitly disabled|CSR tensor support)")

from .mc_dropout import MCDropout  # noqa: E402
from .networks import GRAPH_KEYS, POLICY_KEYS, FrontierNet, ModelConfig, ValueNet  # noqa: E402

__all__ = ["GRAPH_KEYS", "POLICY_KEYS", "FrontierNet", "MCDropout", "ModelConfig", "ValueNet"]
