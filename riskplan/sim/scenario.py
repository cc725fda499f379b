"""Scenario definitions: a folder under ``riskplan/scenarios/<name>/`` with a SUMO net and a ``scenario.yaml``.

Adding a scenario means adding a folder (node/edge XML, the generated net, the yaml); no code changes. The yaml is
validated against ``ScenarioSpec`` (defaults in code, unknown keys rejected).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from pydantic import Field, PrivateAttr, field_validator, model_validator

from riskplan.config import StrictModel, load_config
from riskplan.errors import UserError
from riskplan.maps.sumo_adapter import edge_of, load_sumo_net

SCENARIO_ROOT = Path(__file__).resolve().parent.parent / "scenarios"
SCENARIO_FILE = "scenario.yaml"


def _check_range(value: tuple[float, float]) -> tuple[float, float]:
    if value[0] > value[1]:
        raise ValueError(f"range [{value[0]}, {value[1]}] must have low <= high")
    return value


class EgoSpec(StrictModel):
    """Where the ego starts, its body and its physical limits (the simulator clips controls to these)."""

    lane: str
    pos: float = Field(-11.0, description="front bumper position along the lane (m); negative counts from its end")
    speed: float = Field(0.0, ge=0.0)
    length: float = 4.5
    width: float = 1.8
    wheelbase: float = 2.7
    rear_overhang: float = Field(0.9, description="rear bumper to rear axle (the state's reference point), m")
    max_speed: float = Field(10.0, gt=0.0, description="cap on top of the lanes' speed limits, m/s")
    max_accel: float = 3.0
    max_decel: float = 6.0
    max_steer: float = 0.6
    max_steer_rate: float = 1.0


class GoalSpec(StrictModel):
    """The ego's goal: the route ends on ``lane``; reached once the rear axle is ``distance`` m into it."""

    lane: str
    distance: float = Field(8.0, ge=0.0)


class RouteChoice(StrictModel):
    """One possible route (SUMO edge ids) of a traffic vehicle, drawn with weight ``probability``."""

    edges: list[str] = Field(min_length=1)
    probability: float = Field(1.0, gt=0.0)


class TrafficGroup(StrictModel):
    """``count`` vehicles drawn per episode. The first departs at a time drawn from ``depart_time`` at a position
    drawn from ``depart_pos`` (m along its first edge); each further one departs at the same time ``spacing`` m
    further back. Each vehicle draws its route, desired speed and behaviour on its own."""

    name: str
    count: int = Field(1, ge=1)
    routes: list[RouteChoice] = Field(min_length=1)
    depart_time: tuple[float, float] = (0.0, 0.0)
    depart_pos: tuple[float, float] = (0.0, 0.0)
    spacing: tuple[float, float] = (20.0, 30.0)
    speed: tuple[float, float] = Field((8.0, 10.0), description="desired (and depart) speed range, m/s")
    p_ignore_leader: float | None = Field(None, ge=0.0, le=1.0, description="overrides behaviour.p_ignore_leader")
    p_ignore_right_of_way: float | None = Field(None, ge=0.0, le=1.0)
    aggressive: bool = Field(
        False, description="ignores every vehicle, the ego included, and drives at its desired speed regardless"
    )
    depart_lane: str = Field(
        "first", pattern=r"^(\d+|first|best|free|random|allowed)$",
        description="SUMO departLane on the first edge: a lane index, or first/best/free/random/allowed",
    )

    _ranges = field_validator("depart_time", "depart_pos", "spacing", "speed")(_check_range)

    @model_validator(mode="after")
    def _platoon_fits_its_edge(self) -> TrafficGroup:
        """Every platoon member must start on the first edge (one drawn behind its start was put at 0 m, on top of
        the one ahead: SUMO then inserted it late and the episode's traffic was invalid)."""
        behind = self.depart_pos[0] - (self.count - 1) * self.spacing[1]
        if behind < 0:
            raise ValueError(f"group {self.name!r}: its last vehicle can start {-behind:.1f} m before its first edge "
                             f"(depart_pos {self.depart_pos[0]} - ({self.count} - 1) x spacing {self.spacing[1]}); "
                             "raise depart_pos, lower spacing or start a separate group on the edge before")
        return self


class BehaviourSpec(StrictModel):
    """How traffic breaks the rules (paper: ignores other vehicles 50 %, right of way 100 %). A vehicle that
    ignores leaders drives through other traffic and junction foes but still follows the ego ahead on its lane."""

    p_ignore_leader: float = Field(0.5, ge=0.0, le=1.0)
    p_ignore_right_of_way: float = Field(1.0, ge=0.0, le=1.0)


class VehicleTypeSpec(StrictModel):
    """SUMO vType parameters of traffic vehicles (Krauss car-following)."""

    length: float = 4.5
    width: float = 1.8
    accel: float = 2.6
    decel: float = 4.5
    emergency_decel: float = 9.0
    min_gap: float = 2.0
    tau: float = 1.0
    sigma: float = Field(0.0, ge=0.0, le=1.0, description="Krauss driver imperfection (0: deterministic)")


class ScenarioSpec(StrictModel):
    """A closed-loop scenario: net, ego start and goal, time limit, traffic and its behaviour."""

    name: str = ""
    description: str = ""
    net: str = Field(description="SUMO .net.xml, relative to the scenario folder")
    ego: EgoSpec
    goal: GoalSpec
    time_limit: float = Field(20.0, gt=0.0)
    dt: float = Field(0.05, gt=0.0)
    traffic: list[TrafficGroup] = []
    behaviour: BehaviourSpec = BehaviourSpec()
    vehicle_type: VehicleTypeSpec = VehicleTypeSpec()

    _folder: Path | None = PrivateAttr(None)

    @model_validator(mode="after")
    def _unique_group_names(self) -> "ScenarioSpec":
        names = [g.name for g in self.traffic]
        if len(set(names)) != len(names):
            raise ValueError(f"traffic group names must be unique, got {names}")
        return self

    @property
    def net_path(self) -> Path:
        """The net file: absolute as given, else relative to the scenario folder (or the working directory)."""
        path = Path(self.net)
        if path.is_absolute() or self._folder is None:
            return path
        return self._folder / path


def list_scenarios() -> list[str]:
    """Names of the built-in scenarios (folders under ``riskplan/scenarios`` that hold a scenario.yaml)."""
    return sorted(p.parent.name for p in SCENARIO_ROOT.glob(f"*/{SCENARIO_FILE}"))


def scenario_file(name_or_path: str | Path) -> Path:
    """The scenario YAML that ``name_or_path`` (a library name, a YAML file or a folder holding one) names."""
    path = Path(name_or_path)
    if path.suffix in (".yaml", ".yml") or path.is_file():
        if not path.is_file():
            raise UserError(f"scenario file not found: {path}")
        return path
    if path.is_dir() and (path / SCENARIO_FILE).is_file():
        return path / SCENARIO_FILE
    candidate = SCENARIO_ROOT / str(name_or_path) / SCENARIO_FILE
    if not candidate.is_file():
        raise UserError(f"unknown scenario {str(name_or_path)!r}; available: {', '.join(list_scenarios())}")
    return candidate


def _check_net(spec: ScenarioSpec, source: Path) -> None:
    """The net exists and holds the lanes and edges the spec names."""
    if not spec.net_path.is_file():
        raise UserError(
            f"scenario {source}: net file {spec.net_path} not found (run `python -m riskplan.sim.build_nets`)"
        )
    lanes = load_sumo_net(spec.net_path).lanes
    for what, lane in (("ego.lane", spec.ego.lane), ("goal.lane", spec.goal.lane)):
        if lane not in lanes:
            raise UserError(f"scenario {source}: {what} {lane!r} is not a lane of {spec.net_path.name}")
    next_edges = _next_edges(lanes)
    for group in spec.traffic:
        for choice in group.routes:
            unknown = [e for e in choice.edges if e not in next_edges]
            if unknown:
                raise UserError(f"scenario {source}: traffic group {group.name!r} uses unknown edges {unknown}")
            for a, b in zip(choice.edges, choice.edges[1:]):
                if b not in next_edges[a]:
                    raise UserError(f"scenario {source}: traffic group {group.name!r}: no connection from {a} to {b}")


def _next_edges(lanes: dict) -> dict[str, set[str]]:
    """For every normal edge, the normal edges reachable from it through junction lanes."""
    out: dict[str, set[str]] = {}
    for lane in lanes.values():
        if lane.is_junction:
            continue
        reached = out.setdefault(edge_of(lane.id), set())
        stack = list(lane.successors)
        while stack:
            nxt = lanes[stack.pop()]
            if nxt.is_junction:
                stack.extend(nxt.successors)
            else:
                reached.add(edge_of(nxt.id))
    return out


def load_scenario(name_or_path: str | Path, overrides: dict[str, Any] | None = None) -> ScenarioSpec:
    """A built-in scenario by name, or a scenario yaml (or its folder) by path; ``overrides`` merge over the yaml."""
    source = scenario_file(name_or_path)
    spec = load_config(ScenarioSpec, source, overrides)
    spec._folder = source.resolve().parent
    if not spec.name:
        spec.name = source.parent.name
    _check_net(spec, source)
    return spec
