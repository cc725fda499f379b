"""Build a ``LaneGraph`` from the nuScenes map expansion (v1.3) through the devkit's ``NuScenesMap``.

Lanes and lane connectors become ``Lane`` objects (centerlines discretised from their arcline paths, successors
from the map's connectivity, connectors flagged as junction lanes); the drivable area is the union of the map's
``drivable_area`` polygons, the layer the devkit's OffRoadRate metric rasterises.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import shapely
from shapely.geometry import box

from riskplan.errors import UserError
from riskplan.maps.lane_graph import Lane, LaneGraph

MAP_NAMES = ("singapore-onenorth", "singapore-hollandvillage", "singapore-queenstown", "boston-seaport")
DEFAULT_SPEED_LIMIT = 13.9  # m/s; the map expansion carries no speed limits (urban 50 km/h)
MIN_WIDTH, MAX_WIDTH = 2.5, 5.0


def expansion_path(dataroot: str | Path, map_name: str) -> Path:
    """Where the devkit expects the map expansion JSON of ``map_name``."""
    return Path(dataroot) / "maps" / "expansion" / f"{map_name}.json"


def load_nuscenes_map(dataroot: str | Path, map_name: str):
    """The devkit's ``NuScenesMap``, with a one-line UserError for an unknown name or a missing/old expansion."""
    from nuscenes.map_expansion.map_api import NuScenesMap

    if map_name not in MAP_NAMES:
        raise UserError(f"unknown nuScenes map {map_name!r}: use one of {', '.join(MAP_NAMES)}")
    path = expansion_path(dataroot, map_name)
    if not path.is_file():
        raise UserError(
            f"nuScenes map expansion not found: {path} (download 'Map expansion pack v1.3' and unpack it into "
            f"{Path(dataroot) / 'maps'})"
        )
    try:
        return NuScenesMap(dataroot=str(dataroot), map_name=map_name)
    except Exception as exc:  # the devkit raises bare Exception for old versions, KeyError for broken files
        raise UserError(f"could not read nuScenes map expansion {path}: {exc} (use map expansion v1.3)") from exc


def _lane_width(nusc_map, record: dict, length: float) -> float:
    """Mean width of a lane: its polygon's area over its centerline length (clipped to a plausible range)."""
    polygon_token = record.get("polygon_token")
    if not polygon_token or length <= 0.0:
        return 3.5
    area = nusc_map.extract_polygon(polygon_token).area
    return float(np.clip(area / length, MIN_WIDTH, MAX_WIDTH))


def _drivable_area(nusc_map, patch: shapely.Geometry | None) -> shapely.Geometry:
    """Union of the map's drivable-area polygons (holes kept), cut to ``patch`` when given."""
    polygons = [
        nusc_map.extract_polygon(pt) for record in nusc_map.drivable_area for pt in record["polygon_tokens"]
    ]
    polygons = [shapely.make_valid(p) if not p.is_valid else p for p in polygons]
    if patch is not None:
        polygons = [p.intersection(patch) for p in polygons if p.intersects(patch)]
    return shapely.union_all(polygons) if polygons else shapely.Polygon()


def map_id(map_name: str, patch: tuple[float, float, float, float] | None = None) -> str:
    """Cache key of a (possibly cropped) nuScenes map: the map name, plus the patch bounds when cropped."""
    if patch is None:
        return map_name
    return f"{map_name}@" + ",".join(f"{v:.0f}" for v in patch)


def load_nuscenes_lane_graph(
    dataroot: str | Path,
    map_name: str,
    patch: tuple[float, float, float, float] | None = None,
    resolution: float = 0.5,
) -> LaneGraph:
    """LaneGraph of one nuScenes map: every lane and lane connector (or those touching ``patch`` = (x_min, y_min,
    x_max, y_max)), centerlines every ``resolution`` metres along their arcline paths."""
    from nuscenes.map_expansion.arcline_path_utils import discretize_lane

    nusc_map = load_nuscenes_map(dataroot, map_name)
    records = [(r, False) for r in nusc_map.lane] + [(r, True) for r in nusc_map.lane_connector]
    if patch is not None:
        wanted = nusc_map.get_records_in_patch(patch, ["lane", "lane_connector"], mode="intersect")
        keep = set(wanted["lane"]) | set(wanted["lane_connector"])
        records = [(r, c) for r, c in records if r["token"] in keep]
    lanes = []
    for record, is_connector in records:
        arclines = nusc_map.arcline_path_3.get(record["token"], [])
        if not arclines:
            continue
        poses = np.asarray(discretize_lane(arclines, resolution), dtype=float)
        keep_pts = np.concatenate([[True], np.linalg.norm(np.diff(poses[:, :2], axis=0), axis=1) > 1e-6])
        centerline = poses[keep_pts, :2]
        if len(centerline) < 2:
            continue
        length = float(np.sum(np.linalg.norm(np.diff(centerline, axis=0), axis=1)))
        lanes.append(
            Lane(
                id=record["token"],
                centerline=centerline,
                width=_lane_width(nusc_map, record, length),
                speed_limit=DEFAULT_SPEED_LIMIT,
                successors=list(nusc_map.connectivity.get(record["token"], {}).get("outgoing", [])),
                is_junction=is_connector,
            )
        )
    if not lanes:
        where = f" inside patch {patch}" if patch is not None else ""
        raise UserError(f"nuScenes map {map_name!r} has no lanes with arcline paths{where}: check the map expansion")
    area = _drivable_area(nusc_map, box(*patch) if patch is not None else None)
    return LaneGraph(lanes, drivable_area=None if area.is_empty else area, name=map_id(map_name, patch))
