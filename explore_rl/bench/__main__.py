"""Speed, memory and reward-agreement benchmarks (figures printed and saved as JSON; never timed tests).

    python -m explore_rl.bench env     [--sizes 40 60 80 100] [--seconds 20] [--out bench_results]
    python -m explore_rl.bench reward  [--states 200] [--size 40]
    python -m explore_rl.bench decisions [--planners nearest_frontier oracle_greedy] [--policies a.pt b.pt]
                                         [--sample] [--seeds 20] [--size 40]

All pin BLAS/OpenMP to one thread first (set before numpy loads), so figures are per core.
"""

from __future__ import annotations

import os

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import argparse  # noqa: E402
import json  # noqa: E402
import platform  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
from tqdm import tqdm  # noqa: E402

from explore_rl.sim import timing  # noqa: E402
from explore_rl.sim.config import ExplorerConfig  # noqa: E402
from explore_rl.sim.explorer import Explorer  # noqa: E402


def rss_mib() -> float:
    """Resident set size of this process, MiB (Linux /proc)."""
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2 ** 20


def peak_rss_mib() -> float:
    """Peak resident set size of this process so far, MiB."""
    import resource

    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def _cfg(size: float, mode: str) -> ExplorerConfig:
    return ExplorerConfig.from_dict({"world": {"map_size": size}, "reward": {"mode": mode},
                                     "track_step_metrics": False})


def bench_steps(size: float, seconds: float, seed: int = 0) -> dict:
    """Low-level steps/s of the training loop's per-step work (SLAM update + occupancy), nearest frontier."""
    ex = Explorer(_cfg(size, "none"))
    steps, t_busy, episodes = 0, 0.0, 0
    end = time.perf_counter() + seconds
    while time.perf_counter() < end:
        ex.reset(seed + episodes)
        episodes += 1
        while not ex.done and time.perf_counter() < end:
            ex.candidates()  # needed to choose; counted
            t0 = time.perf_counter()
            steps += ex.execute(0)
            t_busy += time.perf_counter() - t0
    return {"low_level_steps": steps, "episodes": episodes, "steps_per_s": steps / t_busy}


def bench_decisions(size: float, mode: str, seconds: float, seed: int = 0) -> dict:
    """Decisions/s with the training reward: graph, rewards of all candidates, execution (random choice)."""
    ex = Explorer(_cfg(size, mode))
    rng = np.random.default_rng(seed)
    timing.reset()
    decisions, episodes, cands = 0, 0, []
    t_start = time.perf_counter()
    end = t_start + seconds
    while time.perf_counter() < end:
        ex.reset(seed + episodes)
        episodes += 1
        while not ex.done and time.perf_counter() < end:
            ex.graph()
            r = ex.candidate_rewards()
            cands.append(len(r.raw))
            ex.execute(int(rng.integers(len(r.raw))))
            decisions += 1
    wall = time.perf_counter() - t_start
    return {"decisions": decisions, "episodes": episodes, "decisions_per_s": decisions / wall,
            "mean_candidates": float(np.mean(cands)) if cands else 0.0,
            "phases_mean_ms": {k: round(v["mean_ms"], 4) for k, v in timing.snapshot().items()},
            "phases_share": {k: round(v["total_s"] / wall, 4) for k, v in timing.snapshot().items()}}


def bench_memory(size: float, steps: int, seed: int = 0) -> dict:
    """RSS at each episode start over a ``steps``-long run with the predict reward (growth = leak)."""
    ex = Explorer(_cfg(size, "predict"))
    done_steps, episodes, samples = 0, 0, []
    with tqdm(total=steps, desc=f"memory {size:g} m", unit="step", leave=False) as bar:
        while done_steps < steps:
            ex.reset(seed + episodes)
            episodes += 1
            samples.append(rss_mib())
            while not ex.done and done_steps < steps:
                ex.graph()
                ex.candidate_rewards()
                n = ex.execute(0)
                done_steps += n
                bar.update(n)
    warm = samples[1:] if len(samples) > 2 else samples
    return {"steps": done_steps, "episodes": episodes, "rss_mib_at_episode_start": [round(s, 1) for s in samples],
            "growth_mib_after_first_episode": round(warm[-1] - warm[0], 2)}


def run_env(args) -> dict:
    """The env benchmark over map sizes."""
    out = {"python": platform.python_version(), "machine": platform.machine(), "cpu_count": os.cpu_count(),
           "threads": 1, "seconds_per_measure": args.seconds, "sizes": {}}
    for size in tqdm(args.sizes, desc="map sizes"):
        res = {"steps": bench_steps(size, args.seconds)}
        for mode in ("predict", "simulate"):
            res[f"decisions_{mode}"] = bench_decisions(size, mode, args.seconds)
        res["peak_rss_mib_so_far"] = round(peak_rss_mib(), 1)
        out["sizes"][str(int(size))] = res
        d = res["decisions_predict"]
        print(f"{size:>5g} m: {res['steps']['steps_per_s']:7.1f} low-level steps/s | decisions/s predict "
              f"{d['decisions_per_s']:6.2f}, simulate {res['decisions_simulate']['decisions_per_s']:6.2f} | "
              f"graph build {d['phases_mean_ms'].get('graph_build', float('nan')):.3f} ms | "
              f"peak RSS {res['peak_rss_mib_so_far']:.0f} MiB", flush=True)
        print("        phase mean ms (predict):", json.dumps(d["phases_mean_ms"]), flush=True)
    if args.memory_steps:
        out["memory"] = bench_memory(args.sizes[0], args.memory_steps)
        print(f"memory over {args.memory_steps} steps ({args.sizes[0]:g} m): RSS at episode starts "
              f"{out['memory']['rss_mib_at_episode_start']} MiB; growth after the first episode "
              f"{out['memory']['growth_mib_after_first_episode']} MiB")
    return out


def run_reward(args) -> dict:
    """Agreement of ``predict`` with ``simulate`` over visited states, and their speed."""
    from scipy.stats import spearmanr

    ex = Explorer(_cfg(args.size, "predict"))
    rng = np.random.default_rng(0)
    rhos, top1, pooled_p, pooled_s, t = [], [], [], [], {"predict": 0.0, "simulate": 0.0}
    states, episodes = 0, 0
    with tqdm(total=args.states, desc="states", unit="state") as bar:
        while states < args.states:
            ex.reset(1000 + episodes)
            episodes += 1
            while not ex.done and states < args.states:
                ex.graph()
                res = {}
                for mode in ("predict", "simulate"):
                    t0 = time.perf_counter()
                    res[mode] = ex.candidate_rewards(mode)
                    t[mode] += time.perf_counter() - t0
                p, s = res["predict"].raw, res["simulate"].raw
                if len(p) >= 3:
                    rhos.append(spearmanr(p, s).statistic)
                if len(p) >= 2:
                    top1.append(int(np.argmax(p) == np.argmax(s)))
                pooled_p.extend(res["predict"].normalised)
                pooled_s.extend(res["simulate"].normalised)
                states += 1
                bar.update(1)
                ex.execute(int(rng.integers(len(p))))
    rhos = np.array([r for r in rhos if np.isfinite(r)])
    out = {"map_size": args.size, "states": states, "episodes": episodes, "states_with_3plus_candidates": len(rhos),
           "spearman_mean": float(rhos.mean()), "spearman_median": float(np.median(rhos)),
           "spearman_pooled_normalised": float(spearmanr(pooled_p, pooled_s).statistic),
           "argmax_agreement": float(np.mean(top1)),
           "predict_ms_per_state": 1e3 * t["predict"] / states, "simulate_ms_per_state": 1e3 * t["simulate"] / states,
           "speedup": t["simulate"] / t["predict"]}
    print(json.dumps(out, indent=2))
    return out


def run_decisions(args) -> dict:
    """Decision quality (explore_rl.evaluation.decisions) of baselines and policy files on seeds 3000+."""
    from explore_rl.evaluation.decisions import decision_quality
    from explore_rl.planners import make_planner

    seeds = range(3000, 3000 + args.seeds)
    planners = [(name, lambda name=name: make_planner(name)) for name in args.planners]
    for path in args.policies:
        from explore_rl.algos.policy import policy_planner

        name = (Path(path).parent.name or str(path)) + (" (sampled)" if args.sample else "")
        planners.append((name, lambda path=path: policy_planner(path, sample=args.sample)))
    out = {"map_size": args.size, "seeds": [seeds.start, seeds.stop - 1], "planners": {}}
    print(f"{'planner':>24s} {'decisions':>9s} {'reward':>7s} {'regret':>7s} {'nearest':>8s} {'best':>6s} "
          f"{'best|loop':>9s}")
    for name, build in tqdm(planners, desc="planners"):
        q = decision_quality(build(), seeds, args.size)
        out["planners"][name] = q.row()
        print(f"{name:>24s} {q.decisions:9d} {q.mean_reward:7.3f} {q.mean_regret:7.3f} {q.nearest_rate:8.1%} "
              f"{q.best_rate:6.1%} {q.loop_closure_best_rate:9.1%}", flush=True)
    return out


def main(argv: list[str] | None = None) -> None:
    """Entry point."""
    ap = argparse.ArgumentParser(prog="python -m explore_rl.bench", description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="what", required=True)
    e = sub.add_parser("env", help="speed per map size, time per phase, memory")
    e.add_argument("--sizes", type=float, nargs="+", default=[40, 60, 80, 100], help="map sizes [m]")
    e.add_argument("--seconds", type=float, default=20.0, help="wall time per measurement")
    e.add_argument("--memory-steps", type=int, default=2000, help="0 to skip the memory run")
    r = sub.add_parser("reward", help="predict vs simulate agreement and speed")
    r.add_argument("--states", type=int, default=200, help="visited states to score")
    r.add_argument("--size", type=float, default=40, help="map size [m]")
    d = sub.add_parser("decisions", help="choices scored by the training reward along each planner's trajectories")
    d.add_argument("--planners", nargs="*", default=["nearest_frontier", "random", "em", "oracle_greedy"],
                   help="baseline planners to score (default: all four; give the flag alone for none)")
    d.add_argument("--policies", nargs="*", default=[], help="policy files (policy.pt)")
    d.add_argument("--sample", action="store_true", help="actor-critic policies draw from π instead of argmax")
    d.add_argument("--seeds", type=int, default=20, help="episodes per planner (world seeds 3000, 3001, ...)")
    d.add_argument("--size", type=float, default=40, help="map size [m]")
    for p in (e, r, d):
        p.add_argument("--out", type=Path, default=Path("bench_results"), help="folder for the JSON results")
    args = ap.parse_args(argv)
    if any(s <= 0 for s in getattr(args, "sizes", [args.__dict__.get("size", 1)])) or getattr(args, "states", 1) < 1:
        ap.error("map sizes must be > 0 and --states >= 1")
    if getattr(args, "seeds", 1) < 1 or any(not Path(p).is_file() for p in getattr(args, "policies", [])):
        ap.error("--seeds must be >= 1 and every --policies entry an existing file")
    res = {"env": run_env, "reward": run_reward, "decisions": run_decisions}[args.what](args)
    args.out.mkdir(parents=True, exist_ok=True)
    path = args.out / f"{args.what}.json"
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(res, indent=2))
    os.replace(tmp, path)
    print(f"saved {path}", file=sys.stderr)


if __name__ == "__main__":
    main()
