"""Build a ``LaneGraph`` from a SUMO network (``.net.xml``), junction-internal lanes included.

All SUMO specifics of the map live here: sumolib reading, via-lanes through junctions, vehicle-class filtering.
"""

from __future__ import annotations

from pathlib import Path

import sumolib

from riskplan.errors import UserError
from riskplan.maps.lane_graph import Lane, LaneGraph


def _successors(lane) -> list[str]:
    """Next lanes of a SUMO lane: the junction-internal via-lane of each connection, else its target lane."""
    out = []
    for conn in lane.getOutgoing():
        via = conn.getViaLaneID()
        out.append(via if via else conn.getToLane().getID())
    return out


def edge_of(lane_id: str) -> str:
    """The SUMO edge of a lane id (``E2C_1`` -> ``E2C``, junction lane ``:C_3_0`` -> ``:C_3``)."""
    return lane_id.rsplit("_", 1)[0]


def route_edges(lane_ids: list[str]) -> list[str]:
    """The normal SUMO edges a lane route runs along, in order (junction lanes skipped, a lane change's two lanes
    of one edge counted once): what a SUMO route of that path lists."""
    return list(dict.fromkeys(edge_of(lid) for lid in lane_ids if not lid.startswith(":")))


def _neighbours(lane, vclass: str) -> list[str]:
    """The lanes right and left of a lane on the same normal edge (same direction) that ``vclass`` may use."""
    edge = lane.getEdge()
    if edge.getFunction() == "internal":
        return []
    index, lanes = lane.getIndex(), edge.getLanes()
    return [lanes[i].getID() for i in (index - 1, index + 1) if 0 <= i < len(lanes) and lanes[i].allows(vclass)]


def load_sumo_net(path: str | Path, vclass: str = "passenger") -> LaneGraph:
    """Read ``path`` with sumolib (internal lanes on) and keep the lanes ``vclass`` may use."""
    path = Path(path)
    if not path.is_file():
        raise UserError(f"SUMO network not found: {path} (build it with netconvert, see the scenario's README)")
    try:
        net = sumolib.net.readNet(str(path), withInternal=True)
    except Exception as exc:  # sumolib raises bare SAX/parse errors
        raise UserError(f"could not read SUMO network {path}: {exc}") from exc
    lanes = []
    for edge in net.getEdges(withInternal=True):
        for lane in edge.getLanes():
            if not lane.allows(vclass):
                continue
            shape = lane.getShape()
            if len(shape) < 2:
                continue
            lanes.append(
                Lane(
                    id=lane.getID(),
                    centerline=shape,
                    width=float(lane.getWidth()),
                    speed_limit=float(lane.getSpeed()),
                    successors=_successors(lane),
                    is_junction=edge.getFunction() == "internal",
                    neighbours=_neighbours(lane, vclass),
                )
            )
    if not lanes:
        raise UserError(f"SUMO network {path} has no lanes for vehicle class {vclass!r}")
    return LaneGraph(lanes, name=path.stem.replace(".net", ""))
