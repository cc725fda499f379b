"""The map-expansion adapter against the fixture's closed-form road: lanes, connector geometry, successors,
drivable area, cropping, and the errors for a missing or unknown map."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from fixture import DRIVABLE, JUNCTION_X, MAP_NAME, RADIUS, Y0

from riskplan.errors import UserError
from riskplan.maps.nuscenes_adapter import load_nuscenes_lane_graph, map_id


@pytest.fixture(scope="module")
def graph(trainval_root):
    return load_nuscenes_lane_graph(trainval_root.path, MAP_NAME, resolution=0.5)


def test_lanes_and_successors_follow_the_connectivity(graph):
    assert set(graph.lanes) == {"lane_A", "conn_C1", "conn_C2", "lane_B", "lane_D"}
    assert set(graph["lane_A"].successors) == {"conn_C1", "conn_C2"}
    assert graph["conn_C2"].successors == ["lane_D"]
    assert graph["conn_C1"].successors == ["lane_B"]
    assert set(graph["lane_D"].predecessors) == {"conn_C2"}
    assert graph["conn_C2"].is_junction and not graph["lane_A"].is_junction
    # The route to the northern arm must go through the left-turn connector.
    assert graph.route("lane_A", "lane_D") == ["lane_A", "conn_C2", "lane_D"]


def test_connector_centerline_is_the_arc(graph):
    pts = graph["conn_C2"].centerline
    centre = np.array([JUNCTION_X, Y0 + RADIUS])
    np.testing.assert_allclose(np.linalg.norm(pts - centre, axis=1), RADIUS, atol=1e-9)
    np.testing.assert_allclose(pts[0], [JUNCTION_X, Y0], atol=1e-9)
    np.testing.assert_allclose(pts[-1], [JUNCTION_X + RADIUS, Y0 + RADIUS], atol=1e-9)
    # A polyline inscribed in the arc is a little shorter than the arc (5 pi m), never longer.
    assert 5 * math.pi - 0.02 < graph["conn_C2"].length <= 5 * math.pi
    assert np.max(np.diff(graph["conn_C2"].s)) <= 0.5 + 1e-9
    assert graph["lane_A"].length == pytest.approx(50.0)


def test_widths_come_from_the_lane_polygons(graph):
    # The fixture's lane polygons are the centerline offset by 1.75 m each side.
    assert graph["lane_A"].width == pytest.approx(3.5, abs=1e-9)
    assert graph["conn_C2"].width == pytest.approx(3.5, abs=0.02)


def test_drivable_area_is_the_map_polygon(graph):
    # Hand-worked: a 130 m x 12 m road plus a 12 m x 59 m arm north of it.
    assert graph.drivable_area.area == pytest.approx(130 * 12 + 12 * 59)
    assert graph.drivable_area.equals(shapely.Polygon(DRIVABLE))
    on = graph.on_road(np.array([[JUNCTION_X + 10, Y0 + 40], [JUNCTION_X - 20, Y0 + 3], [JUNCTION_X - 20, Y0 + 8]]))
    assert on.tolist() == [True, True, False]


def test_patch_keeps_only_the_lanes_it_touches(trainval_root):
    patch = (JUNCTION_X + 5, Y0 + 20, JUNCTION_X + 15, Y0 + 60)  # the northern arm only
    cropped = load_nuscenes_lane_graph(trainval_root.path, MAP_NAME, patch=patch)
    assert set(cropped.lanes) == {"lane_D"}
    assert cropped.name == map_id(MAP_NAME, patch)
    assert cropped.drivable_area.area == pytest.approx(10 * 40)


def test_missing_expansion_and_unknown_map_are_user_errors(tmp_path, trainval_root):
    with pytest.raises(UserError, match="map expansion not found"):
        load_nuscenes_lane_graph(tmp_path, MAP_NAME)
    with pytest.raises(UserError, match="unknown nuScenes map 'atlantis'.*boston-seaport"):
        load_nuscenes_lane_graph(trainval_root.path, "atlantis")
    with pytest.raises(UserError, match="no lanes"):
        load_nuscenes_lane_graph(trainval_root.path, "singapore-onenorth")  # written empty by the fixture
