"""TorchRL environments."""

from .exploration_env import EnvConfig, ExplorationEnv, make_env

__all__ = ["EnvConfig", "ExplorationEnv", "make_env"]
