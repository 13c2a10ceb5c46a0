"""Dataclass schemas of the training config, registered in Hydra's ConfigStore so that the YAML in
``conf/`` and the code cannot drift (a key the schema lacks, or a wrong type, is an error)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from hydra.core.config_store import ConfigStore


@dataclass
class EnvSchema:
    explorer: dict[str, Any] = field(default_factory=lambda: {"world": {"map_size": 40}, "reward": {"mode": "predict"}})
    max_nodes: int = 1024
    max_edges: int = 4096


@dataclass
class ModelSchema:
    backbone: str = "gcn"  # gcn | ggnn | gunet
    hidden: int = 64
    layers: int = 2
    edge_weight: str = "raw"  # raw | inverse
    normalise_features: bool = False
    aggr: str = "add"  # GG-NN message aggregation: add (reference) | mean
    encode_inputs: bool = False  # GG-NN: Linear + ReLU embedding of the features instead of zero-padding
    value_hidden: int = 64


@dataclass
class AlgoSchema:
    name: str = "dqn"  # dqn | a2c | ppo | supervised
    gamma: float = 0.99
    # DQN
    double_dqn: bool = True
    target_update: str = "hard"  # hard | soft
    target_update_interval: int = 2000  # decisions (hard)
    tau: float = 0.005  # soft
    terminal_on_loop_closure: bool = True  # SPEC §7.1: the reference's terminal = done or loop closure
    batch_size: int = 64
    updates_per_batch: int = 1
    init_random_frames: int = 500
    # A2C
    value_estimator: str = "nstep"  # nstep (reference, GAE with λ = 1) | gae
    gae_lambda: float = 0.95
    entropy_coeff: float = 0.01
    entropy_coeff_end: float | None = None  # set: anneal entropy_coeff linearly to this value
    entropy_anneal_frames: int = 20000  # decisions
    critic_coeff: float = 0.25
    normalise_advantage: bool = False  # standardise advantages over each batch (A2C) / minibatch (PPO)
    critic: str = "state"  # state: graph-level V(G) (reference code) | frontier: Q(G, f), see frontier_critic.py
    critic_bootstrap: str = "expected"  # frontier critic: V(G') = Σ π Q (expected) | max_f Q (the paper)
    update_epochs: int = 1  # passes over each collected batch (PPO, frontier critic; plain A2C: 1)
    minibatch_size: int = 0  # decisions per gradient step; 0 = the whole batch
    # PPO (same actor, critic and advantages as A2C)
    clip_epsilon: float = 0.2
    # supervised (EM labels)
    label_planner: str = "em"
    epochs: int = 20


@dataclass
class ExplorationSchema:
    kind: str = "mc_dropout"  # mc_dropout | egreedy
    p_init: float = 0.9
    p_end: float = 0.0
    annealing_steps: int = 20000
    hold_steps: int = 500
    p_train: float = 0.0


@dataclass
class CollectorSchema:
    frames_per_batch: int = 8
    total_frames: int = 20000
    workers: int = 1  # > 1: MultiSyncCollector over worker processes


@dataclass
class BufferSchema:
    size: int = 10000
    save_with_checkpoint: bool = False


@dataclass
class OptimSchema:
    lr: float = 1e-4
    grad_clip_value: float = 0.5  # the reference clamps each gradient element
    max_grad_norm: float = 10.0


@dataclass
class LoggerSchema:
    log_interval: int = 100  # decisions
    avg_window: int = 1000  # decisions in the average-reward window (reference: 1000)
    progress: bool = True


@dataclass
class CheckpointSchema:
    interval: int = 2000  # decisions
    resume: bool = False


@dataclass
class EvalSchema:
    interval: int = 5000  # decisions; 0 = off
    seeds: list[int] = field(default_factory=lambda: [1000, 1001, 1002])


@dataclass
class TrainConfig:
    seed: int = 0
    run_dir: str = "runs/${algo.name}_${model.backbone}"
    env: EnvSchema = field(default_factory=EnvSchema)
    model: ModelSchema = field(default_factory=ModelSchema)
    algo: AlgoSchema = field(default_factory=AlgoSchema)
    exploration: ExplorationSchema = field(default_factory=ExplorationSchema)
    collector: CollectorSchema = field(default_factory=CollectorSchema)
    buffer: BufferSchema = field(default_factory=BufferSchema)
    optim: OptimSchema = field(default_factory=OptimSchema)
    logger: LoggerSchema = field(default_factory=LoggerSchema)
    checkpoint: CheckpointSchema = field(default_factory=CheckpointSchema)
    eval: EvalSchema = field(default_factory=EvalSchema)


def register_configs() -> None:
    """Register the schemas (``train_schema`` and one ``<group>_schema`` per group)."""
    cs = ConfigStore.instance()
    cs.store(name="train_schema", node=TrainConfig)
    for group, node in (("env", EnvSchema), ("model", ModelSchema), ("algo", AlgoSchema),
                        ("exploration", ExplorationSchema), ("collector", CollectorSchema),
                        ("buffer", BufferSchema), ("optim", OptimSchema), ("logger", LoggerSchema),
                        ("checkpoint", CheckpointSchema), ("eval", EvalSchema)):
        cs.store(group=group, name=f"{group}_schema", node=node)
