"""End-to-end runs of the real command lines (subprocess, tiny budgets)."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _run(args, timeout=600):
    return subprocess.run([sys.executable, "-m", *args], cwd=ROOT, capture_output=True, text=True, timeout=timeout)


@pytest.mark.slow
@pytest.mark.timeout(600)
def test_episode_main_job(tmp_path):
    r = _run(["explore_rl.cli.episode", "seed=1", "max_decisions=5", f"hydra.run.dir={tmp_path}"])
    assert r.returncode == 0, r.stderr
    assert "decision    5:" in r.stdout and "final metrics" in r.stdout
    assert (tmp_path / "map.png").stat().st_size > 10_000
    assert json.loads((tmp_path / "metrics.json").read_text())["decisions"] == 5


@pytest.mark.slow
@pytest.mark.timeout(900)
def test_evaluate_two_trials_then_report(tmp_path):
    run = tmp_path / "run"
    r = _run(["explore_rl.evaluate", "planner=random", "trials=2", "workers=2", "env.horizon=80",
              "progress=false", f"hydra.run.dir={run}"])
    assert r.returncode == 0, r.stderr
    assert "| random | 2 |" in (run / "summary.md").read_text()
    assert len(list((run / "trials").glob("*.json"))) == 2
    r2 = _run(["explore_rl.report", str(run), "--out", str(tmp_path / "rep")])
    assert r2.returncode == 0, r2.stderr
    assert (tmp_path / "rep" / "curves_40m.png").exists() and (tmp_path / "rep" / "decision_time.png").exists()


@pytest.mark.slow
@pytest.mark.timeout(300)
@pytest.mark.parametrize("arg, field", [("planner=greedy", "planner must be one of"),
                                        ("env.map_size=0", "env.map_size must be > 0"),
                                        ("trials=0", "trials must be an integer >= 1"),
                                        ("checkpoint=/nonexistent.pt", "checkpoint '/nonexistent.pt' does not exist"),
                                        ("env.map_size=50", "env.horizon must be set"),
                                        ("planner=policy checkpoint=policies/dqn_gcn/policy.pt "
                                         "+planner_options.sample=true", "sampling needs an actor-critic")])
def test_evaluate_bad_arguments_fail_at_once(arg, field, tmp_path):
    r = _run(["explore_rl.evaluate", *arg.split(), f"hydra.run.dir={tmp_path}"], timeout=120)
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and field in lines[0]
    assert not (tmp_path / "trials").exists()


@pytest.mark.slow
@pytest.mark.timeout(600)
def test_demo_main_job_baselines_only(tmp_path):
    r = _run(["explore_rl.cli.demo", "--trials", "1", "--workers", "1", "--out", str(tmp_path), "--policies"])
    assert r.returncode == 0, r.stderr[-2000:]
    md = (tmp_path / "summary.md").read_text()
    for m in ("nearest_frontier", "random", "em", "oracle_greedy"):
        assert f"| {m} | 1 |" in md
    bad = _run(["explore_rl.cli.demo", "--policies", str(tmp_path / "missing.pt")], timeout=120)
    assert bad.returncode == 2 and "does not exist" in bad.stderr


@pytest.mark.slow
@pytest.mark.timeout(300)
@pytest.mark.parametrize("script", ["explore-rl-report", "explore-rl-bench", "explore-rl-demo", "explore-rl-ship"])
def test_console_scripts_are_installed(script):
    exe = Path(sys.executable).parent / script
    r = subprocess.run([str(exe), "--help"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and "usage" in r.stdout


@pytest.mark.slow
@pytest.mark.timeout(600)
def test_bench_decisions_scores_baselines_and_a_shipped_policy(tmp_path):
    r = _run(["explore_rl.bench", "decisions", "--seeds", "1", "--planners", "nearest_frontier",
              "--policies", "policies/dqn_gcn/policy.pt", "--out", str(tmp_path)])
    assert r.returncode == 0, r.stderr[-2000:]
    rows = json.loads((tmp_path / "decisions.json").read_text())["planners"]
    assert set(rows) == {"nearest_frontier", "dqn_gcn"} and rows["nearest_frontier"]["nearest_rate"] == 1.0
    bad = _run(["explore_rl.bench", "decisions", "--policies", "no/such/policy.pt"])
    assert bad.returncode == 2 and "existing file" in bad.stderr
