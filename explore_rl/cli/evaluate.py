"""``python -m explore_rl.evaluate``: run the test protocol for one planner and map size (Hydra), then
write the run's report into its run directory."""

from __future__ import annotations

from pathlib import Path

import hydra
from omegaconf import DictConfig, OmegaConf

from explore_rl.planners import PLANNERS, make_planner
from explore_rl.sim.config import ConfigError

from ..evaluation.protocol import (
    TrialSpec,
    explorer_config,
    horizon_for,
    policy_options,
    run_protocol,
    write_json_atomic,
)
from ..evaluation.report import build_report
from . import CONF_DIR, run_job


def trial_specs(cfg: DictConfig) -> list[TrialSpec]:
    """Validate the arguments (one-line errors naming the field) and list the trials."""
    known = sorted([*PLANNERS, "policy"])
    if cfg.planner not in known:
        raise ConfigError(f"planner must be one of {known} (got {cfg.planner!r})")
    if cfg.planner == "policy" and cfg.checkpoint is None:
        raise ConfigError("checkpoint must be given with planner=policy (a policy.pt from explore_rl.train)")
    if cfg.checkpoint is not None and not Path(cfg.checkpoint).is_file():
        raise ConfigError(f"checkpoint {cfg.checkpoint!r} does not exist")
    size = cfg.env.map_size
    if not isinstance(size, int | float) or size <= 0:
        raise ConfigError(f"env.map_size must be > 0 (got {size!r})")
    if not isinstance(cfg.trials, int) or cfg.trials < 1:
        raise ConfigError(f"trials must be an integer >= 1 (got {cfg.trials!r})")
    if not isinstance(cfg.first_seed, int) or cfg.first_seed < 0:
        raise ConfigError(f"first_seed must be an integer >= 0 (got {cfg.first_seed!r})")
    if cfg.workers is not None and (not isinstance(cfg.workers, int) or cfg.workers < 1):
        raise ConfigError(f"workers must be an integer >= 1 or null (got {cfg.workers!r})")
    horizon = horizon_for(size, cfg.env.horizon)
    options = OmegaConf.to_container(cfg.planner_options, resolve=True)
    if cfg.planner == "policy":
        from explore_rl.algos.policy import policy_planner  # torch is imported only for policies

        unknown = set(options) - {"sample"}
        if unknown:
            raise ConfigError(f"planner_options for a policy: only 'sample' (got {sorted(unknown)})")
        options = policy_options(cfg.checkpoint, options.get("sample", False))
        try:
            policy_planner(options["checkpoint"], sample=options["sample"])
        except (ValueError, RuntimeError, KeyError) as e:
            raise ConfigError(f"checkpoint {cfg.checkpoint!r}: {e}") from e
    else:
        try:
            make_planner(cfg.planner, **options)
        except (TypeError, ValueError) as e:
            raise ConfigError(f"planner_options: {e}") from e
    explorer = OmegaConf.to_container(cfg.explorer, resolve=True)
    specs = [TrialSpec(str(cfg.name), float(size), seed, horizon, options, explorer, cfg.planner)
             for seed in range(cfg.first_seed, cfg.first_seed + cfg.trials)]
    explorer_config(specs[0])  # validates the simulator overrides before any work
    return specs


def evaluate(cfg: DictConfig, run_dir: Path) -> dict:
    """Run (or resume) the trials, then write tables, summary and plots into ``run_dir``."""
    specs = trial_specs(cfg)
    run_dir.mkdir(parents=True, exist_ok=True)
    write_json_atomic(run_dir / "config.resolved.json", OmegaConf.to_container(cfg, resolve=True))
    print(f"{cfg.name} on {specs[0].map_size:g} m maps: {len(specs)} trials, horizon {specs[0].horizon} "
          f"env steps -> {run_dir}", flush=True)
    trials = run_protocol(specs, run_dir, cfg.workers, cfg.resume, cfg.progress)
    paths = build_report(trials, run_dir)
    print((run_dir / "summary.md").read_text())
    for k, p in paths.items():
        print(f"{k}: {p}")
    return paths


@hydra.main(config_path=f"{CONF_DIR}/tools", config_name="evaluate", version_base="1.3")
def _main(cfg: DictConfig) -> None:
    run_job(evaluate, cfg)


def main() -> None:
    """Console entry point."""
    _main()
