"""MC-dropout exploration (SPEC §7.1): dropout before the output head whose rate follows a schedule.

Active only while acting (``ExplorationType.RANDOM``, as in collectors) with the scheduled rate p; in
a loss forward (``MEAN``, when the loss is set to that mode) with ``p_train`` (the reference trains with
0.5); off under ``DETERMINISTIC`` or no exploration type (evaluation, greedy). The schedule lives in
buffers, so it is checkpointed and shipped to collector workers with the weights.
"""

from __future__ import annotations

import torch
from torch import nn
from torchrl.envs.utils import ExplorationType, exploration_type


class MCDropout(nn.Module):
    """p = p_init for ``hold_steps`` decisions, then linear to ``p_end`` over ``annealing_steps``."""

    def __init__(self, p_init: float = 0.9, p_end: float = 0.0, annealing_steps: int = 1_000_000,
                 hold_steps: int = 5_000, p_train: float = 0.0):
        super().__init__()
        for name, v in (("p_init", p_init), ("p_end", p_end), ("p_train", p_train)):
            if not 0.0 <= v < 1.0:
                raise ValueError(f"exploration.{name} must be in [0, 1) (got {v!r})")
        if annealing_steps < 1 or hold_steps < 0:
            raise ValueError("exploration.annealing_steps must be >= 1 and exploration.hold_steps >= 0")
        self.annealing_steps, self.hold_steps = int(annealing_steps), int(hold_steps)
        self.register_buffer("p_init", torch.tensor(float(p_init)))
        self.register_buffer("p_end", torch.tensor(float(p_end)))
        self.register_buffer("p_train", torch.tensor(float(p_train)))
        self.register_buffer("p", torch.tensor(float(p_init)))
        self.register_buffer("seen", torch.tensor(0, dtype=torch.int64))

    @torch.no_grad()
    def step(self, frames: int = 1) -> None:
        """Advance the schedule by ``frames`` decisions."""
        self.seen += int(frames)
        t = max(0, int(self.seen) - self.hold_steps)
        frac = min(1.0, t / self.annealing_steps)
        self.p.copy_(self.p_init + (self.p_end - self.p_init) * frac)

    def rate(self) -> torch.Tensor | None:
        """The dropout rate in force for the current exploration type (None = off)."""
        et = exploration_type()
        if et == ExplorationType.RANDOM:
            return self.p
        if et == ExplorationType.MEAN:
            return self.p_train
        return None

    def forward(self, h: torch.Tensor) -> torch.Tensor:
        p = self.rate()
        if p is None or float(p) <= 0.0:
            return h
        keep = 1.0 - p
        return h * (torch.rand_like(h) < keep).to(h.dtype) / keep
