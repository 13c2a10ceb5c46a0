import pytest

from explore_rl.sim.config import ConfigError, ExplorerConfig, MapConfig, RewardConfig, SensorConfig, WorldConfig


@pytest.mark.parametrize(
    "make, field",
    [
        (lambda: SensorConfig(max_range=-1.0), "sensor.max_range"),
        (lambda: SensorConfig(min_range=7.0), "sensor.min_range"),
        (lambda: SensorConfig(max_bearing_deg=200.0), "sensor.max_bearing_deg"),
        (lambda: WorldConfig(map_size=0.0), "world.map_size"),
        (lambda: WorldConfig(landmark_density=1e-6), "world.landmark_density"),
        (lambda: MapConfig(resolution=0.0), "map.resolution"),
        (lambda: MapConfig(free_prob=0.7), "map.free_prob"),
        (lambda: RewardConfig(mode="oracle"), "reward.mode"),
        (lambda: ExplorerConfig(max_steps=2), "max_steps"),
        (lambda: ExplorerConfig(explored_fraction=1.5), "explored_fraction"),
        (lambda: ExplorerConfig.from_dict({"world": {"mapsize": 40}}), "world.mapsize"),
        (lambda: ExplorerConfig.from_dict({"graph": {"angle_convention": "polar"}}), "graph.angle_convention"),
    ],
)
def test_invalid_values_name_the_field(make, field):
    with pytest.raises(ConfigError) as e:
        make()
    assert str(e.value).startswith(field)
    assert "\n" not in str(e.value)


def test_defaults_are_the_reference_values():
    c = ExplorerConfig()
    assert c.sensor.max_range == 6.0 and c.sensor.max_bearing_deg == 179.9
    assert c.world.num_landmarks == 8
    assert ExplorerConfig.from_dict({"world": {"map_size": 100}}).world.num_landmarks == 50
    assert c.map.resolution == 2.0 and c.map.sigma0 == 1.0 and c.world.padding == 20.0
    assert c.explored_fraction == 0.85 and c.max_steps == 5000 and c.motion.max_edge_length == 2.0
