"""Build the report of one or more evaluation runs: tables, summary, plots and package versions."""

from __future__ import annotations

import json
import platform
from importlib import metadata
from pathlib import Path

from .plots import plot_comparison_curves, plot_decision_times
from .protocol import load_trials, write_json_atomic
from .summary import summarise, write_summary, write_tables

PACKAGES = ("explore-rl", "numpy", "scipy", "numba", "gtsam", "torch", "torchrl", "tensordict", "torch-geometric",
            "hydra-core", "matplotlib")


def package_versions() -> dict[str, str]:
    """Installed versions of the packages that shape the results."""
    out = {"python": platform.python_version()}
    for p in PACKAGES:
        try:
            out[p] = metadata.version(p)
        except metadata.PackageNotFoundError:
            out[p] = "not installed"
    return out


def build_report(trials: list[dict], out_dir: Path, explored_threshold: float = 0.85) -> dict[str, Path]:
    """Write steps.csv, decisions.csv, summary.{json,md}, curves_<size>m.png, decision_time.png, versions.json."""
    if not trials:
        raise ValueError(f"no finished trials to report in {out_dir}")
    out_dir = Path(out_dir)
    rows = summarise(trials, explored_threshold)
    steps, decisions = write_tables(trials, out_dir)
    sj, sm = write_summary(rows, out_dir)
    curves = plot_comparison_curves(trials, out_dir)
    dt = plot_decision_times(rows, out_dir / "decision_time.png")
    write_json_atomic(out_dir / "versions.json", package_versions())
    return {"steps": steps, "decisions": decisions, "summary_json": sj, "summary_md": sm, "decision_time": dt,
            **{f"curves_{i}": p for i, p in enumerate(curves)}}


def merge_runs(run_dirs: list[Path]) -> list[dict]:
    """Finished trials of several runs; a (method, size, seed) present twice is kept once (the last run)."""
    merged: dict[str, dict] = {}
    for d in run_dirs:
        d = Path(d)
        if not (d / "trials").is_dir():
            raise FileNotFoundError(f"{d} has no trials/ folder: not an evaluation run directory")
        for t in load_trials(d):
            merged[t["key"]] = t
    return list(merged.values())


def summary_table(rows_path: Path) -> str:
    """The Markdown summary of a saved summary.json (for READMEs and notes)."""
    from .summary import summary_markdown

    return summary_markdown(json.loads(Path(rows_path).read_text()))
