"""``python -m explore_rl.train experiment=dqn_gcn``: train a GNN policy (Hydra; multiruns with -m)."""

from __future__ import annotations

import time
from pathlib import Path

import hydra
from omegaconf import DictConfig, OmegaConf

from explore_rl.algos.config import register_configs
from explore_rl.sim.config import ConfigError

from . import CONF_DIR, run_job

register_configs()
ALGOS = ("dqn", "a2c", "ppo", "supervised")


def train(cfg: DictConfig, run_dir: Path) -> Path:
    """Dispatch on ``algo.name``; returns the saved policy file."""
    if cfg.algo.name not in ALGOS:
        raise ConfigError(f"algo.name must be one of {ALGOS} (got {cfg.algo.name!r})")
    if cfg.collector.total_frames < 1 or cfg.collector.frames_per_batch < 1:
        raise ConfigError("collector.total_frames and collector.frames_per_batch must be >= 1")
    run_dir.mkdir(parents=True, exist_ok=True)
    (run_dir / "config.yaml").write_text(OmegaConf.to_yaml(cfg, resolve=True))
    commit = git_commit()  # the code this process runs, whatever the tree holds when it ends
    (run_dir / "commit.txt").write_text(commit + "\n")  # also for a policy exported from a checkpoint
    t0 = time.perf_counter()
    if cfg.algo.name == "dqn":
        from explore_rl.algos.dqn import train_dqn as run
    elif cfg.algo.name in ("a2c", "ppo"):
        from explore_rl.algos.a2c import train_a2c as run
    else:
        from explore_rl.algos.supervised import train_supervised as run
    path = run(cfg, run_dir, log_eval_map)
    wall = time.perf_counter() - t0
    annotate_policy(path, {"wall_s": round(wall, 1), "commit": commit, "experiment_config": "config.yaml"})
    print(f"policy: {path} ({wall:.0f} s)")
    return path


def log_eval_map(explorer, logger, decisions: int) -> None:
    """TensorBoard image of a periodic evaluation episode's final map."""
    from explore_rl.evaluation.plots import episode_map_figure

    logger.experiment.add_figure("eval/map", episode_map_figure(explorer), global_step=decisions)


def git_commit() -> str:
    """The repository's HEAD commit (with '-dirty' when there are uncommitted changes), or 'unknown'."""
    import subprocess

    root = Path(CONF_DIR).parent
    try:
        head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=root, capture_output=True, text=True, timeout=10)
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=root,
                               capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.TimeoutExpired):
        return "unknown"
    if head.returncode != 0:
        return "unknown"
    return head.stdout.strip() + ("-dirty" if dirty.stdout.strip() else "")


def annotate_policy(path: Path, extra: dict) -> None:
    """Add entries to a saved policy's meta (rewritten atomically)."""
    import os

    import torch

    blob = torch.load(path, map_location="cpu", weights_only=False)
    blob["meta"].update(extra)
    tmp = path.with_name(path.name + ".tmp")
    torch.save(blob, tmp)
    os.replace(tmp, path)


@hydra.main(config_path=CONF_DIR, config_name="train", version_base="1.3")
def _main(cfg: DictConfig) -> None:
    run_job(train, cfg, (ValueError,))


def main() -> None:
    """Console entry point."""
    _main()


if __name__ == "__main__":
    main()
