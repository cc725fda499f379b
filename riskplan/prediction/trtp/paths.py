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

import heapq
import itertools
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np
from pydantic import Field

from riskplan.config import StrictModel
from riskplan.data.sample import world_to_frame
from riskplan.maps.lane_graph import LaneGraph, wrap_angle
from riskplan.prediction.trtp.pieces import LanePieces, PieceMatch, lane_pieces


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
    end piece of each and its piece chain (piece indices, start first)."""

    origin: np.ndarray
    poses: np.ndarray
    lengths: np.ndarray
    start_piece: np.ndarray
    end_piece: np.ndarray
    chains: list[list[int]] = field(default_factory=list)
    d_min: float = 0.0
    d_max: float = 0.0

    def __len__(self) -> int:
        return int(self.poses.shape[0])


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


def _search(
    pieces: LanePieces, starts: PieceMatch, d_min: float, d_max: float, lane_changes: int
) -> tuple[list, list, list, list]:
    """Search from each start piece (best first) over piece successors (and up to ``lane_changes`` changes to an
    adjacent lane) up to ``d_max``, fewest lane changes first, then shortest distance.

    Returns the search tree (node piece, parent node, distance from the foot point to the node's piece start) and
    the end nodes: the first node, in start order, of every piece whose extent overlaps ``(d_min, d_max)``."""
    node_piece: list[int] = []
    node_parent: list[int] = []
    node_dist: list[float] = []
    claimed: dict[int, int] = {}
    length, successors = pieces.length_list, pieces.successors
    lateral = pieces.lane_change_successors if lane_changes > 0 else None
    for p0, s0 in zip(starts.piece.tolist(), starts.s_local.tolist()):
        seen: set[tuple[int, int]] = set()
        heap = [(0, -s0, p0, -1)]
        while heap:
            c, d, p, parent = heapq.heappop(heap)
            if (p, c) in seen:
                continue
            seen.add((p, c))
            n = len(node_piece)
            node_piece.append(p)
            node_parent.append(parent)
            node_dist.append(d)
            d_end = d + length[p]
            # A start piece ending right at the foot point still counts when stopping is possible (staying).
            if p not in claimed and d < d_max and (d_end > d_min or (parent < 0 and d_end >= d_min)):
                claimed[p] = n
            if d_end < d_max:
                for q in successors[p]:
                    if (q, c) not in seen:
                        heapq.heappush(heap, (c, d_end, q, n))
                if lateral is not None and c < lane_changes:
                    for q, gap in lateral[p]:
                        if (q, c + 1) not in seen and d_end + gap < d_max:
                            heapq.heappush(heap, (c + 1, d_end + gap, q, n))
    return node_piece, node_parent, node_dist, list(claimed.values())


def _chains(parent: list[int], node_piece: list[int], ends: list[int]) -> tuple[list[list[int]], list[list[int]]]:
    """The node chains and piece chains (root first) of the search-tree nodes ``ends``; a parent always precedes
    its children, so each node's chain extends its parent's."""
    nodes: list[list[int]] = []
    pieces: list[list[int]] = []
    for n, (p, q) in enumerate(zip(parent, node_piece)):
        nodes.append(nodes[p] + [n] if p >= 0 else [n])
        pieces.append(pieces[p] + [q] if p >= 0 else [q])
    return [nodes[n] for n in ends], [pieces[n] for n in ends]


def _resample(pieces: LanePieces, flat: np.ndarray, sizes: list[int], node_piece: np.ndarray,
              node_dist: np.ndarray, total: np.ndarray, points: int) -> np.ndarray:
    """World poses ``[K, points, 3]`` at equal arc-length steps from 0 to ``total[k]`` along each node chain
    (``flat`` node ids, root first, ``sizes[k]`` nodes in chain k)."""
    K = len(sizes)
    s = total[:, None] * np.linspace(0.0, 1.0, points)[None, :]  # [K, L]
    row = np.repeat(np.arange(K), sizes)
    # One sorted key over all chains (row k shifted by k * big): the node holding a sample is the last one of its
    # chain starting at or before it (the root starts at or before 0).
    big = float(total.max() + pieces.length.max()) + 10.0
    key = node_dist[flat] + row * big
    holder = np.searchsorted(key, s + 1e-9 + np.arange(K)[:, None] * big, side="right") - 1
    node = flat[holder]
    piece = node_piece[node]
    m = pieces.piece_points - 1
    u = np.clip((s - node_dist[node]) / np.maximum(pieces.length[piece], 1e-9) * m, 0.0, m)
    i0 = np.minimum(u.astype(int), m - 1)
    frac = (u - i0)[..., None]
    first = piece * pieces.piece_points + i0  # flat pose index: one gather instead of a 2-D fancy index
    flat_poses = pieces.poses.reshape(-1, 3)
    a, b = flat_poses[first], flat_poses[first + 1]
    step = b - a
    step[..., 2] = wrap_angle(step[..., 2])
    out = a + frac * step
    out[..., 2] = wrap_angle(out[..., 2])
    return out


def _empty_paths(origin: np.ndarray, d_min: float, d_max: float, points: int) -> PathSet:
    z = np.zeros(0, dtype=int)
    return PathSet(origin, np.zeros((0, points, 3)), np.zeros(0), z, z, [], d_min, d_max)


def generate_paths(lane_graph: LaneGraph, pose: np.ndarray, speed: float, cfg: PathConfig) -> PathSet:
    """Candidate paths of an agent at world ``pose`` (x, y, yaw) driving at ``speed`` (m/s); possibly none."""
    return generate_paths_many(lane_graph, np.asarray(pose, dtype=float)[None, :3], [speed], cfg)[0]


def generate_paths_many(
    lane_graph: LaneGraph, poses: np.ndarray, speeds: Sequence[float], cfg: PathConfig
) -> list[PathSet]:
    """``generate_paths`` of N agents at world ``poses [N, 3]`` with ``speeds [N]``: the searches run per agent,
    everything else (piece look-up, region order, resampling, frames) once for all agents, since numpy call
    overheads dominate the per-agent work."""
    if len(poses) == 0:
        return []
    pieces = lane_pieces(lane_graph, cfg.piece_length, cfg.piece_points)
    poses = np.asarray(poses, dtype=float)[:, :3]
    starts, agent = start_pieces_many(pieces, poses, cfg)
    bounds = np.searchsorted(agent, np.arange(len(poses) + 1)).tolist()
    ranges = [travel_range(v, cfg) for v in speeds]
    regions = _regions(pieces, [starts.select(slice(lo, hi)) for lo, hi in zip(bounds[:-1], bounds[1:])],
                       np.asarray(speeds, dtype=float), ranges, cfg)
    if len(regions.end_node):  # one resampling and frame change over every agent's paths
        flat = np.fromiter(itertools.chain.from_iterable(regions.node_chains), dtype=int)
        world = _resample(pieces, flat, [len(c) for c in regions.node_chains], regions.node_piece,
                          regions.node_dist, regions.end_dist, cfg.path_points)
        local = world_to_frame(world, poses[regions.end_agent, None, :])
    out = []
    split = np.searchsorted(regions.end_agent, np.arange(len(poses) + 1)).tolist()
    for i, (pose, (d_min, d_max)) in enumerate(zip(poses, ranges)):
        lo, hi = split[i], split[i + 1]
        if hi == lo:
            out.append(_empty_paths(pose, d_min, d_max, cfg.path_points))
            continue
        chains = regions.piece_chains[lo:hi]
        out.append(PathSet(
            origin=pose,
            poses=local[lo:hi],
            lengths=regions.end_dist[lo:hi],
            start_piece=np.array([c[0] for c in chains], dtype=int),
            end_piece=regions.node_piece[regions.end_node[lo:hi]],
            chains=chains,
            d_min=d_min,
            d_max=d_max,
        ))  # fmt: skip
    return out


class _Regions(NamedTuple):
    """Every agent's search tree (node pieces and distances, node ids global) and its paths, grouped by agent in
    order: end node, agent, length, node chain and piece chain of each."""

    node_piece: np.ndarray
    node_dist: np.ndarray
    end_node: np.ndarray
    end_agent: np.ndarray
    end_dist: np.ndarray
    node_chains: list[list[int]]
    piece_chains: list[list[int]]


def _regions(
    pieces: LanePieces, starts: list[PieceMatch], speeds: np.ndarray, travel: list[tuple[float, float]],
    cfg: PathConfig,
) -> _Regions:
    """The search trees and target regions of each agent from its start pieces (possibly none: no region)."""
    piece_list, parent, dist_list, ends, owner = [], [], [], [], []
    for a, (match, (d_min, d_max)) in enumerate(zip(starts, travel)):
        if len(match) == 0:
            continue
        p, par, d, e = _search(pieces, match, d_min, d_max, cfg.lane_changes)
        offset = len(piece_list)
        piece_list += p
        parent += [q + offset if q >= 0 else -1 for q in par]
        dist_list += d
        ends += [n + offset for n in e]
        owner += [a] * len(e)
    node_piece, node_dist = np.asarray(piece_list, dtype=int), np.asarray(dist_list, dtype=float)
    ends, owner = np.asarray(ends, dtype=int), np.asarray(owner, dtype=int)
    end_dist = node_dist[ends] + pieces.length[node_piece[ends]]
    # Deterministic order per agent: regions nearest the constant-speed reach first, then by piece index; at most
    # max_paths of them.
    reach = np.maximum(speeds[owner], 0.0) * cfg.horizon
    mid = 0.5 * (node_dist[ends] + end_dist)
    order = np.lexsort((node_piece[ends], np.abs(mid - reach), owner))
    rank = np.arange(len(order)) - np.searchsorted(owner[order], owner[order])
    order = order[rank < cfg.max_paths]
    ends, owner, end_dist = ends[order], owner[order], end_dist[order]
    node_chains, piece_chains = _chains(parent, piece_list, ends.tolist())
    return _Regions(node_piece, node_dist, ends, owner, end_dist, node_chains, piece_chains)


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
