"""The exploration graph (SPEC §4.2-4.4) as numpy arrays: nodes [landmarks | poses | frontiers],
edges from the 2-key factors plus robot/landmark-to-frontier links, and five node features."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .frontiers import Candidates
from .geometry import TWO_PI

FEATURES = ("uncertainty", "distance", "angle", "occupancy", "indicator")


@dataclass
class ExplorationGraph:
    """Node features (N, 5), directed edges (2, E) with weights (E,), and the node id of each frontier."""

    x: np.ndarray
    edge_index: np.ndarray
    edge_weight: np.ndarray
    frontier_nodes: np.ndarray
    num_landmarks: int
    num_poses: int

    @property
    def num_nodes(self) -> int:
        return len(self.x)


def node_angles(points: np.ndarray, robot: np.ndarray, convention: str) -> np.ndarray:
    """Angle feature: ``reference`` = bearing relative to the heading in [0, 2π); ``paper`` = global
    atan2 in (-π, π]. The current pose itself gives atan2(0, 0) = 0 (the reference leaks -heading)."""
    g = np.arctan2(points[:, 1] - robot[1], points[:, 0] - robot[0])
    if convention == "paper":
        return g
    return (np.mod(g, TWO_PI) - np.mod(robot[2], TWO_PI)) % TWO_PI


def build_graph(poses: np.ndarray, pose_cov: np.ndarray, landmarks: np.ndarray, landmark_keys: np.ndarray,
                landmark_cov: np.ndarray, odometry: np.ndarray, meas_pose: np.ndarray, meas_key: np.ndarray,
                meas_range: np.ndarray, cands: Candidates, frontier_trace: np.ndarray,
                occupancy_at: callable, angle_convention: str) -> ExplorationGraph:
    """Assemble the graph from SLAM estimates/marginals and the candidates (no ground truth)."""
    nl, nt, nf = len(landmarks), len(poses), len(cands)
    k = nl + nt
    robot = poses[-1]
    pos = np.concatenate([landmarks.reshape(-1, 2), poses[:, :2], cands.positions.reshape(-1, 2)])
    x = np.empty((k + nf, 5), np.float32)
    x[:nl, 0] = np.trace(landmark_cov, axis1=1, axis2=2) if nl else 0.0
    x[nl:k, 0] = np.trace(pose_cov, axis1=1, axis2=2)
    x[k:, 0] = frontier_trace
    x[:, 1] = np.hypot(pos[:, 0] - robot[0], pos[:, 1] - robot[1])
    x[:, 2] = node_angles(pos, robot, angle_convention)
    x[:, 3] = occupancy_at(pos)
    x[:, 4] = -1.0
    x[k - 1, 4] = 0.0
    x[k:, 4] = 1.0
    # edges: odometry chain, measurements, frontier links
    chain_src = nl + np.arange(nt - 1)
    chain_w = np.hypot(odometry[:, 0], odometry[:, 1]) + 0.001 if nt > 1 else np.zeros(0)
    meas_src = nl + meas_pose
    meas_dst = np.searchsorted(landmark_keys, meas_key)
    f_src, f_dst = [], []
    for j, assoc in enumerate(cands.associations):
        for a in assoc:
            f_src.append(k - 1 if a == 0 else a - 1)
            f_dst.append(k + j)
    f_src = np.asarray(f_src, np.int64)
    f_dst = np.asarray(f_dst, np.int64)
    f_w = np.hypot(*(pos[f_src] - pos[f_dst]).T) if len(f_src) else np.zeros(0)
    src = np.concatenate([chain_src, meas_src, f_src]).astype(np.int64)
    dst = np.concatenate([chain_src + 1, meas_dst, f_dst]).astype(np.int64)
    w = np.concatenate([chain_w, meas_range, f_w]).astype(np.float32)
    edge_index = np.stack([np.concatenate([src, dst]), np.concatenate([dst, src])])
    return ExplorationGraph(x, edge_index, np.concatenate([w, w]), k + np.arange(nf, dtype=np.int64), nl, nt)
