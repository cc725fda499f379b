"""TRTP candidate paths: from the lane pieces an agent occupies to every piece it can reach within the horizon.

Start pieces are the pieces the agent occupies now (within half a lane width plus a tolerance laterally, heading
within a tolerance), or the nearest heading-compatible piece when it occupies none. End pieces (target regions) are
the pieces reachable through successors whose extent overlaps the travel-distance range ``[d_min, d_max]`` the
agent's speed and plausible acceleration/braking allow in the horizon (start pieces included: staying, stopping).
One path per end piece: the shortest piece chain from the best-matching start piece that reaches it, expressed as
poses in the agent's frame, resampled along arc length from the agent's foot point to the end piece's end.
Optionally (``lane_changes > 0``, not in the paper) a path may also step sideways onto an adjacent same-direction
lane outside junctions; such a path jumps laterally where the change adds the least distance.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np
from pydantic import Field

from riskplan.config import StrictModel
from riskplan.geometry import world_to_frame
from riskplan.maps.lane_graph import LaneGraph
from riskplan.maps.lane_pieces import LanePieces, PieceMatch, lane_pieces
from riskplan.maps.reach import reach_trees


class PathConfig(StrictModel):
    """How lanes are cut and how far an agent may travel; the numbers are ours (the paper gives none)."""

    piece_length: float = Field(3.0, gt=0, description="target length (m) of a lane piece")
    piece_points: int = Field(5, ge=2, description="poses per piece, equally spaced along it")
    horizon: float = Field(6.0, gt=0, description="prediction horizon T (s)")
    a_max: float = Field(2.0, ge=0, description="plausible acceleration (m/s^2) for the farthest reach")
    b_max: float = Field(4.0, gt=0, description="plausible braking (m/s^2) for the nearest reach")
    v_max: float = Field(25.0, gt=0, description="speed cap (m/s) while accelerating")
    heading_tolerance: float = Field(45.0, gt=0, le=180, description="degrees between agent and lane heading")
    lateral_tolerance: float = Field(0.5, ge=0, description="metres beyond half the lane width still on the lane")
    fallback_radius: float = Field(5.0, ge=0, description="search radius (m) for the nearest piece if none is occupied")
    lane_changes: int = Field(0, ge=0, description="lane changes a path may make (0: successors only, as the paper)")
    path_points: int = Field(20, ge=2, description="poses per path after resampling")
    max_paths: int = Field(128, ge=1, description="safety cap; paths ending nearest the constant-speed reach are kept")


def travel_range(speed: float, cfg: PathConfig) -> tuple[float, float]:
    """``(d_min, d_max)``: distance covered in the horizon braking at ``b_max`` (0 if it can stop) and accelerating
    at ``a_max`` up to ``v_max`` (a faster agent keeps its speed)."""
    v, T = max(float(speed), 0.0), cfg.horizon
    d_min = 0.0 if v <= cfg.b_max * T else v * T - 0.5 * cfg.b_max * T * T
    if v >= cfg.v_max or cfg.a_max == 0.0:
        d_max = v * T
    else:
        t_acc = min(T, (cfg.v_max - v) / cfg.a_max)
        d_max = v * t_acc + 0.5 * cfg.a_max * t_acc * t_acc + cfg.v_max * (T - t_acc)
    return d_min, max(d_max, d_min)


@dataclass
class PathSet:
    """Candidate paths of one agent: ``poses [K, L, 3]`` in the frame of ``origin`` (the agent's world pose),
    ``lengths [K]`` (m along the pieces from the agent's foot point; lane-change jumps not counted), the start and
    end piece of each, and where each ends in the search trees it came from (``end_node`` into ``tree_piece`` /
    ``tree_parent``, which the agents of one ``generate_paths_many`` call share), giving its piece chain."""

    origin: np.ndarray
    poses: np.ndarray
    lengths: np.ndarray
    start_piece: np.ndarray
    end_piece: np.ndarray
    d_min: float = 0.0
    d_max: float = 0.0
    end_node: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int))
    tree_piece: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int))
    tree_parent: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int))

    def __len__(self) -> int:
        return int(self.poses.shape[0])

    @property
    def chains(self) -> list[list[int]]:
        """Each path's piece chain, start piece first (walked up its search tree)."""
        out = []
        for node in self.end_node.tolist():
            chain = []
            while node >= 0:
                chain.append(int(self.tree_piece[node]))
                node = int(self.tree_parent[node])
            out.append(chain[::-1])
        return out


def start_pieces(pieces: LanePieces, x: float, y: float, yaw: float, cfg: PathConfig) -> PieceMatch:
    """Pieces the agent at (x, y, yaw) occupies, best match first (lateral distance + 2 x heading error); if none,
    the nearest heading-compatible piece within ``fallback_radius``; possibly empty."""
    return start_pieces_many(pieces, np.array([[x, y, yaw]], dtype=float), cfg)[0]


def start_pieces_many(pieces: LanePieces, poses: np.ndarray, cfg: PathConfig) -> tuple[PieceMatch, np.ndarray]:
    """``start_pieces`` of every agent at world ``poses [N, 3]`` in one pass: the matches grouped by agent in
    order, and the agent index of each."""
    tol = np.deg2rad(cfg.heading_tolerance)
    radius = max(pieces.max_half_width + cfg.lateral_tolerance, cfg.fallback_radius)
    near, agent = pieces.near_many(poses[:, :2], radius, poses[:, 2])
    compatible = near.heading_error <= tol
    occupied = compatible & near.inside & (near.distance <= pieces.half_width[near.piece] + cfg.lateral_tolerance)
    has_occupied = np.zeros(len(poses), dtype=bool)
    has_occupied[agent[occupied]] = True
    # Agents occupying nothing: their nearest compatible piece within the fallback radius (first one on ties).
    fallback = np.flatnonzero(compatible & (near.distance <= cfg.fallback_radius) & ~has_occupied[agent])
    fallback = fallback[np.lexsort((fallback, near.distance[fallback], agent[fallback]))]
    fallback = fallback[np.r_[True, agent[fallback][1:] != agent[fallback][:-1]]] if len(fallback) else fallback
    keep = occupied.copy()
    keep[fallback] = True
    match, agent = near.select(keep), agent[keep]
    order = np.lexsort((match.piece, match.distance + 2.0 * match.heading_error, agent))
    match, agent = match.select(order), agent[order]
    match.s_local = np.clip(match.s_local, 0.0, pieces.length[match.piece])
    return match, agent


def _resample(pieces: LanePieces, regions: "_Regions", points: int) -> np.ndarray:
    """World poses ``[K, points, 3]`` (yaw not wrapped) at equal arc-length steps from the foot point (0) to each
    region's end ``end_dist[k]``, along its chain up the search tree from ``end_node[k]``."""
    s = regions.end_dist[:, None] * np.linspace(0.0, 1.0, points)[None, :]  # [K, L]
    node = _holders(regions.node_parent, regions.node_dist, regions.end_node, s + 1e-9, regions.max_depth)
    piece = regions.node_piece[node]
    m = pieces.piece_points - 1
    u = np.clip((s - regions.node_dist[node]) / np.maximum(pieces.length[piece], 1e-9) * m, 0.0, m)
    i0 = np.minimum(u.astype(int), m - 1)
    frac = (u - i0)[..., None]
    # Flat indices: one gather each (``np.take``: several times faster than fancy indexing on rows, the same
    # values). Yaw is left unwrapped (callers change frames).
    start = np.take(pieces.poses.reshape(-1, 3), piece * pieces.piece_points + i0, axis=0)
    return start + frac * np.take(pieces.pose_steps.reshape(-1, 3), piece * m + i0, axis=0)


def _holders(parent: np.ndarray, dist: np.ndarray, ends: np.ndarray, s: np.ndarray, max_depth: int) -> np.ndarray:
    """Per row k of ``s [K, L]``: the deepest node on the chain from the root to ``ends[k]`` (at most ``max_depth``
    nodes) whose piece starts at or before each ``s`` (distances grow along a chain; a root starts at or before 0).
    Binary lifting: climb by 2^j ancestors while the node reached still starts beyond ``s``: log2(depth) steps."""
    up = np.where(parent >= 0, parent, np.arange(len(parent)))  # a root is its own parent: climbing stops there
    jumps = [up]
    while 2 ** len(jumps) < max_depth:
        jumps.append(jumps[-1][jumps[-1]])
    node = np.broadcast_to(ends[:, None], s.shape)
    climb = node
    for jump in reversed(jumps):  # ``climb`` starts beyond s (or is the end node): stop at the shallowest such
        nxt = jump.take(climb)  # take: fancy indexing is slower, on the broadcast first ``climb`` most of all
        climb = np.where(dist.take(nxt) > s, nxt, climb)
    return np.where(dist.take(node) > s, up.take(climb), node)


def _empty_paths(origin: np.ndarray, d_min: float, d_max: float, points: int) -> PathSet:
    z = np.zeros(0, dtype=int)
    return PathSet(origin, np.zeros((0, points, 3)), np.zeros(0), z, z, d_min, d_max)


def generate_paths(lane_graph: LaneGraph, pose: np.ndarray, speed: float, cfg: PathConfig) -> PathSet:
    """Candidate paths of an agent at world ``pose`` (x, y, yaw) driving at ``speed`` (m/s); possibly none."""
    return generate_paths_many(lane_graph, np.asarray(pose, dtype=float)[None, :3], [speed], cfg)[0]


def generate_paths_many(
    lane_graph: LaneGraph, poses: np.ndarray, speeds: Sequence[float], cfg: PathConfig
) -> list[PathSet]:
    """``generate_paths`` of N agents at world ``poses [N, 3]`` with ``speeds [N]`` in one pass: piece look-up,
    search trees (cached per start piece, ``reach.ReachTrees``), region order, resampling and frames, since numpy
    call overheads dominate the per-agent work."""
    if len(poses) == 0:
        return []
    pieces = lane_pieces(lane_graph, cfg.piece_length, cfg.piece_points)
    poses = np.asarray(poses, dtype=float)[:, :3]
    starts, agent = start_pieces_many(pieces, poses, cfg)
    ranges = np.array([travel_range(v, cfg) for v in speeds], dtype=float).reshape(-1, 2)
    regions = _regions(pieces, starts, agent, np.asarray(speeds, dtype=float), ranges, cfg)
    if len(regions.end_node):  # one resampling and frame change over every agent's paths
        local = world_to_frame(_resample(pieces, regions, cfg.path_points), poses[regions.end_agent, None, :])
    start_piece = regions.node_piece[regions.end_root]
    end_piece = regions.node_piece[regions.end_node]
    out = []
    split = np.searchsorted(regions.end_agent, np.arange(len(poses) + 1)).tolist()
    for i, (pose, (d_min, d_max)) in enumerate(zip(poses, ranges.tolist())):
        lo, hi = split[i], split[i + 1]
        if hi == lo:
            out.append(_empty_paths(pose, d_min, d_max, cfg.path_points))
            continue
        out.append(PathSet(
            origin=pose,
            poses=local[lo:hi],
            lengths=regions.end_dist[lo:hi],
            start_piece=start_piece[lo:hi],
            end_piece=end_piece[lo:hi],
            d_min=d_min,
            d_max=d_max,
            end_node=regions.end_node[lo:hi],
            tree_piece=regions.node_piece,
            tree_parent=regions.node_parent,
        ))  # fmt: skip
    return out


class _Regions(NamedTuple):
    """Every agent's search trees, concatenated (node ids global; distances from the agent's foot point), and
    its paths grouped by agent in order: end node, root node of its tree, agent and length of each."""

    node_piece: np.ndarray
    node_parent: np.ndarray
    node_dist: np.ndarray
    end_node: np.ndarray
    end_root: np.ndarray
    end_agent: np.ndarray
    end_dist: np.ndarray
    max_depth: int  # nodes on the longest chain


def _regions(
    pieces: LanePieces, starts: PieceMatch, start_agent: np.ndarray, speeds: np.ndarray, travel: np.ndarray,
    cfg: PathConfig,
) -> _Regions:
    """The target regions of each agent from its start pieces (``starts``, best first per agent; possibly none).

    Per start piece, its cached search tree (successors, up to ``lane_changes`` changes to an adjacent lane; fewest
    changes first, then shortest distance) shifted by the foot point and cut at ``d_max``; the end nodes are the
    first node, in start order, of every piece whose extent overlaps ``(d_min, d_max)`` (a start piece ending right
    at the foot point still counts when stopping is possible: staying)."""
    trees = reach_trees(pieces, cfg.lane_changes)
    d_max_of_start = travel[start_agent, 1]
    used = [trees.get(p, reach) for p, reach in zip(starts.piece.tolist(), (d_max_of_start + starts.s_local).tolist())]
    sizes = np.array([len(t) for t in used], dtype=int)
    if not len(used):
        z = np.zeros(0, dtype=int)
        return _Regions(z, z, np.zeros(0), z, z, z, np.zeros(0), 0)
    node_root = np.repeat(np.cumsum(sizes) - sizes, sizes)  # global id of each node's tree root
    node_piece = np.concatenate([t.piece for t in used])
    local_parent = np.concatenate([t.parent for t in used])
    node_parent = np.where(local_parent >= 0, local_parent + node_root, -1)
    node_dist = np.concatenate([t.dist for t in used]) - np.repeat(starts.s_local, sizes)
    node_agent = np.repeat(start_agent, sizes)
    d_min, d_max = travel[node_agent, 0], travel[node_agent, 1]
    d_end = node_dist + pieces.length[node_piece]
    region = (node_dist < d_max) & ((d_end > d_min) | ((local_parent < 0) & (d_end >= d_min)))
    candidate = np.flatnonzero(region)
    _, first = np.unique(node_agent[candidate] * len(pieces) + node_piece[candidate], return_index=True)
    ends = candidate[first]
    owner = node_agent[ends]
    end_dist = d_end[ends]
    # Deterministic order per agent: regions nearest the constant-speed reach first, then by piece index; at most
    # max_paths of them.
    reach = np.maximum(speeds[owner], 0.0) * cfg.horizon
    mid = 0.5 * (node_dist[ends] + end_dist)
    order = np.lexsort((node_piece[ends], np.abs(mid - reach), owner))
    rank = np.arange(len(order)) - np.searchsorted(owner[order], owner[order])
    order = order[rank < cfg.max_paths]
    ends = ends[order]
    max_depth = int(np.concatenate([t.depth for t in used])[ends].max(initial=0))
    return _Regions(node_piece, node_parent, node_dist, ends, node_root[ends], owner[order], end_dist[order], max_depth)


def path_containing(lane_graph: LaneGraph, paths: PathSet, pose_world: np.ndarray, cfg: PathConfig) -> int:
    """Index of the path whose end piece holds ``pose_world`` (x, y[, yaw]): within the piece's extent along its
    lane and half the lane width laterally; among several, heading-compatible ones first, then the nearest;
    -1 if none does."""
    if len(paths) == 0:
        return -1
    pieces = lane_pieces(lane_graph, cfg.piece_length, cfg.piece_points)
    x, y = float(pose_world[0]), float(pose_world[1])
    yaw = float(pose_world[2]) if len(pose_world) > 2 else None
    near = pieces.near(x, y, pieces.max_half_width, yaw)
    holds = near.inside & (near.distance <= pieces.half_width[near.piece])
    near = near.select(holds)
    if len(near) == 0:
        return -1
    path_of_end = {int(p): k for k, p in enumerate(paths.end_piece.tolist())}
    is_end = np.array([int(p) in path_of_end for p in near.piece], dtype=bool)
    near = near.select(is_end)
    if len(near) == 0:
        return -1
    incompatible = near.heading_error > np.deg2rad(cfg.heading_tolerance)
    best = np.lexsort((near.piece, near.distance, incompatible))[0]
    return path_of_end[int(near.piece[best])]
