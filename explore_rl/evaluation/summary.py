"""Tidy tables, summary statistics (mean ± 95 % CI) and the summary files of an evaluation run."""

from __future__ import annotations

import csv
import json
import math
import os
from collections import defaultdict
from pathlib import Path

import numpy as np
from scipy import stats

from .protocol import STEP_METRICS

SUMMARY_METRICS = ("landmark_error", "max_localisation_uncertainty", "map_entropy")
FRACTIONS = (0.25, 0.5, 0.75)


def mean_ci95(values) -> tuple[float, float, int]:
    """(mean, half-width of the 95 % Student-t interval, n); the half-width is NaN below two values."""
    v = np.asarray([x for x in values if x is not None and math.isfinite(x)], dtype=float)
    n = len(v)
    if n == 0:
        return math.nan, math.nan, 0
    if n == 1:
        return float(v[0]), math.nan, 1
    half = float(stats.t.ppf(0.975, n - 1) * v.std(ddof=1) / math.sqrt(n))
    return float(v.mean()), half, n


def padded_curve(trial: dict, metric: str, horizon: int) -> np.ndarray:
    """Values at env steps 1..horizon, the final value carried forward (SPEC §8.1)."""
    steps = np.array([r["step"] for r in trial["steps"]])
    vals = np.array([r[metric] for r in trial["steps"]], dtype=float)
    at = np.searchsorted(steps, np.arange(1, horizon + 1), side="right") - 1
    return vals[np.clip(at, 0, len(vals) - 1)]


def steps_to_explored(trial: dict, threshold: float) -> tuple[int | None, float | None]:
    """(env step, distance travelled) when the explored fraction first exceeds ``threshold``."""
    for r in trial["steps"]:
        if r["explored"] > threshold:
            return r["step"], r["distance"]
    return None, None


def group_trials(trials: list[dict]) -> dict[tuple[str, float], list[dict]]:
    """{(method, map_size): trials sorted by seed}."""
    groups = defaultdict(list)
    for t in trials:
        groups[(t["spec"]["method"], float(t["spec"]["map_size"]))].append(t)
    return {k: sorted(v, key=lambda t: t["spec"]["seed"]) for k, v in sorted(groups.items())}


def summarise(trials: list[dict], explored_threshold: float = 0.85) -> list[dict]:
    """One row per (method, map size)."""
    rows = []
    for (method, size), group in group_trials(trials).items():
        horizon = int(group[0]["spec"]["horizon"])
        row = {"method": method, "map_size": size, "trials": len(group), "horizon": horizon}
        checkpoints = {f"step{int(f * horizon)}": int(f * horizon) for f in FRACTIONS}
        checkpoints["end"] = horizon
        for metric in SUMMARY_METRICS:
            curves = np.stack([padded_curve(t, metric, horizon) for t in group])
            for name, step in checkpoints.items():
                m, h, _ = mean_ci95(curves[:, step - 1])
                row[f"{metric}@{name}"] = m
                row[f"{metric}@{name}_ci95"] = h
        reached = [steps_to_explored(t, explored_threshold) for t in group]
        ok = [r for r in reached if r[0] is not None]
        row["success_rate"] = len(ok) / len(group)
        for i, name in enumerate(("steps_to_explored", "distance_to_explored")):
            m, h, _ = mean_ci95([r[i] for r in ok])
            row[name], row[f"{name}_ci95"] = m, h
        dec = np.array([d["decision_s"] for t in group for d in t["decisions"]])
        gra = np.array([d["graph_s"] for t in group for d in t["decisions"]])
        row["decisions"] = int(len(dec))
        row["decision_ms_median"] = float(np.median(dec) * 1e3) if len(dec) else math.nan
        row["decision_ms_p95"] = float(np.percentile(dec, 95) * 1e3) if len(dec) else math.nan
        row["graph_ms_median"] = float(np.median(gra) * 1e3) if len(gra) else math.nan
        row["wall_s_total"] = float(sum(t["wall_s"] for t in group))
        rows.append(row)
    return rows


def _write_csv(path: Path, header: list[str], rows) -> None:
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    os.replace(tmp, path)


def write_tables(trials: list[dict], out_dir: Path) -> tuple[Path, Path]:
    """``steps.csv`` (one row per trial and env step) and ``decisions.csv`` (one row per decision)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    sp, dp = out_dir / "steps.csv", out_dir / "decisions.csv"
    _write_csv(sp, ["method", "map_size", "seed", "step", *STEP_METRICS],
               ([t["spec"]["method"], t["spec"]["map_size"], t["spec"]["seed"], r["step"],
                 *(r[m] for m in STEP_METRICS)] for t in trials for r in t["steps"]))
    dcols = ["decision", "step", "candidates", "choice", "env_steps", "graph_s", "decision_s", "execute_s"]
    _write_csv(dp, ["method", "map_size", "seed", *dcols],
               ([t["spec"]["method"], t["spec"]["map_size"], t["spec"]["seed"], *(d[c] for c in dcols)]
                for t in trials for d in t["decisions"]))
    return sp, dp


def _fmt(m: float, h: float, digits: int = 3) -> str:
    if not math.isfinite(m):
        return "–"
    return f"{m:.{digits}f} ± {h:.{digits}f}" if math.isfinite(h) else f"{m:.{digits}f}"


def summary_markdown(rows: list[dict]) -> str:
    """The summary as Markdown tables (one per map size)."""
    lines = ["# Evaluation summary", "",
             "Mean ± 95 % CI over trials (Student t). Metric values at the end are carried forward to the "
             "horizon. *Steps/distance to explored* average the successful trials only. Decision time is the "
             "planner's choice alone; graph time builds the exploration graph (incl. the virtual map).", ""]
    for size in sorted({r["map_size"] for r in rows}):
        sub = [r for r in rows if r["map_size"] == size]
        lines += [f"## {size:g} m maps (horizon {sub[0]['horizon']} env steps)", "",
                  "| method | trials | landmark error [m] (end) | max loc. uncertainty (end) | map entropy (end) | "
                  "success | steps to 85 % | distance to 85 % [m] | decision ms median / p95 | graph ms median |",
                  "|---|---|---|---|---|---|---|---|---|---|"]
        for r in sub:
            lines.append(
                f"| {r['method']} | {r['trials']} | {_fmt(r['landmark_error@end'], r['landmark_error@end_ci95'])} | "
                f"{_fmt(r['max_localisation_uncertainty@end'], r['max_localisation_uncertainty@end_ci95'])} | "
                f"{_fmt(r['map_entropy@end'], r['map_entropy@end_ci95'], 1)} | {r['success_rate']:.0%} | "
                f"{_fmt(r['steps_to_explored'], r['steps_to_explored_ci95'], 0)} | "
                f"{_fmt(r['distance_to_explored'], r['distance_to_explored_ci95'], 1)} | "
                f"{r['decision_ms_median']:.2f} / {r['decision_ms_p95']:.2f} | {r['graph_ms_median']:.2f} |")
        lines.append("")
    return "\n".join(lines)


def write_summary(rows: list[dict], out_dir: Path) -> tuple[Path, Path]:
    """``summary.json`` and ``summary.md``."""
    out_dir.mkdir(parents=True, exist_ok=True)
    jp, mp_ = out_dir / "summary.json", out_dir / "summary.md"
    for path, text in ((jp, json.dumps(rows, indent=2)), (mp_, summary_markdown(rows))):
        tmp = path.with_name(path.name + ".tmp")
        tmp.write_text(text)
        os.replace(tmp, path)
    return jp, mp_
