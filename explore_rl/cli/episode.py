"""Run one seeded exploration episode with the nearest-frontier rule, print per-decision progress and
the final metrics, save the map and metric curves as PNG (in the Hydra run directory)."""

from __future__ import annotations

import json
import time
from pathlib import Path

import hydra
from omegaconf import DictConfig, OmegaConf

from explore_rl.sim.config import ConfigError, ExplorerConfig
from explore_rl.sim.explorer import Explorer

from . import CONF_DIR, run_job


def run_episode(cfg: DictConfig, out_dir: Path) -> dict:
    """The episode itself; returns the final metrics."""
    if not isinstance(cfg.seed, int) or cfg.seed < 0:
        raise ConfigError(f"seed must be an integer >= 0 (got {cfg.seed!r})")
    ex_cfg = ExplorerConfig.from_dict(OmegaConf.to_container(cfg.explorer, resolve=True))
    ex = Explorer(ex_cfg).reset(int(cfg.seed))
    t0 = time.perf_counter()
    print(f"seed {cfg.seed}: {ex_cfg.world.map_size:g} m map, {ex_cfg.world.num_landmarks} landmarks, "
          f"start {ex.world.start_pose.round(2).tolist()}")
    while not ex.done and ex.decisions < cfg.max_decisions:
        cands = ex.candidates()
        reward = ""
        if ex_cfg.reward.mode != "none":
            reward = f" reward {ex.candidate_rewards().normalised[0]:+.3f}"
        n = ex.execute(0)
        m = ex.metrics()
        print(f"decision {ex.decisions:4d}: {len(cands)} candidates, {n:2d} steps -> step {ex.steps:4d}, "
              f"explored {m['explored']:6.1%}, landmark error {m['landmark_error']:.3f} m, "
              f"max loc. unc. {m['max_localisation_uncertainty']:.3f}{reward}", flush=True)
    final = ex.metrics()
    final.update(decisions=ex.decisions, wall_s=round(time.perf_counter() - t0, 3), seed=int(cfg.seed),
                 terminated=ex.terminated, truncated=ex.truncated)
    out_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / "metrics.json").write_text(json.dumps(final, indent=2))
    print("final metrics:", json.dumps(final))
    if cfg.plot:
        from explore_rl.evaluation.plots import plot_episode_map, plot_metric_curves

        print("map:", plot_episode_map(ex, out_dir / "map.png"))
        if ex.records:
            print("curves:", plot_metric_curves(ex.records, out_dir / "metrics.png"))
    return final


@hydra.main(config_path=f"{CONF_DIR}/tools", config_name="episode", version_base="1.3")
def _main(cfg: DictConfig) -> None:
    run_job(run_episode, cfg)


def main() -> None:
    """Console entry point."""
    _main()


if __name__ == "__main__":
    main()
