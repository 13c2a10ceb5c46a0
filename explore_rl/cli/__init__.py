"""Command-line entry points (Hydra); their YAML lives in the repository's top-level ``conf/``."""

import sys
from pathlib import Path

CONF_DIR = str(Path(__file__).resolve().parents[2] / "conf")


def run_job(job, cfg, errors: tuple[type[Exception], ...] = ()) -> None:
    """Run ``job(cfg, hydra_output_dir)``; a configuration error becomes one line on stderr and exit 2."""
    from hydra.core.hydra_config import HydraConfig

    from explore_rl.sim.config import ConfigError

    try:
        job(cfg, Path(HydraConfig.get().runtime.output_dir))
    except (ConfigError, *errors) as e:
        print(f"error: {e}", file=sys.stderr)
        sys.exit(2)
