import pytest

from explore_rl.sim.config import ExplorerConfig
from explore_rl.sim.explorer import Explorer


@pytest.fixture(scope="session")
def explored_state():
    """An Explorer 15 decisions into seed 0 (nearest frontier), shared read-only by tests."""
    ex = Explorer(ExplorerConfig(track_step_metrics=False)).reset(0)
    for _ in range(15):
        ex.execute(0)
    return ex
