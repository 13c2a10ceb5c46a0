"""Figures of one episode: the occupancy map, the trajectory, landmarks and candidate frontiers."""

from __future__ import annotations

import os
from pathlib import Path

import matplotlib.pyplot as plt  # the backend is matplotlib's choice: Agg when headless, inline in notebooks
import numpy as np

from explore_rl.sim.explorer import Explorer


def plot_episode_map(ex: Explorer, path: str | os.PathLike, title: str | None = None) -> Path:
    """Save a PNG of the map (``episode_map_figure``), written to a temp file, then renamed."""
    return _save(episode_map_figure(ex, title), path)


def episode_map_figure(ex: Explorer, title: str | None = None):
    """The map as a figure: occupancy, virtual-landmark uncertainty, true/estimated trajectory and
    landmarks, and the current candidates."""
    g = ex.maps.grid
    fig, axes = plt.subplots(1, 2, figsize=(12, 5.6), constrained_layout=True)
    extent = (g.min_xy, g.max_xy, g.min_xy, g.max_xy)
    prob = ex.prob.reshape(g.rows, g.cols)
    traces = ex.virtual_map_traces().reshape(g.rows, g.cols)
    im0 = axes[0].imshow(prob, origin="lower", extent=extent, cmap="gray_r", vmin=0, vmax=1)
    fig.colorbar(im0, ax=axes[0], label="occupancy probability")
    im1 = axes[1].imshow(traces, origin="lower", extent=extent, cmap="viridis")
    fig.colorbar(im1, ax=axes[1], label="virtual landmark tr(Σ) [m²]")
    half = ex.cfg.world.map_size / 2
    est = ex.slam.poses
    cands = ex.candidates()
    for ax in axes:
        ax.plot(*ex.world.landmarks.T, "k*", ms=9, label="true landmarks")
        if len(ex.slam.landmarks):
            ax.plot(*ex.slam.landmarks.T, "r+", ms=9, mew=2, label="estimated landmarks")
        ax.plot(est[:, 0], est[:, 1], "-", color="tab:orange", lw=1.2, label="estimated trajectory")
        ax.plot(*est[-1, :2], "o", color="tab:red", ms=7, label="robot (estimate)")
        if len(cands):
            ax.plot(*cands.positions.T, "s", mfc="none", mec="tab:cyan", ms=8, mew=1.5, label="candidates")
        ax.plot([-half, half, half, -half, -half], [-half, -half, half, half, -half], "b--", lw=0.8)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_aspect("equal")
    axes[0].legend(loc="lower left", fontsize=7, framealpha=0.8)
    m = ex.metrics()
    fig.suptitle(title or (f"seed {ex.seed}: {ex.steps} steps, explored {m['explored']:.0%}, landmark error "
                           f"{m['landmark_error']:.3f} m, max loc. unc. {m['max_localisation_uncertainty']:.3f}"))
    return fig


def plot_metric_curves(records: list[dict], path: str | os.PathLike) -> Path:
    """Save a PNG of the per-step metric curves of one episode."""
    keys = ("landmark_error", "max_localisation_uncertainty", "map_entropy", "explored")
    steps = np.array([r["step"] for r in records])
    fig, axes = plt.subplots(1, len(keys), figsize=(4 * len(keys), 3.2), constrained_layout=True)
    for ax, k in zip(axes, keys, strict=True):
        ax.plot(steps, [r[k] for r in records])
        ax.set_xlabel("env step")
        ax.set_title(k.replace("_", " "))
        ax.grid(alpha=0.3)
    return _save(fig, path)


def _save(fig, path: Path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp.png")
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    os.replace(tmp, path)
    return path


def plot_comparison_curves(trials: list[dict], out_dir: str | os.PathLike) -> list[Path]:
    """Per map size: landmark error, max localisation uncertainty and map entropy against env step,
    mean with a 95 % CI band, one colour per method (the paper's Figs. 5-6)."""
    from scipy import stats

    from .summary import SUMMARY_METRICS, group_trials, padded_curve

    groups = group_trials(trials)
    methods = sorted({m for m, _ in groups})
    colours = {m: plt.cm.tab10(i % 10) for i, m in enumerate(methods)}
    paths = []
    for size in sorted({s for _, s in groups}):
        fig, axes = plt.subplots(1, 3, figsize=(15, 4.2), constrained_layout=True)
        for (method, s), group in groups.items():
            if s != size:
                continue
            horizon = int(group[0]["spec"]["horizon"])
            x = np.arange(1, horizon + 1)
            for ax, metric in zip(axes, SUMMARY_METRICS, strict=True):
                curves = np.stack([padded_curve(t, metric, horizon) for t in group])
                mean = curves.mean(0)
                ax.plot(x, mean, color=colours[method], label=f"{method} (n={len(group)})")
                if len(group) > 1:
                    half = stats.t.ppf(0.975, len(group) - 1) * curves.std(0, ddof=1) / np.sqrt(len(group))
                    ax.fill_between(x, mean - half, mean + half, color=colours[method], alpha=0.2, lw=0)
        for ax, metric in zip(axes, SUMMARY_METRICS, strict=True):
            ax.set_xlabel("env step")
            ax.set_title(metric.replace("_", " "))
            ax.grid(alpha=0.3)
        axes[0].set_ylabel(f"{size:g} m maps")
        axes[0].legend(fontsize=8)
        paths.append(_save(fig, Path(out_dir) / f"curves_{size:g}m.png"))
    return paths


def plot_decision_times(rows: list[dict], path: str | os.PathLike) -> Path:
    """Median decision time (bars: p95) against map size on a log axis, per method (the paper's Fig. 4)."""
    fig, ax = plt.subplots(figsize=(6.5, 4.2), constrained_layout=True)
    for i, method in enumerate(sorted({r["method"] for r in rows})):
        sub = sorted((r for r in rows if r["method"] == method), key=lambda r: r["map_size"])
        x = np.array([r["map_size"] for r in sub]) + (i - 1.5) * 0.6
        med = np.array([r["decision_ms_median"] for r in sub])
        p95 = np.array([r["decision_ms_p95"] for r in sub])
        ax.errorbar(x, med, yerr=[np.zeros_like(med), np.maximum(p95 - med, 0)], marker="o", capsize=3,
                    label=method, color=plt.cm.tab10(i % 10))
    ax.set_yscale("log")
    ax.set_xlabel("map size [m]")
    ax.set_ylabel("decision time [ms] (median, bar to p95)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    return _save(fig, path)


def plot_exploration_graph(ex: Explorer, chosen: int | None = None, ax=None):
    """Draw the exploration graph at the explorer's current state: poses, landmarks and frontier nodes at
    their estimated positions, its edges, and the chosen frontier in red. Returns the Axes."""
    g = ex.graph()
    s = ex.slam
    pos = np.concatenate([s.landmarks.reshape(-1, 2), s.poses[:, :2], ex.candidates().positions.reshape(-1, 2)])
    if ax is None:
        _, ax = plt.subplots(figsize=(6, 6))
    src, dst = g.edge_index
    for a, b in zip(src[src < dst], dst[src < dst], strict=True):
        ax.plot(*pos[[a, b]].T, "-", color="0.75", lw=0.6, zorder=1)
    nl, nt = g.num_landmarks, g.num_poses
    ax.scatter(*pos[nl:nl + nt - 1].T, s=8, color="0.5", label="past poses", zorder=2)
    ax.scatter(*pos[:nl].T, s=50, color="tab:purple", marker="P", label="landmarks", zorder=3)
    ax.scatter(*pos[nl + nt - 1], s=90, color="tab:orange", marker="D", label="current pose", zorder=4)
    ax.scatter(*pos[nl + nt:].T, s=60, color="tab:blue", label="frontiers", zorder=3)
    if chosen is not None:
        ax.scatter(*pos[nl + nt + chosen], s=160, facecolors="none", edgecolors="red", linewidths=2.5,
                   label="chosen frontier", zorder=5)
    ax.set_aspect("equal")
    ax.set_title(f"exploration graph: {g.num_nodes} nodes, {g.edge_index.shape[1] // 2} edges")
    ax.legend(fontsize=8, loc="best")
    return ax
