import os

import pytest

from explore_rl.evaluation.protocol import TrialSpec, policy_options, run_protocol
from explore_rl.evaluation.report import build_report, merge_runs


def _specs(method="random", seeds=(0, 1), horizon=60):
    return [TrialSpec(method, 40.0, s, horizon) for s in seeds]


def _metrics(trials):
    return {t["key"]: (t["steps"], [d["choice"] for d in t["decisions"]]) for t in trials}


@pytest.mark.timeout(300)
def test_results_do_not_depend_on_the_number_of_workers(tmp_path):
    one = run_protocol(_specs(), tmp_path / "w1", workers=1, progress=False)
    two = run_protocol(_specs(), tmp_path / "w2", workers=2, progress=False)
    assert _metrics(one) == _metrics(two)
    assert len(one) == 2 and all(t["final_step"] <= 60 for t in one)


def test_identical_worlds_across_methods(tmp_path):
    a = run_protocol(_specs("nearest_frontier", (3,), 20), tmp_path, workers=1, progress=False)
    b = run_protocol(_specs("random", (3,), 20), tmp_path, workers=1, progress=False)
    # same seed: same start scan, so the first records (before any decision) agree
    assert a[0]["steps"][:5] == b[0]["steps"][:5]


def test_resume_skips_finished_trials(tmp_path):
    specs = _specs(seeds=(0, 1, 2), horizon=30)
    run_protocol(specs[:2], tmp_path, workers=1, progress=False)  # "interrupted" after two trials
    files = sorted((tmp_path / "trials").glob("*.json"))
    before = {p.name: os.stat(p).st_mtime_ns for p in files}
    trials = run_protocol(specs, tmp_path, workers=1, progress=False)
    assert len(trials) == 3
    after = {p.name: os.stat(p).st_mtime_ns for p in (tmp_path / "trials").glob("*.json")}
    assert all(after[k] == v for k, v in before.items()) and len(after) == 3


def test_resume_reruns_a_trial_saved_with_another_spec(tmp_path):
    from dataclasses import replace

    spec = _specs(seeds=(0,), horizon=30)[0]
    run_protocol([spec], tmp_path, workers=1, progress=False)
    changed = replace(spec, horizon=20)  # same key (method, size, seed), different trial
    assert changed.key == spec.key
    trials = run_protocol([changed], tmp_path, workers=1, progress=False)
    assert trials[0]["spec"]["horizon"] == 20 and max(r["step"] for r in trials[0]["steps"]) <= 20


def test_policy_options_fingerprint_the_file(tmp_path):
    a, b = tmp_path / "a.pt", tmp_path / "b.pt"
    a.write_bytes(b"one")
    b.write_bytes(b"two")
    assert policy_options(a)["sha256"] != policy_options(b)["sha256"]
    assert policy_options(a) == policy_options(a) and policy_options(a, sample=True)["sample"] is True


def test_report_writes_tables_summary_and_non_empty_plots(tmp_path):
    run_protocol(_specs("nearest_frontier", (0, 1), 40), tmp_path / "a", workers=1, progress=False)
    run_protocol(_specs("random", (0, 1), 40), tmp_path / "b", workers=1, progress=False)
    paths = build_report(merge_runs([tmp_path / "a", tmp_path / "b"]), tmp_path / "report")
    for p in paths.values():
        assert p.exists() and p.stat().st_size > 0
    from PIL import Image

    img = Image.open(paths["curves_0"]).convert("L")
    assert img.getextrema()[0] < 100  # something dark was drawn, not a blank canvas
    md = paths["summary_md"].read_text()
    assert "| nearest_frontier | 2 |" in md and "| random | 2 |" in md
    assert len(paths["steps"].read_text().splitlines()) > 40
