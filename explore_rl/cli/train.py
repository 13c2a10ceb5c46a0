"""``python -m explore_rl.train experiment=dqn_gcn``: train a GNN policy (Hydra; multiruns with -m)."""

from __future__ import annotations

import sys
import time
from pathlib import Path

import hydra
from hydra.core.hydra_config import HydraConfig
from omegaconf import DictConfig, OmegaConf

from explore_rl.algos.config import register_configs
from explore_rl.sim.config import ConfigError

from . import CONF_DIR

register_configs()
ALGOS = ("dqn", "a2c", "supervised")


def train(cfg: DictConfig, run_dir: Path) -> Path:
    """Dispatch on ``algo.name``; returns the saved policy file."""
    if cfg.algo.name not in ALGOS:
        raise ConfigError(f"algo.name must be one of {ALGOS} (got {cfg.algo.name!r})")
    if cfg.collector.total_frames < 1 or cfg.collector.frames_per_batch < 1:
        raise ConfigError("collector.total_frames and collector.frames_per_batch must be >= 1")
    run_dir.mkdir(parents=True, exist_ok=True)
    (run_dir / "config.yaml").write_text(OmegaConf.to_yaml(cfg, resolve=True))
    t0 = time.perf_counter()
    if cfg.algo.name == "dqn":
        from explore_rl.algos.dqn import train_dqn as run
    elif cfg.algo.name == "a2c":
        from explore_rl.algos.a2c import train_a2c as run
    else:
        from explore_rl.algos.supervised import train_supervised as run
    path = run(cfg, run_dir)
    print(f"policy: {path} ({time.perf_counter() - t0:.0f} s)")
    return path


@hydra.main(config_path=CONF_DIR, config_name="train", version_base="1.3")
def _main(cfg: DictConfig) -> None:
    try:
        train(cfg, Path(HydraConfig.get().runtime.output_dir))
    except (ConfigError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        sys.exit(2)


def main() -> None:
    """Console entry point."""
    _main()


if __name__ == "__main__":
    main()
