"""Closed-loop scenarios cut from recordings: which recording, which recorded car is the ego, from when and for how
long. The recording itself is read from the user's copy of the dataset (never stored with the scenario)."""

from __future__ import annotations

from pydantic import Field

from riskplan.config import StrictModel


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
