"""Run folders: appending and reading episode lines, repairing a half-written line, refusing another config, and
the summary tables."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from riskplan.config import load_config
from riskplan.errors import UserError
from riskplan.experiments.config import SimulationConfig
from riskplan.experiments.metrics import summarize
from riskplan.experiments.results import RunFolder, csv_table, markdown_table

from .records_fixture import episode_line


def test_append_and_read_back(tmp_path):
    folder = RunFolder(tmp_path / "run")
    folder.start(SimulationConfig(scenario="merge", episodes=3))
    folder.append(episode_line(0, "success", 7.0, 4.0))
    folder.append(episode_line(1, "timeout", 25.0, 0.5))
    assert folder.done_seeds() == {0, 1}
    assert [e.outcome for e in folder.episodes()] == ["success", "timeout"]
    info = json.loads((tmp_path / "run" / "run.json").read_text())
    assert info["config"]["scenario"] == "merge" and info["seed"] == 0
    assert info["riskplan_version"] and "platform" in info["machine"]


def test_half_written_line_is_dropped_on_restart(tmp_path):
    folder = RunFolder(tmp_path / "run")
    config = SimulationConfig(scenario="merge", episodes=3)
    folder.start(config)
    folder.append(episode_line(0, "success", 7.0, 4.0))
    full = episode_line(1, "success", 8.0, 4.0).model_dump_json()
    with folder.episodes_path.open("a") as fh:
        fh.write(full[: len(full) // 2])  # a crash in the middle of writing seed 1
    assert folder.done_seeds() == {0}
    folder.start(config)  # the rerun
    folder.append(episode_line(2, "success", 9.0, 4.0))
    assert [e.seed for e in folder.episodes()] == [0, 2]


def test_other_config_in_the_same_folder_is_refused(tmp_path):
    folder = RunFolder(tmp_path / "run")
    folder.start(SimulationConfig(scenario="merge", episodes=3))
    folder.start(SimulationConfig(scenario="merge", episodes=30))  # more episodes: a resumption, fine
    with pytest.raises(UserError, match="scenario"):
        folder.start(SimulationConfig(scenario="left_turn", episodes=3))


def test_corrupt_middle_line_is_a_user_error(tmp_path):
    folder = RunFolder(tmp_path / "run")
    folder.start(SimulationConfig())
    folder.episodes_path.write_text('{"not": "an episode"}\n')
    with pytest.raises(UserError, match=":1 "):
        folder.episodes()


def test_tables_have_the_paper_columns():
    row = summarize([episode_line(0, "success", 7.0, 4.0), episode_line(1, "success", 9.0, 3.0),
                     episode_line(2, "collision", 2.0, 5.0)])  # fmt: skip
    md = markdown_table([row])
    header, _, line = md.splitlines()[:3]
    assert header.startswith("| scenario | method | time (s) | time / free flow | avg speed (m/s) | success | "
                             "collisions | at fault |")
    cells = [c.strip() for c in line.strip("|").split("|")]
    assert cells[:2] == ["merge", "CSP + MPCC"]
    assert cells[2].startswith("8.00 [") and cells[3] == "n/a" and cells[4].startswith("3.50 [")
    # Wilson score interval of 1 in 3 by its formula: (p + z^2/2n -/+ z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n).
    z, n, p = 1.959963985, 3, 1 / 3
    centre, half = (p + z**2 / (2 * n)) / (1 + z**2 / n), z * math.sqrt(p * (1 - p) / n + z**2 / (4 * n**2)) / (1 + z**2 / n)
    assert cells[6] == f"33 % (1) [{100 * (centre - half):.1f}, {100 * (centre + half):.1f}]"
    assert cells[5] == f"67 % (2) [{100 * (1 - centre - half):.1f}, {100 * (1 - centre + half):.1f}]"
    assert "successful episodes" in md
    csv_lines = csv_table([row]).splitlines()
    values = dict(zip(csv_lines[0].split(","), csv_lines[1].split(",")))
    assert float(values["time_s_mean"]) == pytest.approx(8.0) and values["collisions"] == "1"


def test_shipped_simulation_configs_are_valid():
    configs = sorted((Path(__file__).resolve().parents[2] / "configs").glob("simulate_*.yaml"))
    assert configs, "configs/simulate_*.yaml examples are missing"
    for path in configs:
        config = load_config(SimulationConfig, path)
        assert config.episodes >= 1 and config.predictor.name in ("csp", "trtp")


def test_episodes_with_traffic_not_as_specified_are_reported_apart():
    good = [episode_line(s, "success", 7.0 + s, 5.0) for s in range(3)]
    late = episode_line(3, "collision", 4.0, 5.0)
    late.traffic_not_as_specified = ["pair.1: due 0.00 s, inserted 1.85 s"]
    row = summarize(good + [late])
    # Hand count: three valid episodes, all successful; the late-traffic collision is in no rate or mean.
    assert (row.episodes, row.invalid_traffic, row.collisions, row.successes) == (3, 1, 0, 3)
    assert row.time_s.mean == pytest.approx(8.0)
    assert "3 (+1 invalid traffic)" in markdown_table([row])


def test_acados_failures_are_counted_per_episode_and_in_the_table():
    from riskplan.experiments.metrics import episode_metrics

    from .records_fixture import straight_record

    record = straight_record()
    for step, backend in zip(record.steps, ["ipopt_fallback", None, "ipopt_fallback"]):  # None: a held safety step
        step.backend = backend
    episode = episode_metrics(record, "CSP + MPCC")
    assert episode.acados_failures == 2
    row = summarize([episode, episode, episode_line(9, "success", 7.0, 5.0, scenario=episode.scenario)])
    assert row.acados_failures == 4 and "acados -> ipopt 4, shifted 2, brake 3" in markdown_table([row])


def test_terminal_table_reads_at_100_columns():
    """Times 7 and 9 s: mean 8, t-interval half width t_{0.975,1} * s / sqrt(2) = 12.706 * 1.414 / 1.414 = 12.71;
    free flow 5 s: 1.60x; the longest library scenario name still fits 100 columns."""
    from rich.console import Console
    from rich.table import Table

    from riskplan.experiments.results import SHORT_HEADER, short_cells

    row = summarize([episode_line(0, "success", 7.0, 4.0, scenario="town04_left_turn_dense"),
                     episode_line(1, "success", 9.0, 3.0, scenario="town04_left_turn_dense"),
                     episode_line(2, "collision", 2.0, 5.0, scenario="town04_left_turn_dense")], 5.0)  # fmt: skip
    assert short_cells(row) == ["town04_left_turn_dense", "CSP + MPCC", "8.00 ± 12.71", "1.60x", "2/3", "1 (0 at fault)"]
    console = Console(width=100, record=True)
    table = Table(*SHORT_HEADER)
    table.add_row(*short_cells(row))
    console.print(table)
    lines = console.export_text().splitlines()
    assert max(map(len, lines)) <= 100 and any("town04_left_turn_dense" in line for line in lines)
