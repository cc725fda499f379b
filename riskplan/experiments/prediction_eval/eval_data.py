"""What the prediction evaluation scores: the request a source answers and the data it returns (kept apart from the
source registry, which imports the sources that build these)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from riskplan.data.sample import Sample
from riskplan.maps.lane_graph import LaneGraph
from riskplan.prediction.base import AgentPrediction


@dataclass
class SourceRequest:
    """What the user asked for: ``data`` (a cache folder or dataset root), ``split``, and source-specific
    ``options`` (e.g. a submission file)."""

    data: Path
    split: str
    options: dict[str, Any] = field(default_factory=dict)


@dataclass
class EvalData:
    """Samples to score, the lane graphs they were built on (by ``Sample.map_id``), predictions that came with
    the source (method name -> one ``AgentPrediction`` per sample, in the sample's target frame) and the samples' step
    ``dt`` (s; the baselines roll out on it)."""

    samples: list[Sample]
    lane_graphs: dict[str, LaneGraph]
    predictions: dict[str, list[AgentPrediction]] = field(default_factory=dict)
    description: dict[str, Any] = field(default_factory=dict)
    dt: float = 0.5
