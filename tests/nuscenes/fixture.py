"""Writes a small but valid nuScenes-format dataroot (metadata tables, map expansion v1.3, prediction split).

The road: lane A runs east 50 m and ends at a junction; connector C1 goes straight on into lane B (east), connector
C2 turns left on a 10 m radius arc into lane D (north). Vehicles drive along these routes at constant speed for 20
keyframes (2 Hz, 9.5 s), so every sample at keyframes 4..7 has 2 s of history and 6 s of future. Geometry is known
in closed form here, so the tests can check the adapter and the sample builder against it.
"""

from __future__ import annotations

import hashlib
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from PIL import Image
from pyquaternion import Quaternion

MAP_NAME = "boston-seaport"
ALL_MAPS = ("singapore-onenorth", "singapore-hollandvillage", "singapore-queenstown", "boston-seaport")
KEYFRAMES = 20
DT_US = 500_000
TOKEN_KEYFRAMES = (4, 5, 6, 7)
RADIUS = 10.0
X0, Y0 = 300.0, 400.0  # west end of lane A
JUNCTION_X = X0 + 50.0  # where lane A ends
# Scene names from the devkit's hard-coded splits: train = train[200:], train_val = train[:200].
SCENES_BY_VERSION = {
    "v1.0-trainval": {"train": ["scene-0301", "scene-0302"], "train_val": ["scene-0001"], "val": ["scene-0003"]},
    "v1.0-mini": {"mini_train": ["scene-0061", "scene-0553"], "mini_val": ["scene-0103"]},
}


def token(*parts: object) -> str:
    """A deterministic 32-hex token, like nuScenes'."""
    return hashlib.md5("/".join(map(str, parts)).encode()).hexdigest()


def straight(x0: float, y0: float, yaw: float, length: float) -> dict:
    """Arcline path of a straight segment (shape LSL with zero-length arcs, as in the map expansion)."""
    x1, y1 = x0 + length * math.cos(yaw), y0 + length * math.sin(yaw)
    return {"start_pose": [x0, y0, yaw], "end_pose": [x1, y1, yaw], "shape": "LSL", "radius": 999.0,
            "segment_length": [0.0, length, 0.0]}


def left_arc(x0: float, y0: float, yaw: float, radius: float, angle: float) -> dict:
    """Arcline path of a left turn by ``angle`` on ``radius`` (first segment only)."""
    cx, cy = x0 - radius * math.sin(yaw), y0 + radius * math.cos(yaw)
    end_yaw = yaw + angle
    x1, y1 = cx + radius * math.sin(end_yaw), cy - radius * math.cos(end_yaw)
    return {"start_pose": [x0, y0, yaw], "end_pose": [x1, y1, end_yaw], "shape": "LSL", "radius": radius,
            "segment_length": [radius * angle, 0.0, 0.0]}


# Lane id -> (arcline path, outgoing lane ids, is connector). Ids are readable tokens.
LANES = {
    "lane_A": (straight(X0, Y0, 0.0, 50.0), ["conn_C1", "conn_C2"], False),
    "conn_C1": (straight(JUNCTION_X, Y0, 0.0, 20.0), ["lane_B"], True),
    "conn_C2": (left_arc(JUNCTION_X, Y0, 0.0, RADIUS, math.pi / 2), ["lane_D"], True),
    "lane_B": (straight(JUNCTION_X + 20.0, Y0, 0.0, 50.0), [], False),
    "lane_D": (straight(JUNCTION_X + RADIUS, Y0 + RADIUS, math.pi / 2, 50.0), [], False),
}
ROUTES = {"straight": ["lane_A", "conn_C1", "lane_B"], "left": ["lane_A", "conn_C2", "lane_D"]}
# Drivable area: the east-west road and the northern arm (a T), 12 m wide.
DRIVABLE = [(X0 - 5, Y0 - 6), (JUNCTION_X + 75, Y0 - 6), (JUNCTION_X + 75, Y0 + 6), (JUNCTION_X + 16, Y0 + 6),
            (JUNCTION_X + 16, Y0 + 65), (JUNCTION_X + 4, Y0 + 65), (JUNCTION_X + 4, Y0 + 6), (X0 - 5, Y0 + 6)]


def route_pose(route: str, s: float) -> tuple[float, float, float]:
    """Closed-form pose (x, y, yaw) at arc length ``s`` along a route (clamped to its end)."""
    if s <= 50.0:
        return X0 + s, Y0, 0.0
    u = s - 50.0
    if route == "straight":
        return JUNCTION_X + min(u, 70.0), Y0, 0.0
    arc = RADIUS * math.pi / 2
    if u <= arc:
        phi = u / RADIUS
        return JUNCTION_X + RADIUS * math.sin(phi), Y0 + RADIUS * (1 - math.cos(phi)), phi
    return JUNCTION_X + RADIUS, Y0 + RADIUS + min(u - arc, 50.0), math.pi / 2


@dataclass
class Vehicle:
    """A fixture vehicle: route, start arc length and constant speed."""

    name: str
    route: str
    s0: float
    speed: float

    def pose(self, k: int) -> tuple[float, float, float]:
        return route_pose(self.route, self.s0 + self.speed * k * DT_US * 1e-6)


def scene_vehicles(scene_index: int) -> list[Vehicle]:
    """Four vehicles per scene; speeds vary a little between scenes."""
    dv = 0.5 * scene_index
    return [
        Vehicle("car_straight", "straight", 0.0, 8.0 + dv),
        Vehicle("car_left", "left", 12.0, 5.0 + dv),
        Vehicle("car_slow", "left", 70.0, 2.0),
        Vehicle("car_turning", "left", 40.0, 4.0),  # in the left-turn arc during the token keyframes
    ]


@dataclass
class Dataroot:
    """What the fixture wrote: the folder, the version, and the challenge tokens per split."""

    path: Path
    version: str
    tokens: dict[str, list[str]] = field(default_factory=dict)
    scenes: dict[str, list[str]] = field(default_factory=dict)
    vehicles: dict[str, list[Vehicle]] = field(default_factory=dict)  # by scene name


def _node_polygon(map_json: dict, name: str, coords: list[tuple[float, float]]) -> str:
    """Add nodes and a polygon record to the map JSON; return the polygon token."""
    node_tokens = []
    for i, (x, y) in enumerate(coords):
        nt = token(name, "node", i)
        map_json["node"].append({"token": nt, "x": float(x), "y": float(y)})
        node_tokens.append(nt)
    pt = token(name, "polygon")
    map_json["polygon"].append({"token": pt, "exterior_node_tokens": node_tokens, "holes": []})
    return pt


def _lane_outline(poses: np.ndarray, half_width: float = 1.75) -> list[tuple[float, float]]:
    """A lane polygon: the centerline offset left, then right in reverse."""
    normal = np.stack([-np.sin(poses[:, 2]), np.cos(poses[:, 2])], axis=1)
    left = poses[:, :2] + half_width * normal
    right = poses[:, :2] - half_width * normal
    return [tuple(p) for p in np.concatenate([left, right[::-1]])]


def map_expansion(with_roads: bool) -> dict:
    """Map expansion v1.3 JSON: every layer NuScenesMap reads; the roads only for the fixture's map."""
    from nuscenes.map_expansion.arcline_path_utils import discretize_lane

    layers = ["polygon", "line", "node", "drivable_area", "road_segment", "road_block", "lane", "ped_crossing",
              "walkway", "stop_line", "carpark_area", "road_divider", "lane_divider", "traffic_light",
              "lane_connector"]
    m: dict = {"version": "1.3", "canvas_edge": [3000.0, 3000.0], **{k: [] for k in layers},
               "arcline_path_3": {}, "connectivity": {}}
    if not with_roads:
        return m
    m["drivable_area"].append({"token": token("drivable"), "polygon_tokens": [_node_polygon(m, "drivable", DRIVABLE)]})
    incoming: dict[str, list[str]] = {lid: [] for lid in LANES}
    for lid, (_, outgoing, _) in LANES.items():
        for out in outgoing:
            incoming[out].append(lid)
    for lid, (path, outgoing, is_connector) in LANES.items():
        poses = np.array(discretize_lane([path], 1.0))
        polygon = _node_polygon(m, lid, _lane_outline(poses))
        if is_connector:
            m["lane_connector"].append({"token": lid, "polygon_token": polygon})
        else:
            m["lane"].append({"token": lid, "polygon_token": polygon, "lane_type": "CAR",
                              "from_edge_line_token": None, "to_edge_line_token": None,
                              "left_lane_divider_segments": [], "right_lane_divider_segments": []})
        m["arcline_path_3"][lid] = [path]
        m["connectivity"][lid] = {"incoming": incoming[lid], "outgoing": outgoing}
    return m


def _quaternion(yaw: float) -> list[float]:
    return list(Quaternion(axis=[0.0, 0.0, 1.0], angle=yaw).elements)


def build_dataroot(root: Path, version: str = "v1.0-trainval") -> Dataroot:
    """Write the dataroot under ``root`` and return what is in it."""
    root = Path(root)
    tables: dict[str, list[dict]] = {name: [] for name in (
        "category", "attribute", "visibility", "instance", "sensor", "calibrated_sensor", "ego_pose", "log",
        "scene", "sample", "sample_data", "sample_annotation", "map")}
    cat = token("category", "car")
    tables["category"].append({"token": cat, "name": "vehicle.car", "description": "Vehicle designed primarily for "
                               "personal use.", "index": 17})
    tables["attribute"].append({"token": token("attribute", "moving"), "name": "vehicle.moving", "description": ""})
    tables["visibility"].append({"token": "4", "level": "v80-100", "description": "visibility of whole object"})
    sensor = token("sensor", "lidar")
    tables["sensor"].append({"token": sensor, "channel": "LIDAR_TOP", "modality": "lidar"})
    calib = token("calibrated_sensor", "lidar")
    tables["calibrated_sensor"].append({"token": calib, "sensor_token": sensor, "translation": [0.94, 0.0, 1.84],
                                        "rotation": [1.0, 0.0, 0.0, 0.0], "camera_intrinsic": []})
    log = token("log", MAP_NAME)
    tables["log"].append({"token": log, "logfile": "n008-fixture", "vehicle": "n008", "date_captured": "2018-08-01",
                          "location": MAP_NAME})
    map_png = f"maps/{token('map', MAP_NAME)}.png"
    tables["map"].append({"token": token("map", MAP_NAME), "log_tokens": [log], "category": "semantic_prior",
                          "filename": map_png})

    out = Dataroot(path=root, version=version)
    prediction_scenes: dict[str, list[str]] = {}
    scene_index = 0
    for split, names in SCENES_BY_VERSION[version].items():
        out.tokens[split] = []
        out.scenes[split] = list(names)
        for name in names:
            vehicles = scene_vehicles(scene_index)
            out.vehicles[name] = vehicles
            tokens = _write_scene(tables, name, scene_index, log, cat, calib, vehicles)
            prediction_scenes[name] = tokens
            out.tokens[split].extend(tokens)
            scene_index += 1

    (root / version).mkdir(parents=True, exist_ok=True)
    for name, rows in tables.items():
        (root / version / f"{name}.json").write_text(json.dumps(rows))
    (root / "maps" / "expansion").mkdir(parents=True, exist_ok=True)
    (root / "maps" / "prediction").mkdir(parents=True, exist_ok=True)
    Image.fromarray(np.zeros((8, 8), np.uint8)).save(root / map_png)
    for map_name in ALL_MAPS:
        (root / "maps" / "expansion" / f"{map_name}.json").write_text(json.dumps(map_expansion(map_name == MAP_NAME)))
    (root / "maps" / "prediction" / "prediction_scenes.json").write_text(json.dumps(prediction_scenes))
    return out


def _write_scene(tables: dict, name: str, scene_index: int, log: str, cat: str, calib: str,
                 vehicles: list[Vehicle]) -> list[str]:
    """Add one scene's samples, ego poses, lidar keyframes, instances and annotations; return its challenge tokens."""
    scene = token("scene", name)
    samples = [token(name, "sample", k) for k in range(KEYFRAMES)]
    t_start = 1_533_000_000_000_000 + scene_index * 100_000_000
    for k, st in enumerate(samples):
        ts = t_start + k * DT_US
        tables["sample"].append({"token": st, "timestamp": ts, "scene_token": scene,
                                 "prev": samples[k - 1] if k else "",
                                 "next": samples[k + 1] if k + 1 < KEYFRAMES else ""})
        ego = token(name, "ego_pose", k)
        tables["ego_pose"].append({"token": ego, "timestamp": ts, "translation": [X0 - 20.0, Y0 - 3.0, 0.0],
                                   "rotation": _quaternion(0.0)})
        tables["sample_data"].append({"token": token(name, "sample_data", k), "sample_token": st,
                                      "ego_pose_token": ego, "calibrated_sensor_token": calib, "timestamp": ts,
                                      "fileformat": "pcd", "is_key_frame": True, "height": 0, "width": 0,
                                      "filename": f"samples/LIDAR_TOP/{name}_{k}.pcd.bin",
                                      "prev": token(name, "sample_data", k - 1) if k else "",
                                      "next": token(name, "sample_data", k + 1) if k + 1 < KEYFRAMES else ""})
    tables["scene"].append({"token": scene, "log_token": log, "nbr_samples": KEYFRAMES, "name": name,
                            "first_sample_token": samples[0], "last_sample_token": samples[-1],
                            "description": "fixture scene"})
    challenge_tokens = []
    for vehicle in vehicles:
        inst = token(name, vehicle.name)
        anns = [token(name, vehicle.name, "ann", k) for k in range(KEYFRAMES)]
        tables["instance"].append({"token": inst, "category_token": cat, "nbr_annotations": KEYFRAMES,
                                   "first_annotation_token": anns[0], "last_annotation_token": anns[-1]})
        for k, at in enumerate(anns):
            x, y, yaw = vehicle.pose(k)
            tables["sample_annotation"].append({
                "token": at, "sample_token": samples[k], "instance_token": inst, "visibility_token": "4",
                "attribute_tokens": [token("attribute", "moving")], "translation": [x, y, 0.8],
                "size": [1.9, 4.6, 1.6], "rotation": _quaternion(yaw), "num_lidar_pts": 50, "num_radar_pts": 2,
                "prev": anns[k - 1] if k else "", "next": anns[k + 1] if k + 1 < KEYFRAMES else ""})
        challenge_tokens.extend(f"{inst}_{samples[k]}" for k in TOKEN_KEYFRAMES)
    return challenge_tokens
