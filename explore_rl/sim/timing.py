"""A tiny process-wide phase timer: ``with phase("slam_update"): ...`` accumulates wall time per phase.
Always on (a perf_counter pair per phase is negligible); the benchmark reads and resets it."""

from __future__ import annotations

import time
from collections import defaultdict
from contextlib import contextmanager

_TOTAL: dict[str, float] = defaultdict(float)
_COUNT: dict[str, int] = defaultdict(int)


@contextmanager
def phase(name: str):
    """Accumulate the wall time of the block under ``name``."""
    t0 = time.perf_counter()
    try:
        yield
    finally:
        _TOTAL[name] += time.perf_counter() - t0
        _COUNT[name] += 1


def snapshot() -> dict[str, dict[str, float]]:
    """{phase: {"total_s", "calls", "mean_ms"}} since the last reset."""
    return {k: {"total_s": _TOTAL[k], "calls": _COUNT[k], "mean_ms": 1e3 * _TOTAL[k] / max(_COUNT[k], 1)}
            for k in sorted(_TOTAL)}


def reset() -> None:
    """Forget all accumulated times."""
    _TOTAL.clear()
    _COUNT.clear()
