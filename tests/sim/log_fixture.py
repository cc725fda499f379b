"""A tiny recording in the INTERACTION release layout, written by the tests: a Lanelet2 map with an eastbound road
(lanelets 101: x 0..150 m, 102: 150..300 m, at y = 0) crossed by a northbound one (201: y -100..0, 202: 0..100,
at x = 150), and one track file of three cars at constant speed:

- car 1 eastbound at 10 m/s from x = 50 m (reaches the crossing at 10 s);
- car 3 eastbound at 10 m/s 25 m behind car 1 (the same lane: a follower, no interaction);
- car 2 northbound at 8 m/s from y = -68 m (reaches the crossing at 8.5 s, 1.5 s before car 1: an interaction).

Every track runs over frames 1..151 (15 s). Coordinates relative to (X0, Y0).
"""

from __future__ import annotations

import math
from pathlib import Path

X0 = Y0 = 1000.0
HALF = 1.75
LOC = "DR_TEST_Cross"
FRAMES = range(1, 152)
# track id -> (x at the first frame, y at the first frame, vx, vy), relative to (X0, Y0)
CARS = {1: (50.0, 0.0, 10.0, 0.0), 3: (25.0, 0.0, 10.0, 0.0), 2: (150.0, -68.0, 0.0, 8.0)}
LENGTH, WIDTH = 4.5, 1.8


def logged_xy(tid: int, t: float) -> tuple[float, float]:
    """Where car ``tid`` is ``t`` seconds after the recording's first frame (world frame)."""
    x, y, vx, vy = CARS[tid]
    return X0 + x + vx * t, Y0 + y + vy * t


def _latlon(x: float, y: float) -> tuple[float, float]:
    import lanelet2

    gps = lanelet2.projection.UtmProjector(lanelet2.io.Origin(0.0, 0.0)).reverse(
        lanelet2.core.BasicPoint3d(x, y, 0.0))
    return gps.lat, gps.lon


def map_xml() -> str:
    """The two roads, each two lanelets one after the other (bounds 3.5 m apart)."""
    nodes = {1: (0, -HALF), 2: (150, -HALF), 3: (300, -HALF), 4: (0, HALF), 5: (150, HALF), 6: (300, HALF),
             11: (150 + HALF, -100), 12: (150 + HALF, 0), 13: (150 + HALF, 100), 14: (150 - HALF, -100),
             15: (150 - HALF, 0), 16: (150 - HALF, 100)}
    ways = {1001: [1, 2], 1002: [2, 3], 1003: [4, 5], 1004: [5, 6], 1011: [11, 12], 1012: [12, 13],
            1013: [14, 15], 1014: [15, 16]}
    lanelets = {101: (1003, 1001), 102: (1004, 1002), 201: (1013, 1011), 202: (1014, 1012)}
    out = ['<?xml version="1.0"?>', '<osm version="0.6" generator="test">']
    for nid, (x, y) in nodes.items():
        lat, lon = _latlon(X0 + x, Y0 + y)
        out.append(f'  <node id="{nid}" visible="true" version="1" lat="{lat:.12f}" lon="{lon:.12f}" />')
    for wid, refs in ways.items():
        out.append(f'  <way id="{wid}" visible="true" version="1">')
        out += [f'    <nd ref="{r}" />' for r in refs]
        out += ['    <tag k="subtype" v="solid" />', '    <tag k="type" v="line_thin" />', "  </way>"]
    for lid, (left, right) in lanelets.items():
        out += [f'  <relation id="{lid}" visible="true" version="1">',
                f'    <member type="way" ref="{left}" role="left" />',
                f'    <member type="way" ref="{right}" role="right" />',
                '    <tag k="subtype" v="road" />', '    <tag k="type" v="lanelet" />',
                '    <tag k="location" v="urban" />', '    <tag k="one_way" v="yes" />', "  </relation>"]
    return "\n".join(out + ["</osm>"]) + "\n"


def track_csv() -> str:
    rows = ["track_id,frame_id,timestamp_ms,agent_type,x,y,vx,vy,psi_rad,length,width"]
    for tid, (_, _, vx, vy) in CARS.items():
        for f in FRAMES:
            x, y = logged_xy(tid, (f - FRAMES[0]) * 0.1)
            rows.append(f"{tid},{f},{f * 100},car,{x:.3f},{y:.3f},{vx},{vy},{math.atan2(vy, vx):.6f},{LENGTH},"
                        f"{WIDTH}")
    return "\n".join(rows) + "\n"


def make_root(tmp_path: Path, numbers: tuple[str, ...] = ("000",), validation: tuple[str, ...] = ()) -> Path:
    """The dataset folder: the map, one track file per number, the validation list."""
    root = tmp_path / "interaction"
    (root / "maps").mkdir(parents=True)
    (root / "maps" / f"{LOC}.osm").write_text(map_xml())
    folder = root / "recorded_trackfiles" / LOC
    folder.mkdir(parents=True)
    for n in numbers:
        (folder / f"vehicle_tracks_{n}.csv").write_text(track_csv())
    listing = [LOC, *[f"vehicle_tracks_{n}" for n in validation]]
    (root / "recorded_trackfiles" / "validation-set-list.txt").write_text("\n".join(listing) + "\n")
    return root
