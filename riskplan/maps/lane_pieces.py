"""Lane pieces: every lane of a ``LaneGraph`` cut into short pieces of (nearly) equal length, with successor links.

TRTP's target regions are lane pieces. A lane of length ``l`` is split into ``max(1, round(l / piece_length))``
equal pieces, so every piece of a lane has the same length, within a factor ~1.5 of ``piece_length`` (short lanes,
e.g. junction-internal ones, give one short piece). Each piece is ``piece_points`` poses (x, y, yaw) equally spaced
along its arc length. A piece's successors are the next piece of its lane, or the first piece of every successor
lane. Pieces are built once per (lane graph, piece length, points) and cached; a KD-tree over the piece points
finds the pieces near a position.
"""

from __future__ import annotations

import itertools
import weakref
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy.spatial import cKDTree

from riskplan.errors import UserError
from riskplan.geometry import wrap_angle
from riskplan.maps.lane_graph import LaneGraph

# How far (m) a position may lie beyond a lane's first/last point and still count as on that lane: closes the gap
# on the outer side of a kink where one lane ends and its successor begins.
END_TOLERANCE = 0.25
# Largest heading difference (rad) between two lanes for a lane change from one to the other.
LANE_CHANGE_HEADING = np.deg2rad(15.0)


@dataclass
class PieceMatch:
    """Pieces near a position, at most one per lane: the lane's closest point lies in ``piece``.

    Arrays share one index: ``piece`` (piece index), ``s_local`` (metres from the piece's start to the foot point),
    ``distance`` (lateral distance to the centerline), ``heading_error`` (|yaw - lane heading at the foot|, rad;
    0 when no yaw was given), ``inside`` (the foot is not clamped past the lane's start or end)."""

    piece: np.ndarray
    s_local: np.ndarray
    distance: np.ndarray
    heading_error: np.ndarray
    inside: np.ndarray

    def __len__(self) -> int:
        return int(self.piece.shape[0])

    def select(self, mask: np.ndarray) -> "PieceMatch":
        return PieceMatch(self.piece[mask], self.s_local[mask], self.distance[mask], self.heading_error[mask],
                          self.inside[mask])


class LanePieces:
    """All pieces of one lane graph as flat arrays (index = piece id), with successor lists and a KD-tree."""

    def __init__(self, lane_graph: LaneGraph, piece_length: float, piece_points: int):
        if piece_length <= 0:
            raise UserError(f"piece_length must be positive, got {piece_length}")
        if piece_points < 2:
            raise UserError(f"piece_points must be at least 2, got {piece_points}")
        self.piece_length = float(piece_length)
        self.piece_points = int(piece_points)
        lane_ids = list(lane_graph.lanes)
        counts = [max(1, int(round(lane_graph.lanes[lid].length / piece_length))) for lid in lane_ids]
        self.lane_ids: list[str] = lane_ids
        self.lane_is_junction = np.array([lane_graph.lanes[lid].is_junction for lid in lane_ids], dtype=bool)
        self.lane_first = np.concatenate([[0], np.cumsum(counts)[:-1]]).astype(int)
        self.lane_count = np.asarray(counts, dtype=int)
        n = int(sum(counts))
        self.lane_of = np.repeat(np.arange(len(lane_ids)), counts)
        self.index_in_lane = np.arange(n) - self.lane_first[self.lane_of]
        self.poses = np.empty((n, piece_points, 3))
        self.s_start = np.empty(n)
        self.length = np.empty(n)
        self.half_width = np.empty(n)
        u = np.linspace(0.0, 1.0, piece_points)
        for li, lid in enumerate(lane_ids):
            lane = lane_graph.lanes[lid]
            k, first = counts[li], self.lane_first[li]
            step = lane.length / k
            starts = step * np.arange(k)
            self.s_start[first:first + k] = starts
            self.length[first:first + k] = step
            self.half_width[first:first + k] = 0.5 * lane.width
            self.poses[first:first + k] = lane.pose_at(starts[:, None] + step * u[None, :])
        lane_index = {lid: i for i, lid in enumerate(lane_ids)}
        self.successors: list[list[int]] = []
        for p in range(n):
            li = int(self.lane_of[p])
            if self.index_in_lane[p] + 1 < counts[li]:
                self.successors.append([p + 1])
            else:
                succ = lane_graph.lanes[lane_ids[li]].successors
                self.successors.append([int(self.lane_first[lane_index[s]]) for s in succ])
        seg = np.diff(self.poses[:, :, :2], axis=1)
        self.seg_length = np.linalg.norm(seg, axis=2)
        self.seg_dir = seg / np.maximum(self.seg_length, 1e-9)[..., None]
        self.seg_yaw = np.arctan2(seg[..., 1], seg[..., 0])
        self.seg_start = np.concatenate([np.zeros((n, 1)), np.cumsum(self.seg_length[:, :-1], axis=1)], axis=1)
        # Zero-length segments (degenerate lanes) take the lane's pose yaw.
        flat = self.seg_length < 1e-9
        self.seg_yaw[flat] = self.poses[:, :-1, 2][flat]
        self.tree = cKDTree(self.poses[:, :, :2].reshape(-1, 2))
        spacing = float(self.length.max()) / (piece_points - 1)
        self.search_margin = spacing
        self.max_half_width = float(self.half_width.max())
        # Python lists for the graph search's inner loop (much faster than numpy scalars there).
        self.length_list: list[float] = self.length.tolist()

    def __len__(self) -> int:
        return int(self.length.shape[0])

    @cached_property
    def lane_change_successors(self) -> list[list[tuple[int, float]]]:
        """Per piece, where a lane change from its end leads: ``(piece, gap)`` pairs, one per adjacent lane.

        An adjacent lane is another non-junction lane whose centerline passes 0.5-1.5 lane widths beside the
        piece's end point heading within ``LANE_CHANGE_HEADING`` of it (both lanes outside junctions). The change
        lands on the first piece of that lane starting at or after the end point's projection; ``gap`` is the
        distance (m) along that lane from the projection to the landing piece's start."""
        out: list[list[tuple[int, float]]] = [[] for _ in range(len(self))]
        for p in np.flatnonzero(~self.lane_is_junction[self.lane_of]):
            x, y, yaw = self.poses[p, -1]
            own = self.lane_of[p]
            near = self.near(x, y, 1.5 * (self.half_width[p] + self.max_half_width), yaw)
            for q, s_local, dist, herr, inside in zip(near.piece, near.s_local, near.distance, near.heading_error,
                                                      near.inside):
                lane = self.lane_of[q]
                width = self.half_width[p] + self.half_width[q]
                if lane == own or self.lane_is_junction[lane] or not inside or herr > LANE_CHANGE_HEADING:
                    continue
                if not 0.5 * width <= dist <= 1.5 * width:
                    continue
                land, gap = int(q), 0.0
                if s_local > 1e-6:
                    if self.index_in_lane[q] + 1 >= self.lane_count[lane]:
                        continue
                    land, gap = int(q) + 1, float(self.length[q] - s_local)
                out[p].append((land, gap))
        return out

    @cached_property
    def pose_steps(self) -> np.ndarray:
        """``[n, piece_points - 1, 3]``: from each pose of a piece to the next (yaw along the shorter turn), for
        linear interpolation between them."""
        steps = np.diff(self.poses, axis=1)
        steps[..., 2] = wrap_angle(steps[..., 2])
        return steps

    def lane_id(self, piece: int) -> str:
        """Id of the lane that ``piece`` belongs to."""
        return self.lane_ids[int(self.lane_of[piece])]

    def near(self, x: float, y: float, radius: float, yaw: float | None = None) -> PieceMatch:
        """Per lane passing within ``radius`` of (x, y), the piece holding the lane's closest point.

        With ``yaw`` given, pieces heading within 90 degrees of ``yaw`` come first per lane (a lane that passes the
        position twice, e.g. a U-turn, is matched on the stretch heading the right way)."""
        return self.near_many(np.array([[x, y]], dtype=float), radius, None if yaw is None else np.array([yaw]))[0]

    def near_many(
        self, points: np.ndarray, radius: float, yaws: np.ndarray | None = None
    ) -> tuple[PieceMatch, np.ndarray]:
        """``near`` for every row of ``points [N, 2]`` (and ``yaws [N]``) at once: the matches of all points,
        grouped by point in order, and the point index of each match (one vectorised pass instead of N)."""
        idx = self.tree.query_ball_point(points, radius + self.search_margin)
        sizes = [len(i) for i in idx]
        if not sum(sizes):
            return _empty_match(), np.zeros(0, dtype=int)
        n = len(self)
        flat = np.fromiter(itertools.chain.from_iterable(idx), dtype=int, count=sum(sizes))
        key = np.unique(np.repeat(np.arange(len(points)), sizes) * n + flat // self.piece_points)
        query, cand = key // n, key % n  # (point, piece) pairs, by point then piece
        p = points[query]  # [C, 2]
        a = self.poses[cand, :-1, :2]  # [C, M-1, 2]
        seg_dir = self.seg_dir[cand]
        seg_length = self.seg_length[cand]
        rel = p[:, None, :] - a
        along = np.einsum("cmk,cmk->cm", rel, seg_dir)
        t = np.clip(along, 0.0, seg_length)
        foot = a + t[..., None] * seg_dir
        dist = np.linalg.norm(p[:, None, :] - foot, axis=2)
        best = np.argmin(dist, axis=1)
        rows = np.arange(len(cand))
        d = dist[rows, best]
        s_local = self.seg_start[cand, best] + t[rows, best]
        if yaws is None:
            herr = np.zeros(len(cand))
        else:
            herr = np.abs(wrap_angle(self.seg_yaw[cand, best] - yaws[query]))
        # Past the lane's ends: the foot is clamped at the first/last point and the position lies beyond it.
        lane = self.lane_of[cand]
        first_of_lane = self.index_in_lane[cand] == 0
        last_of_lane = self.index_in_lane[cand] == self.lane_count[lane] - 1
        m = self.piece_points - 1
        before = first_of_lane & (best == 0) & (along[:, 0] < -END_TOLERANCE)
        after = last_of_lane & (best == m - 1) & (along[:, m - 1] - seg_length[:, m - 1] > END_TOLERANCE)
        inside = ~(before | after)
        keep = d <= radius
        # One piece per (point, lane): the closest (heading-compatible first when a yaw is given).
        order = np.lexsort((d, herr > np.pi / 2, lane, query))
        order = order[keep[order]]
        group = query[order] * len(self.lane_ids) + lane[order]
        first = np.ones(len(order), dtype=bool)
        first[1:] = group[1:] != group[:-1]
        sel = order[first]
        piece, s_local, herr = cand[sel], s_local[sel], herr[sel]
        # Pieces are half-open along the lane: a foot on the joint of two pieces belongs to the later one.
        joint = (s_local >= self.length[piece] - 1e-9) & ~last_of_lane[sel]
        if joint.any():
            piece = np.where(joint, piece + 1, piece)
            s_local = np.where(joint, 0.0, s_local)
            if yaws is not None:
                herr = np.where(joint, np.abs(wrap_angle(self.seg_yaw[piece, 0] - yaws[query[sel]])), herr)
        return PieceMatch(piece, s_local, d[sel], herr, inside[sel]), query[sel]


def _empty_match() -> PieceMatch:
    z = np.zeros(0)
    return PieceMatch(np.zeros(0, dtype=int), z, z, z, np.zeros(0, dtype=bool))


_CACHE: "weakref.WeakKeyDictionary[LaneGraph, dict[tuple[float, int], LanePieces]]" = weakref.WeakKeyDictionary()


def lane_pieces(lane_graph: LaneGraph, piece_length: float = 3.0, piece_points: int = 5) -> LanePieces:
    """The pieces of ``lane_graph``, built on first use and cached for as long as the lane graph lives."""
    per_graph = _CACHE.setdefault(lane_graph, {})
    key = (float(piece_length), int(piece_points))
    if key not in per_graph:
        per_graph[key] = LanePieces(lane_graph, piece_length, piece_points)
    return per_graph[key]
