"""Pose2 helpers (vectorised numpy) and the padded map grid shared by the occupancy and virtual maps."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

TWO_PI = 2.0 * math.pi


def wrap_angle(a):
    """Wrap angles to [-π, π)."""
    return (np.asarray(a) + math.pi) % TWO_PI - math.pi


def compose(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Pose2 composition a ∘ b for (..., 3) arrays of (x, y, θ)."""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    c, s = np.cos(a[..., 2]), np.sin(a[..., 2])
    x = a[..., 0] + c * b[..., 0] - s * b[..., 1]
    y = a[..., 1] + s * b[..., 0] + c * b[..., 1]
    return np.stack([x, y, wrap_angle(a[..., 2] + b[..., 2])], axis=-1)


def transform_from(pose: np.ndarray, local_points: np.ndarray) -> np.ndarray:
    """Map points given in the frame of ``pose`` to the world frame."""
    c, s = math.cos(pose[2]), math.sin(pose[2])
    lp = np.asarray(local_points, dtype=float)
    return np.stack([pose[0] + c * lp[..., 0] - s * lp[..., 1], pose[1] + s * lp[..., 0] + c * lp[..., 1]], -1)


def bearing_range(poses: np.ndarray, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Noise-free bearing (robot frame, in (-π, π]) and range from poses (..., 3) to points (..., 2)."""
    dx = points[..., 0] - poses[..., 0]
    dy = points[..., 1] - poses[..., 1]
    bearing = wrap_angle(np.arctan2(dy, dx) - poses[..., 2])
    return bearing, np.hypot(dx, dy)


def adjoint_inverse(odom: np.ndarray) -> np.ndarray:
    """AdjointMap of the inverse of Pose2 ``odom`` (3×3); gtsam's Between Jacobian is its negative."""
    x, y, t = odom
    c, s = math.cos(t), math.sin(t)
    ix, iy = -(c * x + s * y), -(-s * x + c * y)  # translation of odom⁻¹ (rotation -t)
    return np.array([[c, s, iy], [-s, c, -ix], [0.0, 0.0, 1.0]])


@dataclass(frozen=True)
class Grid:
    """The padded square grid at ``resolution``: row goes with y, col with x, flat = row*cols + col."""

    min_xy: float
    max_xy: float
    resolution: float
    padding: float

    @classmethod
    def for_map(cls, map_size: float, padding: float, resolution: float) -> Grid:
        half = map_size / 2.0
        return cls(-half - padding, half + padding, resolution, padding)

    @property
    def cols(self) -> int:
        return int(math.floor((self.max_xy - self.min_xy) / self.resolution + 1e-9))

    @property
    def rows(self) -> int:
        return self.cols

    @property
    def size(self) -> int:
        return self.rows * self.cols

    def centres(self) -> np.ndarray:
        """(rows*cols, 2) cell centres in flat order."""
        c = (np.arange(self.cols) + 0.5) * self.resolution + self.min_xy
        xx, yy = np.meshgrid(c, c)  # yy varies with row
        return np.stack([xx.ravel(), yy.ravel()], axis=-1)

    def cell_of(self, points: np.ndarray) -> np.ndarray:
        """Flat cell index of each point (floor), clipped to the grid."""
        p = np.asarray(points, dtype=float)
        col = np.clip(np.floor((p[..., 0] - self.min_xy) / self.resolution), 0, self.cols - 1).astype(np.int64)
        row = np.clip(np.floor((p[..., 1] - self.min_xy) / self.resolution), 0, self.rows - 1).astype(np.int64)
        return row * self.cols + col

    def inner_mask(self) -> np.ndarray:
        """Flat bool mask of cells whose centre lies in the true (unpadded) map."""
        c = self.centres()
        lo, hi = self.min_xy + self.padding, self.max_xy - self.padding
        return (c[:, 0] >= lo) & (c[:, 0] <= hi) & (c[:, 1] >= lo) & (c[:, 1] <= hi)

    def neighbour_offsets(self, radius: float) -> np.ndarray:
        """(K, 2) (drow, dcol) offsets covering every cell whose centre can be within ``radius`` of a
        point anywhere in the centre cell."""
        k = int(math.ceil(radius / self.resolution + 0.5))
        d = np.arange(-k, k + 1)
        dr, dc = np.meshgrid(d, d, indexing="ij")
        return np.stack([dr.ravel(), dc.ravel()], axis=-1)

    def cells_near(self, points: np.ndarray, radius: float) -> tuple[np.ndarray, np.ndarray]:
        """All (point index, flat cell) pairs with the cell centre strictly within ``radius`` of the point,
        in point order. Vectorised over points × a fixed window of offsets."""
        p = np.asarray(points, dtype=float).reshape(-1, 2)
        if len(p) == 0:
            return np.zeros(0, np.int64), np.zeros(0, np.int64)
        col = np.floor((p[:, 0] - self.min_xy) / self.resolution).astype(np.int64)
        row = np.floor((p[:, 1] - self.min_xy) / self.resolution).astype(np.int64)
        off = self.neighbour_offsets(radius)
        r = row[:, None] + off[None, :, 0]
        c = col[:, None] + off[None, :, 1]
        cx = (c + 0.5) * self.resolution + self.min_xy
        cy = (r + 0.5) * self.resolution + self.min_xy
        d2 = (cx - p[:, :1]) ** 2 + (cy - p[:, 1:]) ** 2
        ok = (d2 < radius * radius) & (r >= 0) & (r < self.rows) & (c >= 0) & (c < self.cols)
        pi, ki = np.nonzero(ok)
        return pi, r[pi, ki] * self.cols + c[pi, ki]
