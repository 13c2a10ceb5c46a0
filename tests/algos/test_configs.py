from pathlib import Path

import pytest
from hydra import compose, initialize_config_dir
from hydra.errors import ConfigCompositionException
from omegaconf import OmegaConf
from omegaconf.errors import ValidationError

from explore_rl.algos.config import TrainConfig, register_configs
from explore_rl.cli import CONF_DIR

EXPERIMENTS = sorted(p.stem for p in (Path(CONF_DIR) / "experiment").glob("*.yaml"))
register_configs()


def _compose(overrides):
    with initialize_config_dir(config_dir=CONF_DIR, version_base="1.3"):
        return compose(config_name="train", overrides=overrides)


def test_the_paper_set_is_there():
    combos = {f"{a}_{m}" for a in ("dqn", "a2c") for m in ("gcn", "ggnn", "gunet")}
    assert combos <= set(EXPERIMENTS)
    assert {f"{c}_paper" for c in combos} <= set(EXPERIMENTS) and "supervised_gcn" in EXPERIMENTS


@pytest.mark.parametrize("name", EXPERIMENTS)
def test_every_experiment_matches_the_schema(name):
    cfg = _compose([f"experiment={name}"])
    obj = OmegaConf.to_object(cfg)
    assert isinstance(obj, TrainConfig)
    algo, backbone = name.split("_")[:2]
    assert cfg.algo.name == algo and cfg.model.backbone == backbone
    if name.endswith("_paper"):
        assert cfg.model.hidden == 1000 and cfg.optim.lr == pytest.approx(1e-5)


def test_yaml_and_schema_cannot_drift():
    with pytest.raises(ConfigCompositionException, match="not_a_field"):
        _compose(["algo.not_a_field=1"])
    with pytest.raises((ValidationError, ConfigCompositionException), match="hidden"):
        _compose(["model.hidden=abc"])
