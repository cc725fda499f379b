"""Cached reach trees give the regions and path lengths of a plain shortest-path search (networkx), whatever the
cache holds: trees built for a slower or faster agent, rebuilt with a larger bound, or evicted."""

from __future__ import annotations

import networkx as nx
import numpy as np
import pytest

from riskplan.maps import reach
from riskplan.maps.lane_paths import generate_paths, start_pieces, travel_range
from riskplan.maps.lane_pieces import lane_pieces

from test_trtp_paths import CFG, cross


def _piece_graph(pieces) -> nx.DiGraph:
    """Successor links as a weighted digraph: an edge costs the length of the piece it leaves."""
    g = nx.DiGraph()
    g.add_nodes_from(range(len(pieces)))
    for p, succ in enumerate(pieces.successors):
        g.add_edges_from((p, q, {"w": float(pieces.length[p])}) for q in succ)
    return g


def _expected_regions(pieces, graph, start: int, s0: float, speed: float) -> dict[int, float]:
    """End piece -> path length, from networkx distances: a piece is a region when its extent (measured from the
    foot point) overlaps the travel range."""
    d_min, d_max = travel_range(speed, CFG)
    out = {}
    for p, dist in nx.single_source_dijkstra_path_length(graph, start, weight="w").items():
        d, d_end = dist - s0, dist - s0 + pieces.length[p]
        if d < d_max and (d_end > d_min or (p == start and d_end >= d_min)):
            out[p] = d_end
    return out


@pytest.fixture(autouse=True)
def fresh_cache():
    reach.clear_cache()
    yield
    reach.clear_cache()


def _agents(g, n: int, seed: int):
    """Agents on the arms of the cross (one start piece each), at random places and speeds, some stopped."""
    rng = np.random.default_rng(seed)
    arms = [lane for lid, lane in g.lanes.items() if lid.endswith(("_in", "_out"))]
    for k in range(n):
        lane = arms[rng.integers(len(arms))]
        yield lane.pose_at(rng.uniform(1.0, lane.length - 1.0)), (0.0 if k % 5 == 0 else rng.uniform(1.0, 20.0))


def test_regions_and_lengths_equal_networkx_shortest_paths():
    g = cross()
    pieces = lane_pieces(g, CFG.piece_length, CFG.piece_points)
    graph = _piece_graph(pieces)
    for pose, speed in _agents(g, 40, seed=0):
        match = start_pieces(pieces, *pose, CFG)
        assert len(match) == 1
        paths = generate_paths(g, pose, speed, CFG.model_copy(update={"max_paths": 1000}))
        want = _expected_regions(pieces, graph, int(match.piece[0]), float(match.s_local[0]), speed)
        got = dict(zip(paths.end_piece.tolist(), paths.lengths.tolist()))
        assert set(got) == set(want)
        for p, length in got.items():
            assert length == pytest.approx(want[p], abs=1e-9)
        for chain, end in zip(paths.chains, paths.end_piece):
            assert chain[0] == match.piece[0] and chain[-1] == end
            assert nx.path_weight(graph, chain, "w") == pytest.approx(
                nx.shortest_path_length(graph, chain[0], end, weight="w"), abs=1e-9)


def test_paths_do_not_depend_on_what_the_cache_holds():
    g = cross()
    agents = list(_agents(g, 25, seed=1))
    fresh = []
    for pose, speed in agents:  # each agent on an empty cache
        reach.clear_cache()
        fresh.append(generate_paths(g, pose, speed, CFG))
    reach.clear_cache()
    # Slow agents first, then fast ones on trees too short (rebuilt), then all again on the grown trees, then
    # with a two-tree cache that keeps evicting.
    order = sorted(range(len(agents)), key=lambda i: agents[i][1])
    runs = [order, order[::-1]]
    for sequence in runs:
        for i in sequence:
            got = generate_paths(g, *agents[i], CFG)
            np.testing.assert_array_equal(got.end_piece, fresh[i].end_piece)
            np.testing.assert_allclose(got.poses, fresh[i].poses, atol=1e-9)
    trees = reach.reach_trees(lane_pieces(g, CFG.piece_length, CFG.piece_points), CFG.lane_changes)
    trees.max_trees = 2
    for i in order:
        got = generate_paths(g, *agents[i], CFG)
        np.testing.assert_array_equal(got.end_piece, fresh[i].end_piece)
        assert len(trees._trees) <= 2


def test_tree_holds_every_node_starting_before_its_bound():
    g = cross()
    pieces = lane_pieces(g, CFG.piece_length, CFG.piece_points)
    graph = _piece_graph(pieces)
    start = pieces.lane_first[pieces.lane_ids.index("W_in")]
    tree = reach.search_tree(pieces, int(start), 60.0, lane_changes=0)
    dist = nx.single_source_dijkstra_path_length(graph, int(start), weight="w")
    assert set(tree.piece.tolist()) == {p for p, d in dist.items() if d < 60.0}
    np.testing.assert_allclose(tree.dist, [dist[p] for p in tree.piece.tolist()], atol=1e-9)
    assert np.all(tree.parent[1:] < np.arange(1, len(tree)))  # a parent precedes its children
    np.testing.assert_array_equal(tree.depth[1:], tree.depth[tree.parent[1:]] + 1)


def test_cached_trees_die_with_their_map():
    """The reach cache must not keep a map alive: the closed loop loads a new lane graph every episode, and a
    strong reference from the cached trees to their pieces leaked one map per episode (memory grew over a campaign)."""
    import gc
    import weakref

    g = cross()
    pieces = lane_pieces(g)
    reach.reach_trees(pieces, 0).get(0, 30.0)
    alive = weakref.ref(pieces)
    del g, pieces
    gc.collect()
    assert alive() is None
    assert len(reach._CACHE) == 0
