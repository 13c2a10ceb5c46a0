"""The paper's test protocol (SPEC §8.1): seeded trials, identical worlds and start poses across methods,
each run to done or the step horizon, per-step metrics and per-decision timings recorded.

Trials run in worker processes; each finished trial is written atomically to ``trials/`` in the run
directory, so an interrupted run keeps its finished trials and a rerun skips them. A trial's records
depend only on (method, map size, seed), never on the number of workers (timings aside).
"""

from __future__ import annotations

import hashlib
import json
import multiprocessing as mp
import os
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import asdict, dataclass, field
from pathlib import Path

from tqdm import tqdm

from explore_rl.planners import make_planner
from explore_rl.sim.config import ConfigError, ExplorerConfig
from explore_rl.sim.explorer import Explorer

HORIZONS = {40: 400, 60: 1200, 80: 2400, 100: 4500}  # env steps per trial (SPEC §8.1 plot_max_step)
STEP_METRICS = ("landmark_error", "max_localisation_uncertainty", "map_entropy", "binary_map_entropy",
                "explored", "distance")


def horizon_for(map_size: float, horizon: int | None = None) -> int:
    """The step horizon: given, or the paper's for 40/60/80/100 m maps."""
    if horizon is not None:
        if not isinstance(horizon, int) or horizon < 5:
            raise ConfigError(f"env.horizon must be an integer >= 5 (got {horizon!r})")
        return horizon
    if map_size not in HORIZONS:
        raise ConfigError(f"env.horizon must be set for map sizes other than {sorted(HORIZONS)} (got {map_size!r})")
    return HORIZONS[int(map_size)]


@dataclass(frozen=True)
class TrialSpec:
    """One trial: a method on one seeded world."""

    method: str
    map_size: float
    seed: int
    horizon: int
    planner_options: dict = field(default_factory=dict)
    explorer: dict = field(default_factory=dict)
    planner: str = ""  # the planner kind; empty = ``method`` (a policy's method is its own name)

    @property
    def key(self) -> str:
        return f"{self.method}__{self.map_size:g}m__seed{self.seed}"


def explorer_config(spec: TrialSpec) -> ExplorerConfig:
    """The trial's simulator config: user overrides + map size, horizon, per-step metrics, no reward
    (the oracle computes its own)."""
    d = json.loads(json.dumps(spec.explorer))  # deep copy of plain data
    d.setdefault("world", {})["map_size"] = spec.map_size
    d["max_steps"] = spec.horizon
    d["track_step_metrics"] = True
    d.setdefault("reward", {}).setdefault("mode", "none")
    return ExplorerConfig.from_dict(d)


def run_trial(spec: TrialSpec) -> dict:
    """Run one trial and return its records (plain data, JSON-serialisable)."""
    ex = Explorer(explorer_config(spec)).reset(spec.seed)
    kind = spec.planner or spec.method
    if kind == "policy":
        from explore_rl.algos.policy import policy_planner  # torch only where a policy is evaluated

        opts = spec.planner_options
        planner = policy_planner(opts["checkpoint"], name=spec.method, sample=bool(opts.get("sample", False)))
    else:
        planner = make_planner(kind, **spec.planner_options)
    planner.reset(spec.seed)
    decisions = []
    t_start = time.perf_counter()
    while not ex.done:
        t0 = time.perf_counter()
        g = ex.graph()
        t1 = time.perf_counter()
        choice = planner.choose(ex)
        t2 = time.perf_counter()
        step_before = ex.steps
        n = ex.execute(choice)
        t3 = time.perf_counter()
        decisions.append({"decision": len(decisions), "step": step_before, "candidates": len(g.frontier_nodes),
                          "choice": choice, "env_steps": n, "graph_s": t1 - t0, "decision_s": t2 - t1,
                          "execute_s": t3 - t2})
    steps = [{k: r[k] for k in ("step", *STEP_METRICS)} for r in ex.records]
    return {"spec": asdict(spec), "key": spec.key, "steps": steps, "decisions": decisions,
            "terminated": ex.terminated, "truncated": ex.truncated, "final_step": ex.steps,
            "wall_s": time.perf_counter() - t_start}


def write_json_atomic(path: Path, data) -> None:
    """Write JSON to a temp file in the same folder, then rename."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(data))
    os.replace(tmp, path)


def policy_options(checkpoint: str | os.PathLike, sample: bool = False) -> dict:
    """planner_options of a policy trial: the file, whether to sample, and the file's SHA-256 (so a resumed
    run notices a policy file replaced under the same name and reruns its trials)."""
    path = Path(checkpoint).resolve()
    return {"checkpoint": str(path), "sample": bool(sample), "sha256": hashlib.sha256(path.read_bytes()).hexdigest()}


def finished(trial_dir: Path, spec: TrialSpec) -> bool:
    """A saved trial of exactly this spec exists (same method, seed, horizon, options, overrides)."""
    path = trial_dir / f"{spec.key}.json"
    if not path.exists():
        return False
    try:
        saved = json.loads(path.read_text()).get("spec")
    except (OSError, json.JSONDecodeError):
        return False
    return saved == json.loads(json.dumps(asdict(spec)))


def load_trials(run_dir: Path) -> list[dict]:
    """All finished trials saved under ``run_dir/trials``."""
    return [json.loads(p.read_text()) for p in sorted((Path(run_dir) / "trials").glob("*.json"))]


def run_protocol(specs: list[TrialSpec], run_dir: Path, workers: int | None = None, resume: bool = True,
                 progress: bool = True) -> list[dict]:
    """Run every trial not already saved with the same spec (in parallel), saving each as it finishes; a
    saved trial whose spec differs (e.g. another policy file under the same name) is run again."""
    trial_dir = Path(run_dir) / "trials"
    trial_dir.mkdir(parents=True, exist_ok=True)
    todo = [s for s in specs if not (resume and finished(trial_dir, s))]
    workers = max(1, min(workers or os.cpu_count() or 1, len(todo) or 1))
    bar = tqdm(total=len(specs), initial=len(specs) - len(todo), desc="trials", unit="trial", disable=not progress)
    try:
        if workers == 1:
            for s in todo:
                write_json_atomic(trial_dir / f"{s.key}.json", run_trial(s))
                bar.update(1)
        else:
            # one BLAS/OpenMP thread per worker: the workers already fill the cores, and oversubscribed
            # BLAS threads slow the small per-step linear algebra down several times (set before spawn,
            # so each fresh worker interpreter reads it when it imports numpy)
            for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
                os.environ.setdefault(var, "1")
            with ProcessPoolExecutor(workers, mp_context=mp.get_context("spawn")) as pool:
                futures = {pool.submit(run_trial, s): s for s in todo}
                for f in as_completed(futures):
                    s = futures[f]
                    write_json_atomic(trial_dir / f"{s.key}.json", f.result())
                    bar.update(1)
    finally:
        bar.close()
    keys = {s.key for s in specs}
    return [t for t in load_trials(run_dir) if t["key"] in keys]
