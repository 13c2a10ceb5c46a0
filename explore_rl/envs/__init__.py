"""TorchRL environments."""

from .exploration_env import EnvConfig, ExplorationEnv, make_env, padded_graph

__all__ = ["EnvConfig", "ExplorationEnv", "make_env", "padded_graph"]
