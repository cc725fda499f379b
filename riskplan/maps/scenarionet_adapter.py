"""Build a ``LaneGraph`` from a ScenarioNet scenario's ``map_features`` (nuScenes, Waymo, ... converted maps).

Lanes are the lane features' centerlines. Successors come from ``exit_lanes`` where a lane lists them; lanes
without that key (older nuScenes conversions) get successors rebuilt by matching their last centerline point to
other lanes' first points. The drivable area is the union of lane polygons, of lanes without polygons (nuScenes
lane connectors: intersection interiors) buffered by half their width, and of driveway polygons.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import shapely
from scipy.spatial import cKDTree
from shapely.geometry import LineString, Polygon

from riskplan.errors import UserError
from riskplan.maps.lane_graph import Lane, LaneGraph

VEHICLE_LANE_TYPES = ("LANE_SURFACE_STREET", "LANE_FREEWAY", "LANE_UNKNOWN")
DRIVABLE_POLYGON_TYPES = ("DRIVEWAY",)
DEFAULT_WIDTH = 3.5
DEFAULT_SPEED = 13.9
MPH = 0.44704


def _points(value: Any, what: str) -> np.ndarray:
    """``[P, 2]`` float array from a polyline/polygon given as an array or a list of tuples (z dropped)."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise UserError(f"scenario map: {what} is not a list of points") from None
    if arr.ndim != 2 or arr.shape[1] < 2:
        raise UserError(f"scenario map: {what} must be [P, 2|3] points, got shape {arr.shape}")
    return arr[:, :2]


def _speed_limit(feature: dict) -> float:
    if feature.get("speed_limit_kmh"):
        return float(feature["speed_limit_kmh"]) / 3.6
    if feature.get("speed_limit_mph"):
        return float(feature["speed_limit_mph"]) * MPH
    return DEFAULT_SPEED


def _polygon(feature: dict, what: str) -> Polygon | None:
    """The feature's polygon (repaired if self-intersecting), or None when it has none."""
    raw = feature.get("polygon")
    if raw is None or len(raw) < 3:
        return None
    poly = shapely.make_valid(Polygon(_points(raw, what)))
    return poly if not poly.is_empty else None


def _width(feature: dict, centerline: np.ndarray, polygon: Polygon | None) -> float:
    """Lane width: the feature's own, else polygon area over centerline length, else the default."""
    w = feature.get("width")
    if w is not None and np.size(w) > 0:
        w = float(np.median(np.asarray(w, dtype=float)))
        if w > 0:
            return w
    length = float(np.linalg.norm(np.diff(centerline, axis=0), axis=1).sum())
    if polygon is not None and length > 1.0:
        return float(np.clip(polygon.area / length, 2.0, 6.0))
    return DEFAULT_WIDTH


def match_successors(lanes: dict[str, np.ndarray], tol: float) -> dict[str, list[str]]:
    """Successors by geometry: lane b follows lane a when b's first point lies within ``tol`` of a's last."""
    ids = list(lanes)
    starts = np.array([lanes[i][0] for i in ids])
    tree = cKDTree(starts)
    out: dict[str, list[str]] = {}
    for lid in ids:
        hits = tree.query_ball_point(lanes[lid][-1], r=tol)
        out[lid] = [ids[j] for j in sorted(hits) if ids[j] != lid]
    return out


def lane_graph_from_map_features(map_features: dict, name: str = "scenarionet", match_tol: float = 0.05) -> LaneGraph:
    """The lane graph of a ScenarioNet ``map_features`` dict (see the module docstring for the rules)."""
    if not isinstance(map_features, dict):
        raise UserError(f"scenario {name!r}: map_features must be a dict of features")
    centerlines: dict[str, np.ndarray] = {}
    features: dict[str, dict] = {}
    polygons: dict[str, Polygon | None] = {}
    extra_area = []
    for fid, feat in map_features.items():
        if not isinstance(feat, dict) or "type" not in feat:
            raise UserError(f"scenario {name!r}: map feature {fid!r} is not a dict with a 'type'")
        ftype = str(feat["type"])
        if ftype in VEHICLE_LANE_TYPES:
            pts = _points(feat.get("polyline"), f"lane {fid!r} polyline")
            keep = np.concatenate([[True], np.linalg.norm(np.diff(pts, axis=0), axis=1) > 1e-6])
            pts = pts[keep]
            if len(pts) < 2:
                continue
            centerlines[str(fid)] = pts
            features[str(fid)] = feat
            polygons[str(fid)] = _polygon(feat, f"lane {fid!r} polygon")
        elif ftype in DRIVABLE_POLYGON_TYPES:
            poly = _polygon(feat, f"{ftype} {fid!r} polygon")
            if poly is not None:
                extra_area.append(poly)
    if not centerlines:
        raise UserError(f"scenario {name!r} has no vehicle lanes in its map_features")

    matched = match_successors(centerlines, match_tol)
    any_polygons = any(p is not None for p in polygons.values())
    lanes, area_parts = [], list(extra_area)
    for lid, pts in centerlines.items():
        feat, poly = features[lid], polygons[lid]
        succ = [str(s) for s in feat["exit_lanes"]] if "exit_lanes" in feat else matched[lid]
        width = _width(feat, pts, poly)
        lanes.append(
            Lane(
                id=lid,
                centerline=pts,
                width=width,
                speed_limit=_speed_limit(feat),
                successors=succ,
                is_junction=any_polygons and poly is None,  # nuScenes: connectors carry no polygon
            )
        )
        area_parts.append(poly if poly is not None else LineString(pts).buffer(width / 2.0, cap_style="flat"))
    # A hair of buffering closes the cracks between neighbouring lane polygons.
    area = shapely.union_all([p.buffer(0.05) for p in area_parts])
    return LaneGraph(lanes, drivable_area=area, name=name)
