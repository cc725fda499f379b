"""The benchmarks' result plumbing: per-cycle part sums and the summary table's verdicts against the targets."""

from __future__ import annotations

import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))

import breakdown  # noqa: E402
import summary  # noqa: E402


def test_part_timers_sum_per_cycle_and_fill_missing_parts_with_zero():
    timers = breakdown.PartTimers()
    timers.add("a", 1.0)
    timers.add("a", 2.5)
    timers.cycle()
    timers.add("b", 4.0)
    timers.cycle()
    assert timers.parts == {"a": [3.5, 0.0], "b": [0.0, 4.0]}


def test_patched_times_the_wrapped_function_and_restores_it():
    class Owner:
        @staticmethod
        def work(x):
            return 2 * x

    original = Owner.work
    timers = breakdown.PartTimers()
    with timers.patched({"work": (Owner, "work")}):
        assert Owner.work(21) == 42
        timers.cycle()
    assert Owner.work is original
    assert list(timers.parts) == ["work"] and timers.parts["work"][0] >= 0.0


def test_summary_rows_judge_each_target(tmp_path):
    lines = [
        {"benchmark": "decision_cycle", "backend": "acados", "vehicles": 10, "machine": "m",
         "predict_cpu_ms": [2.0, 2.5, 2.9], "plan_cpu_ms": [1.6, 2.0, 2.2],
         "cycle_cpu_ms": [4.0, 6.0, 11.0], "cycle_wall_ms": [4.5, 6.0, 9.5]},
        {"benchmark": "closed_loop_speed", "config": "simulate_trtp.yaml", "predictor": "trtp", "scenario": "merge",
         "backend": "acados", "real_time_factor_cpu": 30.0, "real_time_factor_wall": 20.0, "machine": "m"},
        {"benchmark": "closed_loop_speed", "config": "simulate_trtp.yaml", "predictor": "trtp", "scenario": "merge",
         "backend": "acados", "real_time_factor_cpu": 24.0, "real_time_factor_wall": 20.0, "machine": "m"},
    ]
    path = tmp_path / "bench.jsonl"
    path.write_text("".join(json.dumps(line) + "\n" for line in lines))
    met = {what: verdict for what, _, _, verdict in summary.rows(summary.last_results(path))}
    assert met["TRTP predict, 10 vehicles (cycle scenes)"] == "yes"  # 2.0 <= 3
    assert met["plan(), acados, 10 predicted vehicles"] == "NO"  # 1.6 > 1.5
    assert met["decision cycle, acados (CPU)"] == "NO"  # p99 11 > 10
    assert met["decision cycle, acados (wall)"] == "yes"  # 4.5 <= 5, 9.5 <= 10
    assert met["closed loop TRTP, merge, acados (CPU)"] == "NO"  # the later line (24x) replaces the earlier
