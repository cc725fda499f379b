"""Reach trees: the lane-piece search tree from one start piece, built once per map and reused by every agent.

The search from a start piece (successors, optionally lane changes; fewest lane changes first, then shortest
distance) does not depend on where on the piece the agent stands: the foot point only shifts every distance by the
same amount. So the tree is searched once from the piece's start up to a distance bound and cached; an agent's
tree (``paths._search`` semantics) is the cached tree shifted by its foot point and cut at its farthest reach. A
tree is rebuilt with a larger bound when an agent needs more; trees are kept per (piece, lane changes) in a bounded
least-recently-used cache on the map's ``LanePieces``.
"""

from __future__ import annotations

import heapq
import weakref
from collections import OrderedDict
from dataclasses import dataclass

import numpy as np

from riskplan.maps.lane_pieces import LanePieces

# Trees kept per map (a few KB each): enough for every piece that traffic occupies on a town-sized map at once.
MAX_TREES = 4096
# A tree is built this much beyond the distance first asked for, so agents speeding up rarely force a rebuild.
BOUND_MARGIN = 1.25


@dataclass(frozen=True)
class ReachTree:
    """Search tree from the start of one piece, in pop order (a parent precedes its children): ``piece``,
    ``parent`` (-1 at the root), ``dist`` from the root piece's start to the node piece's start and ``depth``
    (root 1). Holds every node whose piece starts before ``bound`` metres."""

    piece: np.ndarray
    parent: np.ndarray
    dist: np.ndarray
    depth: np.ndarray
    bound: float

    def __len__(self) -> int:
        return int(self.piece.shape[0])


def search_tree(pieces: LanePieces, root: int, bound: float, lane_changes: int) -> ReachTree:
    """The tree from the start of piece ``root``, expanding every node whose piece ends before ``bound``."""
    node_piece: list[int] = []
    node_parent: list[int] = []
    node_dist: list[float] = []
    node_depth: list[int] = []
    length, successors = pieces.length_list, pieces.successors
    lateral = pieces.lane_change_successors if lane_changes > 0 else None
    seen: set[tuple[int, int]] = set()
    heap = [(0, 0.0, root, -1)]
    while heap:
        c, d, p, parent = heapq.heappop(heap)
        if (p, c) in seen:
            continue
        seen.add((p, c))
        n = len(node_piece)
        node_piece.append(p)
        node_parent.append(parent)
        node_dist.append(d)
        node_depth.append(node_depth[parent] + 1 if parent >= 0 else 1)
        d_end = d + length[p]
        if d_end < bound:
            for q in successors[p]:
                if (q, c) not in seen:
                    heapq.heappush(heap, (c, d_end, q, n))
            if lateral is not None and c < lane_changes:
                for q, gap in lateral[p]:
                    if (q, c + 1) not in seen and d_end + gap < bound:
                        heapq.heappush(heap, (c + 1, d_end + gap, q, n))
    return ReachTree(
        np.asarray(node_piece, dtype=int), np.asarray(node_parent, dtype=int), np.asarray(node_dist, dtype=float),
        np.asarray(node_depth, dtype=int), float(bound),
    )  # fmt: skip


class ReachTrees:
    """The reach trees of one map's pieces, built on demand (see the module docstring)."""

    def __init__(self, pieces: LanePieces, lane_changes: int, max_trees: int = MAX_TREES):
        # A weak proxy: the cache below is keyed weakly by the pieces, and a strong reference from its value would
        # keep every map's pieces (and trees) alive for good: one leaked map per closed-loop episode.
        self.pieces = weakref.proxy(pieces)
        self.lane_changes = int(lane_changes)
        self.max_trees = int(max_trees)
        self._trees: OrderedDict[int, ReachTree] = OrderedDict()

    def get(self, piece: int, reach: float) -> ReachTree:
        """The tree from ``piece`` holding every node whose piece starts before ``reach`` metres."""
        tree = self._trees.get(piece)
        if tree is None or tree.bound < reach:
            tree = search_tree(self.pieces, piece, BOUND_MARGIN * reach, self.lane_changes)
            self._trees[piece] = tree
        self._trees.move_to_end(piece)
        while len(self._trees) > self.max_trees:  # least recently used first
            self._trees.popitem(last=False)
        return tree


_CACHE: "weakref.WeakKeyDictionary[LanePieces, dict[int, ReachTrees]]" = weakref.WeakKeyDictionary()


def reach_trees(pieces: LanePieces, lane_changes: int) -> ReachTrees:
    """The cached ``ReachTrees`` of ``pieces`` (one per lane-change count, living as long as the pieces)."""
    per_pieces = _CACHE.setdefault(pieces, {})
    if lane_changes not in per_pieces:
        per_pieces[lane_changes] = ReachTrees(pieces, lane_changes)
    return per_pieces[lane_changes]


def clear_cache() -> None:
    """Forget every cached tree (benchmarks time the cold case with it)."""
    _CACHE.clear()
