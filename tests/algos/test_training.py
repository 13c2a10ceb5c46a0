import subprocess
import sys
from pathlib import Path

import pytest
import torch
from omegaconf import OmegaConf

from explore_rl.algos.dqn import make_dqn_parts, train_dqn
from explore_rl.algos.policy import load_policy, policy_planner
from explore_rl.envs import make_env
from explore_rl.sim.config import ExplorerConfig
from explore_rl.sim.explorer import Explorer

ROOT = Path(__file__).resolve().parents[2]


def _small(cfg, total):
    cfg.collector.total_frames, cfg.collector.frames_per_batch = total, 8
    cfg.algo.init_random_frames, cfg.algo.batch_size = 8, 8
    cfg.checkpoint.interval = 8
    cfg.exploration.annealing_steps, cfg.exploration.hold_steps = 100, 0
    return cfg


@pytest.mark.timeout(600)
def test_checkpoint_resume_continues_counters_and_parameters(cfg, tmp_path):
    run = Path(cfg.run_dir)
    policy = train_dqn(_small(cfg, 24), run)
    state = torch.load(run / "checkpoint.pt", weights_only=False)
    assert state["frames"] == 24 and state["updates"] >= 1
    # a fresh process state loaded from the checkpoint has the saved parameters and schedule
    env = make_env({"max_nodes": 256, "max_edges": 1024})
    net, *_, loss, updater, schedule = make_dqn_parts(cfg, env.action_spec)
    loss.load_state_dict(state["loss"])
    saved, _ = load_policy(policy)
    for (n1, p1), (n2, p2) in zip(net.state_dict().items(), saved.state_dict().items(), strict=True):
        assert n1 == n2 and torch.equal(p1, p2)
    assert int(net.drop.seen) == 24
    # resume to 40 decisions: counters continue from where they were
    cfg.checkpoint.resume = True
    train_dqn(_small(cfg, 40), run)
    after = torch.load(run / "checkpoint.pt", weights_only=False)
    assert after["frames"] == 40 and after["updates"] > state["updates"]
    seen = [v for k, v in after["loss"].items() if k.endswith("drop.seen") and "target" not in k]
    assert seen and all(int(v) == 40 for v in seen)


@pytest.mark.timeout(300)
def test_a_saved_policy_chooses_valid_actions(cfg):
    policy = train_dqn(_small(cfg, 16), Path(cfg.run_dir))
    planner = policy_planner(policy)
    ex = Explorer(ExplorerConfig(track_step_metrics=False)).reset(9)
    for _ in range(10):
        if ex.done:
            break
        a = planner.choose(ex)
        assert 0 <= a < len(ex.candidates())
        ex.execute(a)


@pytest.mark.slow
@pytest.mark.timeout(900)
@pytest.mark.parametrize("experiment, extra", [
    ("dqn_gcn", ["collector.total_frames=24", "algo.init_random_frames=8", "algo.batch_size=8", "eval.interval=16",
                 "logger.log_interval=8", "eval.seeds=[5]"]),
    ("a2c_ggnn", ["collector.total_frames=16", "collector.frames_per_batch=8", "algo.normalise_advantage=true"]),
    ("ppo_ggnn", ["collector.total_frames=16", "collector.frames_per_batch=8", "algo.minibatch_size=4"]),
    ("supervised_gcn", ["collector.total_frames=12", "algo.epochs=2"]),
])
def test_training_cli_smoke(experiment, extra, tmp_path):
    r = subprocess.run([sys.executable, "-m", "explore_rl.train", f"experiment={experiment}", f"run_dir={tmp_path}",
                        "model.hidden=16", "env.max_nodes=256", "env.max_edges=1024", "logger.progress=false",
                        *(["eval.interval=0"] if experiment != "dqn_gcn" else []), *extra], cwd=ROOT,
                       capture_output=True, text=True, timeout=850)
    assert r.returncode == 0, r.stderr[-3000:]
    assert (tmp_path / "policy.pt").exists() and (tmp_path / "config.yaml").exists()
    assert (tmp_path / "commit.txt").read_text().strip() == load_policy(tmp_path / "policy.pt")[1]["commit"]
    events = list(tmp_path.glob("tb/**/events.out.tfevents.*"))
    assert events
    meta = load_policy(tmp_path / "policy.pt")[1]
    assert meta["wall_s"] > 0 and meta["commit"]
    if experiment == "dqn_gcn":  # periodic evaluation logs scalars and the map image
        from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

        ea = EventAccumulator(str(events[0]))
        ea.Reload()
        assert "eval/map" in ea.Tags()["images"] and "eval/landmark_error" in ea.Tags()["scalars"]
        assert "train/avg_reward" in ea.Tags()["scalars"]


@pytest.mark.slow
@pytest.mark.timeout(600)
def test_a_paper_config_trains_at_the_reference_width(tmp_path):
    """The *_paper experiments take weeks on this CPU; a few decisions prove they run at width 1000."""
    r = subprocess.run([sys.executable, "-m", "explore_rl.train", "experiment=dqn_gcn_paper", f"run_dir={tmp_path}",
                        "collector.total_frames=72", "algo.init_random_frames=64", "eval.interval=0",
                        "logger.progress=false"], cwd=ROOT, capture_output=True, text=True, timeout=550)
    assert r.returncode == 0, r.stderr[-3000:]
    net, meta = load_policy(tmp_path / "policy.pt")
    assert meta["decisions"] == 72 and meta["updates"] > 0  # updates start once the buffer holds a batch (64)
    assert OmegaConf.load(tmp_path / "config.yaml").model.hidden == 1000
    assert sum(p.numel() for p in net.parameters()) > 1_000_000


@pytest.mark.slow
@pytest.mark.timeout(900)
def test_parallel_multirun_over_algorithms(tmp_path):
    args = ["-m", "hydra/launcher=joblib", "hydra.launcher.n_jobs=2", "experiment=dqn_gcn,supervised_gcn",
            f"hydra.sweep.dir={tmp_path}", "collector.total_frames=16", "algo.init_random_frames=8",
            "algo.batch_size=8", "algo.epochs=1", "model.hidden=16", "env.max_nodes=256", "env.max_edges=1024",
            "eval.interval=0", "logger.progress=false"]
    r = subprocess.run([sys.executable, "-m", "explore_rl.train", *args], cwd=ROOT, capture_output=True, text=True,
                       timeout=850)
    assert r.returncode == 0, r.stderr[-3000:]
    assert "Joblib.Parallel(n_jobs=2" in r.stdout + r.stderr
    for name in ("dqn_gcn_seed0", "supervised_gcn_seed0"):
        load_policy(tmp_path / name / "policy.pt")


@pytest.mark.timeout(600)
@pytest.mark.parametrize("algo", ["dqn", "ppo"])
def test_a_policy_exported_from_the_last_checkpoint_equals_the_final_policy(cfg, algo):
    from omegaconf import OmegaConf

    from explore_rl.algos.a2c import train_a2c
    from explore_rl.algos.export import export_policy

    run = Path(cfg.run_dir)
    cfg = _small(cfg, 16)
    cfg.algo.name, cfg.algo.minibatch_size = algo, 4
    run.mkdir(parents=True, exist_ok=True)
    (run / "config.yaml").write_text(OmegaConf.to_yaml(cfg))
    final, _ = load_policy((train_dqn if algo == "dqn" else train_a2c)(cfg, run))
    (run / "policy.pt").unlink()
    exported, meta = load_policy(export_policy(run))
    assert meta["decisions"] == 16 and meta["algo"] == algo and "exported" in meta["note"] and meta["wall_s"] >= 0
    for (n1, p1), (n2, p2) in zip(final.state_dict().items(), exported.state_dict().items(), strict=True):
        assert n1 == n2 and torch.equal(p1, p2)


def test_export_needs_a_checkpoint(tmp_path):
    from explore_rl.algos.export import export_policy

    with pytest.raises(FileNotFoundError, match="config.yaml"):
        export_policy(tmp_path)


def test_only_actor_critic_policies_can_be_sampled():
    with pytest.raises(ValueError, match="actor-critic"):
        policy_planner(ROOT / "policies" / "dqn_gcn" / "policy.pt", sample=True)
    assert policy_planner(ROOT / "policies" / "a2c_ggnn" / "policy.pt", sample=True).sample
