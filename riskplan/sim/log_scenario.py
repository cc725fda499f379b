"""Closed-loop scenarios cut from recordings: which recording, which recorded car is the ego, from when and for how
long. The recording itself is read from the user's copy of the dataset (never stored with the scenario)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml
from pydantic import Field, ValidationError
from scipy.spatial import cKDTree
from shapely.geometry import LineString, Point

from riskplan.config import StrictModel
from riskplan.data.interaction import lane_of_point
from riskplan.data.recording import Recording, Track
from riskplan.errors import UserError
from riskplan.maps.lane_graph import LaneGraph, arc_lengths


class LogScenario(StrictModel):
    """One scenario: car ``ego_id`` of recording ``vehicle_tracks_<recording>`` of ``location`` drives from
    ``start_s`` (seconds from the recording's first frame) for ``duration_s``; ``split``: ``test`` for the
    dataset's validation recordings (the reported set), ``tune`` for the rest."""

    location: str
    recording: str
    ego_id: str
    start_s: float = Field(ge=0.0)
    duration_s: float = Field(gt=0.0)
    split: str = "tune"

    @property
    def name(self) -> str:
        return f"{self.location}/{self.recording}/{self.ego_id}@{self.start_s:.1f}"


# ----------------------------------------------------------------------------------------------- the ego's route
ROUTE_GAP_LANES = 3  # matched lanes farther apart than this many successors are matching noise, not the route
ROUTE_MISMATCH_M = 5.0  # the route may miss the log's driven distance by this much (or 20 %)


def branches(graph: LaneGraph, a: str, b: str) -> bool:
    """Whether lanes ``a`` and ``b`` leave the same place (a shared predecessor, or starts within 1 m): the
    branches of a junction entry, which overlap where they begin."""
    la, lb = graph[a], graph[b]
    return bool(set(la.predecessors) & set(lb.predecessors)) or bool(
        np.linalg.norm(la.centerline[0] - lb.centerline[0]) < 1.0)


def ego_route(graph: LaneGraph, track: Track, first: int, last: int) -> list[str]:
    """The lanes a car's log drove from frame ``first`` to ``last``: the matched lanes (``lane_of_point``) in
    order, joined through the lanes between them. A matched lane that is a branch beside the last one (``branches``)
    replaces it: the log took that branch. Any other matched lane more than ``ROUTE_GAP_LANES`` lanes from the last
    one, or behind it, is matching noise (crossing lanelets overlap in junctions) and skipped."""
    route: list[str] = []
    for frame in range(first, last + 1):
        lane = lane_of_point(graph, *track.states[frame, :3])
        if lane is None or lane in route:
            continue
        if not route:
            route.append(lane)
            continue
        try:
            link = graph.route(route[-1], lane)
        except UserError:
            link = None
        if link is not None and len(link) - 1 <= ROUTE_GAP_LANES:
            route.extend(link[1:])
        elif branches(graph, route[-1], lane):
            route[-1] = lane
    if not route:
        raise UserError(f"track {track.agent_id} lies on no lane of map {graph.name!r}")
    return route


def route_explains_log(graph: LaneGraph, route: list[str], track: Track, first: int, last: int) -> bool:
    """Whether the route covers the log: from frame ``first`` to ``last`` the car's position advances along the
    route's centreline by what it drove, within ``ROUTE_MISMATCH_M`` or 20 % (else matching missed a lane)."""
    line = LineString(graph.route_centerline(route))
    xy = track.states[first : last + 1, :2]
    driven = float(arc_lengths(xy)[-1]) if len(xy) > 1 else 0.0
    along = line.project(Point(xy[-1])) - line.project(Point(xy[0]))
    return abs(along - driven) <= max(ROUTE_MISMATCH_M, 0.2 * driven)


# ------------------------------------------------------------------------------------------- the interaction filter
MEET_M = 1.5  # two recorded paths meet where a point of one comes this close to a point of the other
MEET_WITHIN_S = 3.0  # ... and the two cars pass there at most this far apart in time
APPROACH_M = 10.0  # both cars drove at least this far before the meeting point
APART_M = 2.0  # a car that came from farther than this off the other's path crossed or joined it
LEAD_S = 3.0  # a scenario starts this long before the ego reaches the meeting point
DURATION_S = 8.0
MIN_DRIVEN_M = 5.0  # the ego drives at least this far in the scenario


@dataclass(frozen=True)
class Meeting:
    """Car ``ego_id``'s recorded path is met by car ``other_id``'s: the ego is at the meeting point at
    ``ego_time_s``, the other at ``other_time_s`` (seconds from the recording's first frame)."""

    ego_id: str
    other_id: str
    ego_time_s: float
    other_time_s: float


def _car_paths(recording: Recording) -> dict[str, tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """Car id -> (its valid frames ``[n]``, positions ``[n, 2]``, arc lengths ``[n]``)."""
    out = {}
    for tid, track in recording.tracks.items():
        frames = np.flatnonzero(track.valid)
        if track.kind == "vehicle" and len(frames) > 1:
            xy = track.states[frames, :2]
            out[tid] = (frames, xy, arc_lengths(xy))
    return out


def meetings(recording: Recording) -> list[Meeting]:
    """Every pair of cars whose recorded paths cross or join within a few seconds: the filter of log scenarios.

    Car B meets car A where B's path first comes within ``MEET_M`` of A's (the earliest such point of A's path),
    when (1) they pass there at most ``MEET_WITHIN_S`` apart, (2) both had driven at least ``APPROACH_M`` to get
    there, and (3) one of them came from elsewhere: its position ``APPROACH_M`` before the meeting is farther than
    ``APART_M`` from every point of the other's path. (3) is what tells crossing and merging from following in one
    lane, where each car's earlier positions lie on the other's path."""
    paths = _car_paths(recording)
    ids = list(paths)
    if len(ids) < 2:
        return []
    owner = np.concatenate([np.full(len(paths[t][0]), k) for k, t in enumerate(ids)])
    index = np.concatenate([np.arange(len(paths[t][0])) for t in ids])
    tree = cKDTree(np.concatenate([paths[t][1] for t in ids]))
    trees = {t: cKDTree(paths[t][1]) for t in ids}
    dt = recording.dt

    def came_from_elsewhere(tid: str, j: int, other: str) -> bool:
        _, xy, s = paths[tid]
        back = np.array([np.interp(s[j] - APPROACH_M, s, xy[:, k]) for k in (0, 1)])
        return trees[other].query(back)[0] > APART_M

    out = []
    for a_k, a in enumerate(ids):
        frames_a, xy_a, s_a = paths[a]
        first: dict[int, tuple[int, int]] = {}  # other's position in ids -> (point of a, point of the other)
        for i, near in enumerate(tree.query_ball_point(xy_a, MEET_M)):
            for g in near:
                b_k = int(owner[g])
                if b_k != a_k and (b_k not in first or (first[b_k][0] == i and index[g] < first[b_k][1])):
                    first[b_k] = (i, int(index[g]))
        for b_k, (i, j) in sorted(first.items()):
            b = ids[b_k]
            frames_b, _, s_b = paths[b]
            if abs(frames_a[i] - frames_b[j]) * dt > MEET_WITHIN_S or min(s_a[i], s_b[j]) < APPROACH_M:
                continue
            if came_from_elsewhere(b, j, a) or came_from_elsewhere(a, i, b):
                out.append(Meeting(a, b, float(frames_a[i] * dt), float(frames_b[j] * dt)))
    return out


def scenarios_of(recording: Recording, location: str, number: str, split: str, duration_s: float = DURATION_S,
                 lead_s: float = LEAD_S) -> list[LogScenario]:
    """One scenario per car that meets another (``meetings``): it is the ego from ``lead_s`` before its earliest
    meeting for ``duration_s``, where its track covers that whole window, it drives at least ``MIN_DRIVEN_M`` and
    its route (``ego_route``) explains its log (``route_explains_log``)."""
    paths = _car_paths(recording)
    first: dict[str, float] = {}
    for m in meetings(recording):
        first[m.ego_id] = min(first.get(m.ego_id, np.inf), m.ego_time_s)
    out = []
    for ego_id, meet_s in sorted(first.items(), key=lambda kv: (kv[1], kv[0])):
        frames, _, s = paths[ego_id]
        start, end = int(round((meet_s - lead_s) / recording.dt)), int(round((meet_s - lead_s + duration_s) /
                                                                             recording.dt))
        if start < frames[0] or end > frames[-1] or s[end - frames[0]] - s[start - frames[0]] < MIN_DRIVEN_M:
            continue
        track = recording.tracks[ego_id]
        try:
            route = ego_route(recording.lane_graph, track, start, end)
        except UserError:
            continue
        if not route_explains_log(recording.lane_graph, route, track, start, end):
            continue
        out.append(LogScenario(location=location, recording=number, ego_id=ego_id,
                               start_s=round(start * recording.dt, 3), duration_s=duration_s, split=split))
    return out


def scenarios_from_dataset(root: Path, locations: list[str], duration_s: float = DURATION_S,
                           lead_s: float = LEAD_S) -> list[LogScenario]:
    """The scenarios (``scenarios_of``) of every recording of ``locations`` in the dataset at ``root``; the
    dataset's validation recordings give split ``test``, the rest ``tune``."""
    from riskplan.data.interaction import (
        VALIDATION_LIST,
        load_recording,
        read_validation_list,
        recordings_of,
    )

    validation = read_validation_list(root / "recorded_trackfiles" / VALIDATION_LIST)
    out = []
    for location in locations:
        numbers = recordings_of(root / "recorded_trackfiles" / location)
        if not numbers:
            raise UserError(f"no recordings of location {location!r} under {root / 'recorded_trackfiles'}")
        for number in numbers:
            split = "test" if (location, number) in validation else "tune"
            out += scenarios_of(load_recording(root, location, number), location, number, split, duration_s, lead_s)
    return out


def write_scenarios(scenarios: list[LogScenario], path: Path) -> Path:
    """``path`` (YAML): ``scenarios:`` a list of the scenarios' fields."""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(yaml.safe_dump({"scenarios": [s.model_dump() for s in scenarios]}, sort_keys=False))
    return path


def read_scenarios(path: Path) -> list[LogScenario]:
    """The scenarios of a file ``write_scenarios`` wrote (UserError when missing or malformed)."""
    if not path.is_file():
        raise UserError(f"log scenario file not found: {path}")
    try:
        return [LogScenario(**entry) for entry in yaml.safe_load(path.read_text())["scenarios"]]
    except (yaml.YAMLError, KeyError, TypeError, ValidationError) as exc:
        raise UserError(f"{path} is not a log scenario list ({type(exc).__name__}): write it with "
                        "`riskplan scenario from-log`") from None
