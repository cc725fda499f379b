"""Per-episode traffic: every vehicle's route, depart, desired speed and rule-breaking drawn from the seed, written
as a SUMO route file (vTypes, routes, vehicles) that ``SumoSimulation`` loads.

The rule breaking itself is applied by ``SumoSimulation`` through each vehicle's speed mode: ignoring right of way
clears bit 3 (yield to foes approaching the junction: it still yields to vehicles already on it); ignoring the
leader clears bit 0 (safe speed) and commands the desired speed each step.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass

import numpy as np

from riskplan.sim.scenario import ScenarioSpec, TrafficGroup, VehicleTypeSpec

EGO_ID = "ego"
EGO_TYPE = "ego"
TRAFFIC_TYPE = "traffic"


@dataclass(frozen=True)
class TrafficVehicle:
    """One drawn traffic vehicle."""

    id: str
    group: str
    edges: tuple[str, ...]
    depart_time: float
    depart_pos: float
    speed: float
    ignores_leader: bool
    ignores_right_of_way: bool
    aggressive: bool = False
    depart_lane: str = "first"


INSERTION_TOLERANCE_S = 0.5  # a vehicle inserted later than this after its depart time is not as specified


@dataclass(frozen=True)
class Insertion:
    """When a scheduled vehicle was due (``due_s``, episode seconds) and when SUMO inserted it (``inserted_s``;
    None: never, SUMO found no room)."""

    vehicle_id: str
    due_s: float
    inserted_s: float | None

    @property
    def as_specified(self) -> bool:
        return self.inserted_s is not None and self.inserted_s - self.due_s <= INSERTION_TOLERANCE_S

    def describe(self) -> str:
        """``"from_east.1: due 0.80 s, never inserted"`` or ``"...: due 0.80 s, inserted 2.30 s"``."""
        when = "never inserted" if self.inserted_s is None else f"inserted {self.inserted_s:.2f} s"
        return f"{self.vehicle_id}: due {self.due_s:.2f} s, {when}"


def _uniform(rng: np.random.Generator, bounds: tuple[float, float]) -> float:
    return float(rng.uniform(bounds[0], bounds[1]))


def _draw_group(group: TrafficGroup, spec: ScenarioSpec, rng: np.random.Generator) -> list[TrafficVehicle]:
    weights = np.array([c.probability for c in group.routes])
    p_leader = spec.behaviour.p_ignore_leader if group.p_ignore_leader is None else group.p_ignore_leader
    p_row = spec.behaviour.p_ignore_right_of_way if group.p_ignore_right_of_way is None else group.p_ignore_right_of_way
    depart_time = _uniform(rng, group.depart_time)
    pos = _uniform(rng, group.depart_pos)
    out = []
    for k in range(group.count):
        if k > 0:
            pos -= _uniform(rng, group.spacing)
        route = group.routes[int(rng.choice(len(weights), p=weights / weights.sum()))]
        out.append(
            TrafficVehicle(
                id=f"{group.name}.{k}",
                group=group.name,
                edges=tuple(route.edges),
                depart_time=depart_time,
                depart_pos=pos,
                speed=_uniform(rng, group.speed),
                ignores_leader=bool(rng.random() < p_leader),
                ignores_right_of_way=bool(rng.random() < p_row),
                aggressive=group.aggressive,
                depart_lane=group.depart_lane,
            )
        )
    return out


def draw_traffic(spec: ScenarioSpec, seed: int) -> list[TrafficVehicle]:
    """All traffic vehicles of one episode; the same seed gives the same vehicles."""
    rng = np.random.default_rng(seed)
    return [v for group in spec.traffic for v in _draw_group(group, spec, rng)]


def _vtype(parent: ET.Element, type_id: str, t: VehicleTypeSpec, length: float, width: float,
           max_speed: float = 55.56) -> None:
    ET.SubElement(parent, "vType", id=type_id, vClass="passenger", length=f"{length}", width=f"{width}",
                  accel=f"{t.accel}", decel=f"{t.decel}", emergencyDecel=f"{t.emergency_decel}",
                  minGap=f"{t.min_gap}", tau=f"{t.tau}", sigma=f"{t.sigma}", speedDev="0",
                  maxSpeed=f"{max_speed}")  # fmt: skip


def route_file_xml(
    spec: ScenarioSpec, ego_edges: list[str], ego_depart_pos: float, traffic: list[TrafficVehicle],
    lane_speed: dict[str, float],
) -> str:
    """The episode's SUMO route file (vehicles sorted by depart time, as SUMO requires). Desired speeds become
    per-vehicle speed factors over the limit of the vehicle's first lane (``lane_speed`` by edge)."""
    vt, ego = spec.vehicle_type, spec.ego
    root = ET.Element("routes")
    _vtype(root, TRAFFIC_TYPE, vt, vt.length, vt.width)
    _vtype(root, EGO_TYPE, vt, ego.length, ego.width, ego.max_speed)  # binds only when SUMO drives the ego
    ET.SubElement(root, "route", id="ego_route", edges=" ".join(ego_edges))
    ET.SubElement(root, "vehicle", id=EGO_ID, type=EGO_TYPE, route="ego_route", depart="0",
                  departPos=f"{ego_depart_pos:.3f}", departSpeed=f"{ego.speed:.3f}", departLane="first")  # fmt: skip
    for v in sorted(traffic, key=lambda v: v.depart_time):
        element = ET.SubElement(
            root, "vehicle", id=v.id, type=TRAFFIC_TYPE, depart=f"{v.depart_time:.2f}", departPos=f"{v.depart_pos:.2f}",
            departSpeed=f"{v.speed:.3f}", speedFactor=f"{v.speed / lane_speed[v.edges[0]]:.4f}",
            departLane=v.depart_lane, insertionChecks="collision",
        )  # fmt: skip
        ET.SubElement(element, "route", edges=" ".join(v.edges))
    ET.indent(root)
    return ET.tostring(root, encoding="unicode") + "\n"
