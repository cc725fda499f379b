"""The results pages written from a small campaign folder and a small eval-prediction folder built here."""

import json

import pytest

from riskplan.errors import UserError
from riskplan.experiments.results import TABLE_NOTE
from riskplan.experiments.results_pages import main, write_pages

HEADER = "| scenario | method | time (s) | success |\n| --- | --- | --- | --- |"
MACHINE = {"platform": "Linux-x86_64", "processor": "x86_64", "cpu_count": 2, "python": "3.11.7",
           "omp_num_threads": "1"}


def campaign_folder(root, scenarios):
    folder = root / "campaign_small"
    (folder / "report").mkdir(parents=True)
    campaign = {"name": "small", "scenarios": scenarios, "seed": 10, "episodes": 5,
                "methods": [{"label": "A"}, {"label": "B"}]}
    (folder / "campaign.json").write_text(json.dumps({"campaign": campaign, "machine": MACHINE}))
    for scenario in scenarios:
        rows = [f"| {scenario} | A | 8.00 [7.00, 9.00] | 100 % (5) |",
                f"| {scenario} | B | 9.50 [9.00, 10.00] | 80 % (4) |"]
        (folder / "report" / f"{scenario}.md").write_text(HEADER + "\n" + "\n".join(rows) + "\n\n" + TABLE_NOTE + "\n")
    return folder


def eval_folder(root):
    folder = root / "eval_small"
    folder.mkdir()
    rows = [{"subset": "all", "method": "TRTP", "oracle": False, "samples": 40, "MinADE_5": 2.304, "MinADE_10": 1.425,
             "MissRateTopK_2_5": 0.4494, "MissRateTopK_2_10": 0.335, "OffRoadRate": 0.0021},
            {"subset": "moving", "method": "PhysicsOracle (ORACLE)", "oracle": True, "samples": 31, "MinADE_5": 6.976,
             "MinADE_10": None, "MissRateTopK_2_5": 0.8644, "MissRateTopK_2_10": 0.8644, "OffRoadRate": 0.303}]
    doc = {"config": {"miss_tolerance_m": 2.0, "ks": [1, 5, 10]}, "machine": MACHINE, "rows": rows}
    (folder / "metrics.json").write_text(json.dumps(doc))
    return folder


def test_closed_loop_page_holds_every_scenario_table_in_campaign_order(tmp_path):
    folder = campaign_folder(tmp_path, ["merge", "left_turn"])
    [page] = write_pages(tmp_path / "site", [folder], [])
    text = page.read_text()
    assert page.name == "closed-loop.md"
    assert "Seeds 10-14, 2 methods" in text  # 5 episodes from seed 10
    assert "machine: 2-core x86_64 (Linux-x86_64), Python 3.11.7, OMP_NUM_THREADS=1." in text
    assert text.index("### merge") < text.index("### left_turn")
    assert "| left_turn | B | 9.50 [9.00, 10.00] | 80 % (4) |" in text
    assert text.count(TABLE_NOTE) == 1  # once at the top, not below every scenario's table
    assert text.count(HEADER.splitlines()[0]) == 2


def test_prediction_page_formats_distances_and_percentages(tmp_path):
    [page] = write_pages(tmp_path / "site", [], [("SUMO test", eval_folder(tmp_path))])
    lines = page.read_text().splitlines()
    assert "| subset (n) | method | MinADE_5 | MinADE_10 | MR_2_5 | MR_2_10 | OffRoadRate |" in lines
    assert "| all (40) | TRTP | 2.30 | 1.43 | 44.9 % | 33.5 % | 0.002 |" in lines
    assert "| moving (31) | PhysicsOracle (ORACLE) | 6.98 | - | 86.4 % | 86.4 % | 0.303 |" in lines


def test_a_folder_without_its_report_is_a_user_error(tmp_path):
    folder = campaign_folder(tmp_path, ["merge"])
    (folder / "report" / "merge.md").unlink()
    with pytest.raises(UserError, match="merge.md not found"):
        write_pages(tmp_path / "site", [folder], [])


def test_command_writes_both_pages(tmp_path, capsys):
    out = tmp_path / "site"
    main(["--campaign", str(campaign_folder(tmp_path, ["merge"])), "--eval", f"SUMO={eval_folder(tmp_path)}",
          "--out", str(out)])
    assert sorted(p.name for p in out.iterdir()) == ["closed-loop.md", "prediction.md"]
    assert "## SUMO" in (out / "prediction.md").read_text()
