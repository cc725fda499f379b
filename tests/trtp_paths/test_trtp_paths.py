"""TRTP lane pieces, start/end pieces and candidate paths on hand-made lane graphs (regions computed by hand)."""

import networkx as nx
import numpy as np
import pytest

from riskplan.maps.lane_graph import Lane, LaneGraph
from riskplan.maps.lane_paths import PathConfig, generate_paths, path_containing, start_pieces, travel_range
from riskplan.maps.lane_pieces import lane_pieces

CFG = PathConfig(piece_length=3.0, a_max=2.0, b_max=4.0, v_max=25.0, horizon=6.0)


def straight() -> LaneGraph:
    return LaneGraph([Lane("a", [[0, 0], [150, 0], [300, 0]])])


def end_set(lane_graph: LaneGraph, paths) -> set[tuple[str, int]]:
    """(lane, index within lane) of every end piece."""
    pieces = lane_pieces(lane_graph, CFG.piece_length, CFG.piece_points)
    return {(pieces.lane_id(p), int(pieces.index_in_lane[p])) for p in paths.end_piece}


def test_pieces_equal_length_successors_and_cache():
    g = LaneGraph([Lane("a", [[0, 0], [10, 0]], successors=["b"]), Lane("b", [[10, 0], [11, 0]])])
    pieces = lane_pieces(g, 3.0)
    assert lane_pieces(g, 3.0) is pieces  # cached per lane graph
    # 10 m -> round(10/3) = 3 pieces of 10/3 m; 1 m -> one piece of 1 m.
    assert len(pieces) == 4
    np.testing.assert_allclose(pieces.length, [10 / 3] * 3 + [1.0])
    np.testing.assert_allclose(pieces.poses[1, [0, -1], 0], [10 / 3, 20 / 3])
    assert pieces.successors == [[1], [2], [3], []]


def test_travel_range_by_hand():
    assert travel_range(5.0, CFG) == pytest.approx((0.0, 5 * 6 + 0.5 * 2 * 36))  # can stop within 6 s
    cfg = CFG.model_copy(update={"b_max": 2.0, "a_max": 1.0})
    # 20 m/s cannot stop in 6 s at 2 m/s^2: 120 - 36; accelerates to 25 m/s in 5 s: 100 + 12.5 + 25.
    assert travel_range(20.0, cfg) == pytest.approx((84.0, 137.5))
    assert travel_range(30.0, cfg)[1] == pytest.approx(180.0)  # above v_max: keeps its speed


def test_straight_road_regions_are_the_pieces_between_dmin_and_dmax():
    g = straight()
    paths = generate_paths(g, np.array([10.5, 0.3, 0.1]), 5.0, CFG)
    # Foot at s = 10.5; reach [0, 66] m -> lane s in [10.5, 76.5] -> 3 m pieces 3..25.
    assert end_set(g, paths) == {("a", k) for k in range(3, 26)}
    assert len(paths) == 23
    # Fast car that cannot stop: reach [84, 137.5] -> s in [94.5, 148] -> pieces 31..49, own piece excluded.
    cfg = CFG.model_copy(update={"b_max": 2.0, "a_max": 1.0})
    fast = generate_paths(g, np.array([10.5, 0.3, 0.1]), 20.0, cfg)
    assert end_set(g, fast) == {("a", k) for k in range(31, 50)}


def test_path_geometry_in_agent_frame():
    g = straight()
    origin = np.array([10.5, 0.3, 0.1])
    paths = generate_paths(g, origin, 5.0, CFG)
    pieces = lane_pieces(g, 3.0)
    c, s = np.cos(0.1), np.sin(0.1)
    for k in range(len(paths)):
        end_s = 3.0 * (pieces.index_in_lane[paths.end_piece[k]] + 1)
        assert paths.lengths[k] == pytest.approx(end_s - 10.5)
        # World points along the lane from the foot (10.5, 0) to end_s, rotated into the agent's frame by hand.
        xw = np.linspace(10.5, end_s, CFG.path_points)
        dx, dy = xw - 10.5, -0.3
        np.testing.assert_allclose(paths.poses[k, :, 0], c * dx + s * dy, atol=1e-9)
        np.testing.assert_allclose(paths.poses[k, :, 1], -s * dx + c * dy, atol=1e-9)
        np.testing.assert_allclose(paths.poses[k, :, 2], -0.1, atol=1e-9)
    assert len(paths.chains[0]) == pieces.index_in_lane[paths.end_piece[0]] - 3 + 1


def test_stopped_car_regions_include_its_own_piece():
    g = straight()
    paths = generate_paths(g, np.array([10.5, 0.0, 0.0]), 0.0, CFG)
    # Reach [0, 36] m from s = 10.5 -> pieces 3..15; the own piece 3 is one (staying).
    assert end_set(g, paths) == {("a", k) for k in range(3, 16)}
    assert paths.poses.shape == (13, CFG.path_points, 3)
    assert paths.end_piece[0] == 3  # ordered nearest the constant-speed reach (0 m) first


def test_max_paths_keeps_regions_nearest_constant_speed_reach():
    g = straight()
    cfg = CFG.model_copy(update={"max_paths": 3})
    paths = generate_paths(g, np.array([10.5, 0.0, 0.0]), 5.0, cfg)
    # Constant speed reaches s = 40.5 -> pieces 13 (39-42), then 12 and 14.
    assert [int(p) for p in paths.end_piece] == [13, 12, 14]


def fork() -> LaneGraph:
    ang = np.deg2rad(20.0)
    left = [[48, 0], [48 + 60 * np.cos(ang), 60 * np.sin(ang)]]
    right = [[48, 0], [48 + 60 * np.cos(ang), -60 * np.sin(ang)]]
    return LaneGraph([
        Lane("before", [[-30, 0], [0, 0]], successors=["in"]),
        Lane("in", [[0, 0], [48, 0]], successors=["left", "right"]),
        Lane("left", left), Lane("right", right),
        Lane("back", [[48, -3.5], [0, -3.5]]),  # opposite direction, next to the agent: never a region
    ])


def test_fork_regions_on_both_branches_and_no_others():
    g = fork()
    paths = generate_paths(g, np.array([30.0, 0.0, 0.0]), 5.0, CFG)
    # Reach [0, 66] m from s = 30 on "in": pieces 10..15 of "in" (30..48), then 48 m into each 60 m branch:
    # branch pieces 0..15 (3 j < 48).
    expected = {("in", k) for k in range(10, 16)}
    expected |= {(b, j) for b in ("left", "right") for j in range(16)}
    assert end_set(g, paths) == expected


def test_gt_path_is_the_one_whose_end_piece_holds_the_true_end():
    g = straight()
    cfg = CFG
    paths = generate_paths(g, np.array([10.5, 0.3, 0.0]), 5.0, cfg)
    pieces = lane_pieces(g, 3.0)
    k = path_containing(g, paths, np.array([50.0, 0.5, 0.0]), cfg)
    assert pieces.index_in_lane[paths.end_piece[k]] == 16  # 48 <= 50 < 51
    assert path_containing(g, paths, np.array([50.0, 2.0, 0.0]), cfg) == -1  # beyond half the lane width (1.75)
    assert path_containing(g, paths, np.array([100.0, 0.0, 0.0]), cfg) == -1  # past every end piece


def test_gt_tie_between_branches_goes_to_the_nearest_end_piece():
    g = fork()
    paths = generate_paths(g, np.array([30.0, 0.0, 0.0]), 5.0, CFG)
    ang = np.deg2rad(20.0)
    # 2 m into the right branch: 2 sin(40 deg) = 1.29 m from the left branch, within half its width (1.75),
    # so both branches' first pieces hold it; the right one is nearer.
    p = np.array([48 + 2.0 * np.cos(ang), -2.0 * np.sin(ang), 0.0])
    k = path_containing(g, paths, p, CFG)
    pieces = lane_pieces(g, 3.0)
    assert pieces.lane_id(paths.end_piece[k]) == "right" and pieces.index_in_lane[paths.end_piece[k]] == 0
    p_left = np.array([48 + 2.0 * np.cos(ang), 2.0 * np.sin(ang) - 0.2, 0.0])
    assert pieces.lane_id(paths.end_piece[path_containing(g, paths, p_left, CFG)]) == "left"


def cross() -> LaneGraph:
    """4-way junction, right-hand traffic: arms 90 m, junction box +-10 m, connectors straight/left/right."""
    h = 1.75
    dirs = {"W": np.array([-1.0, 0.0]), "E": np.array([1.0, 0.0]),
            "S": np.array([0.0, -1.0]), "N": np.array([0.0, 1.0])}
    lanes = []

    def right_of(d):  # right-hand normal of a driving direction
        return np.array([d[1], -d[0]])

    entry, exit_ = {}, {}
    for a, d in dirs.items():
        inward = -d
        start = d * 100 + right_of(inward) * h
        entry[a] = (start + inward * 90, inward)  # where the incoming lane meets the junction box
        lanes.append(Lane(f"{a}_in", [start, start + inward * 90], successors=[]))
        out_start = d * 10 + right_of(d) * h
        exit_[a] = (out_start, d)
        lanes.append(Lane(f"{a}_out", [out_start, out_start + d * 90]))
    turns = {"W": {"E": "straight", "N": "left", "S": "right"}, "E": {"W": "straight", "S": "left", "N": "right"},
             "S": {"N": "straight", "E": "left", "W": "right"}, "N": {"S": "straight", "W": "left", "E": "right"}}
    t = np.linspace(0, 1, 15)[:, None]
    for a, targets in turns.items():
        p0, d0 = entry[a]
        for b, kind in targets.items():
            p2, d2 = exit_[b]
            if kind == "straight":
                pts = p0 + t * (p2 - p0)
            else:  # quadratic Bezier through the corner where the two lane lines cross
                A = np.array([d0, -d2]).T
                u = np.linalg.solve(A, p2 - p0)
                p1 = p0 + u[0] * d0
                pts = (1 - t) ** 2 * p0 + 2 * (1 - t) * t * p1 + t**2 * p2
            cid = f"{a}{b}"
            lanes.append(Lane(cid, pts))
            next(l for l in lanes if l.id == f"{a}_in").successors.append(cid)
            lanes[-1].successors = [f"{b}_out"]
    return LaneGraph(lanes)


def test_junction_regions_straight_left_right_no_uturn_no_opposite_lanes():
    g = cross()
    W_in = g.lanes["W_in"]
    pose = W_in.pose_at(70.0)  # 20 m before the junction box, heading east
    paths = generate_paths(g, pose, 8.0, CFG.model_copy(update={"max_paths": 1000}))
    lanes = {lane for lane, _ in end_set(g, paths)}
    assert lanes == {"W_in", "WE", "WN", "WS", "E_out", "N_out", "S_out"}
    assert {k for lane, k in end_set(g, paths) if lane == "W_in"} == set(range(23, 30))  # from its own piece on
    # Reach 84 m (48 + 36): from s = 70 on W_in, 20 m to the box, then each connector, then into its exit.
    pieces = lane_pieces(g, 3.0)
    for conn, out in (("WE", "E_out"), ("WN", "N_out"), ("WS", "S_out")):
        left_in_exit = 84.0 - 20.0 - g.lanes[conn].length
        n_out = round(90 / 3)
        expected = {j for j in range(n_out) if 3.0 * j < left_in_exit}
        got = {int(pieces.index_in_lane[p]) for p in paths.end_piece if pieces.lane_id(p) == out}
        assert got == expected


def test_start_pieces_in_junction_only_heading_compatible():
    g = cross()
    pieces = lane_pieces(g, 3.0)
    # In the box centre heading east on the W->E connector: the S->N and E->W connectors pass within a lane width
    # but head north / west.
    match = start_pieces(pieces, 0.0, -1.75, 0.0, CFG)
    assert {pieces.lane_id(p) for p in match.piece} <= {"WE", "WN", "WS", "NE", "SE"}
    assert pieces.lane_id(match.piece[0]) == "WE"
    assert not {pieces.lane_id(p) for p in match.piece} & {"SN", "EW", "NS"}


def test_off_lane_agent_falls_back_to_nearest_compatible_piece():
    g = straight()
    pieces = lane_pieces(g, 3.0)
    match = start_pieces(pieces, 40.0, 4.0, 0.0, CFG)  # 4 m from the centreline: occupies nothing
    assert len(match) == 1 and pieces.index_in_lane[match.piece[0]] == 13
    assert len(start_pieces(pieces, 40.0, 4.0, np.pi, CFG)) == 0  # facing the wrong way: nothing
    assert len(generate_paths(g, np.array([40.0, 20.0, 0.0]), 5.0, CFG)) == 0  # too far from any lane


def test_lane_changes_reach_the_adjacent_same_direction_lane_only_when_enabled():
    g = LaneGraph([
        Lane("r", [[0, 0], [300, 0]]),
        Lane("l", [[0, 3.5], [300, 3.5]]),
        Lane("opposite", [[300, -3.5], [0, -3.5]]),
    ])
    pose = np.array([10.5, 0.0, 0.0])
    assert {lane for lane, _ in end_set(g, generate_paths(g, pose, 5.0, CFG))} == {"r"}
    cfg = CFG.model_copy(update={"lane_changes": 1})
    paths = generate_paths(g, pose, 5.0, cfg)
    # Own piece 3 ends at x = 12, level with the start of piece 4 of "l": the change lands there; reach 76.5 m.
    assert end_set(g, paths) == {("r", k) for k in range(3, 26)} | {("l", k) for k in range(4, 26)}
    pieces = lane_pieces(g, 3.0)
    k = next(i for i, p in enumerate(paths.end_piece) if pieces.lane_id(p) == "l")
    end_x = 3.0 * (pieces.index_in_lane[paths.end_piece[k]] + 1)
    np.testing.assert_allclose(paths.poses[k, 0, :2], [0.0, 0.0], atol=1e-9)
    np.testing.assert_allclose(paths.poses[k, -1, :2], [end_x - 10.5, 3.5], atol=1e-9)
    assert paths.lengths[k] == pytest.approx(end_x - 10.5)


def test_stopped_at_a_dead_end_keeps_its_own_piece():
    g = LaneGraph([Lane("a", [[0, 0], [30, 0]])])
    paths = generate_paths(g, np.array([30.0, 0.0, 0.0]), 0.0, CFG)
    assert end_set(g, paths) == {("a", 9)}
    assert paths.lengths[0] == pytest.approx(0.0)


def test_real_sumo_junction_regions_cover_the_three_exits_only(cross_net):
    from riskplan.maps.sumo_adapter import load_sumo_net

    g = load_sumo_net(cross_net)
    south = g.lanes["SC_0"]
    paths = generate_paths(g, south.pose_at(south.length - 20.0), 8.0, CFG)
    pieces = lane_pieces(g, CFG.piece_length, CFG.piece_points)
    lanes = {pieces.lane_id(p) for p in paths.end_piece}
    # Junction-internal lanes driven from the south approach (a turn may pass through two).
    vias = {lid for lid in nx.descendants(g.graph, "SC_0") if g.lanes[lid].is_junction and lid not in
            nx.descendants(g.graph, "CN_0") | nx.descendants(g.graph, "CW_0") | nx.descendants(g.graph, "CE_0")}
    assert vias and vias <= {lid for lid in g.lanes if lid.startswith(":C_")}
    assert {"CN_0", "CW_0", "CE_0"} <= lanes  # straight, left, right
    assert lanes <= {"SC_0", "CN_0", "CW_0", "CE_0"} | vias  # nothing on the other approaches, no U-turn (CS_0)
