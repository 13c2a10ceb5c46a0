"""Figures of one episode: the occupancy map, the trajectory, landmarks and candidate frontiers."""

from __future__ import annotations

import os
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from explore_rl.sim.explorer import Explorer  # noqa: E402


def plot_episode_map(ex: Explorer, path: str | os.PathLike, title: str | None = None) -> Path:
    """Save a PNG of the map: occupancy, virtual-landmark uncertainty, true/estimated trajectory and
    landmarks, and the current candidates. Written to a temp file, then renamed."""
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
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp.png")
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    os.replace(tmp, path)
    return path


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
    path = Path(path)
    tmp = path.with_suffix(".tmp.png")
    fig.savefig(tmp, dpi=100)
    plt.close(fig)
    os.replace(tmp, path)
    return path
