"""A policy file from the last checkpoint of a run that did not finish (killed, crashed, out of time)."""

from __future__ import annotations

from pathlib import Path

import torch
from omegaconf import OmegaConf

from .common import env_factory, model_config
from .config import TrainConfig
from .policy import save_policy


def export_policy(run_dir: str | Path) -> Path:
    """Write ``run_dir/policy.pt`` from ``run_dir/checkpoint.pt`` and ``config.yaml`` (DQN, A2C, PPO runs);
    the meta records the decisions the checkpoint had reached, that it was exported, and the wall time
    from the run's (last) start (``config.yaml`` is written then) to that checkpoint, and the commit the
    training CLI recorded in ``commit.txt``."""
    run_dir = Path(run_dir)
    for f in ("config.yaml", "checkpoint.pt"):
        if not (run_dir / f).is_file():
            raise FileNotFoundError(f"{run_dir / f} does not exist")
    cfg = OmegaConf.merge(OmegaConf.structured(TrainConfig), OmegaConf.load(run_dir / "config.yaml"))
    probe = env_factory(cfg)()
    if cfg.algo.name == "dqn":
        from .dqn import make_dqn_parts

        parts = make_dqn_parts(cfg, probe.action_spec)
        net, loss = parts[0], parts[3]
    elif cfg.algo.name in ("a2c", "ppo"):
        from .a2c import make_a2c_parts

        parts = make_a2c_parts(cfg, probe.action_spec)
        net, loss = parts[0], parts[4]
    else:
        raise ValueError(f"cannot export a {cfg.algo.name!r} run from its checkpoint (dqn, a2c and ppo only)")
    probe.close()
    state = torch.load(run_dir / "checkpoint.pt", map_location="cpu", weights_only=False)
    loss.load_state_dict(state["loss"])
    wall = (run_dir / "checkpoint.pt").stat().st_mtime - (run_dir / "config.yaml").stat().st_mtime
    meta = {"algo": cfg.algo.name, "decisions": state["frames"], "updates": state["updates"],
            "episodes": state["episodes"], "wall_s": round(wall, 1),
            "commit": (run_dir / "commit.txt").read_text().strip() if (run_dir / "commit.txt").is_file() else "unknown",
            "note": f"exported from checkpoint.pt at {state['frames']} decisions (wall time up to that checkpoint)"}
    return save_policy(run_dir / "policy.pt", net, model_config(cfg), meta)
