import pytest
from omegaconf import OmegaConf

from explore_rl.algos.config import TrainConfig


@pytest.fixture()
def cfg(tmp_path):
    c = OmegaConf.structured(TrainConfig)
    c.run_dir = str(tmp_path)
    c.env.max_nodes, c.env.max_edges = 256, 1024
    c.model.hidden, c.model.layers = 16, 2
    c.logger.progress = False
    c.eval.interval = 0
    return c
