"""One table of the speed targets from the JSON lines the benchmarks appended (``--json``), last in ``make bench``:
TRTP for 10 vehicles, plan() and the whole decision cycle (acados; median / p95 / p99, process CPU ms) and the
closed-loop real-time factor per core (one process, one thread) with CSP and with TRTP, each beside its target.
When a benchmark ran more than once into the file, its last line counts.

    .venv/bin/python benchmarks/summary.py build/bench.jsonl
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

TARGETS = {  # row -> (description, test on the measured (median, p95, p99) or factor)
    "trtp": ("<= 3 ms median", lambda q: q[0] <= 3.0),
    "plan": ("<= 1.5 ms median", lambda q: q[0] <= 1.5),
    "cycle": ("<= 5 ms median, <= 10 ms p99", lambda q: q[0] <= 5.0 and q[2] <= 10.0),
    "closed_loop_trtp": (">= 25x real time per core", lambda f: f >= 25.0),
}


def last_results(path: Path) -> dict[tuple, dict]:
    """The benchmarks' JSON lines keyed by (benchmark, its distinguishing fields); later lines replace earlier."""
    if not path.is_file():
        raise SystemExit(f"no benchmark results at {path} (the benchmarks write them with --json)")
    out: dict[tuple, dict] = {}
    for line in path.read_text().splitlines():
        if line.strip():
            row = json.loads(line)
            key = (row["benchmark"], row.get("backend"), row.get("scenario"), row.get("variant"), row.get("config"))
            out[key] = row
    return out


def rows(results: dict[tuple, dict]) -> list[tuple[str, str, str, str]]:
    """(what, measured, target, met) per summary row."""
    out = []
    q = lambda values: " / ".join(f"{v:.2f}" for v in values)  # noqa: E731
    verdict = lambda key, value: ("yes" if TARGETS[key][1](value) else "NO") if key in TARGETS else ""  # noqa: E731
    target = lambda key: TARGETS[key][0] if key in TARGETS else "-"  # noqa: E731
    for row in (r for k, r in results.items() if k[0] == "decision_cycle" and k[1] == "acados"):
        n = row["vehicles"]
        out.append((f"TRTP predict, {n} vehicles (cycle scenes)", q(row["predict_cpu_ms"]), target("trtp"),
                    verdict("trtp", row["predict_cpu_ms"])))
        out.append((f"plan(), acados, {n} predicted vehicles", q(row["plan_cpu_ms"]), target("plan"),
                    verdict("plan", row["plan_cpu_ms"])))
        out.append(("decision cycle, acados (CPU)", q(row["cycle_cpu_ms"]), target("cycle"),
                    verdict("cycle", row["cycle_cpu_ms"])))
        out.append(("decision cycle, acados (wall)", q(row["cycle_wall_ms"]), target("cycle"),
                    verdict("cycle", row["cycle_wall_ms"])))
    for row in (r for k, r in results.items() if k[0] == "mpcc_solve_time" and k[3] == "acados"):
        out.append((f"plan(), acados, {row['scenario']} (mpcc_solve_time)", q(row["plan_cpu_ms"]), target("plan"),
                    verdict("plan", row["plan_cpu_ms"])))
    for row in (r for k, r in results.items() if k[0] == "closed_loop_speed"):
        key = f"closed_loop_{row['predictor']}"
        out.append((f"closed loop {row['predictor'].upper()}, {row['scenario']}, {row['backend']} (CPU)",
                    f"{row['real_time_factor_cpu']:.1f}x (wall {row['real_time_factor_wall']:.1f}x)", target(key),
                    verdict(key, row["real_time_factor_cpu"])))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", type=Path, help="the JSON lines file the benchmarks wrote with --json")
    args = parser.parse_args()
    results = last_results(args.results)
    table = rows(results)
    machines = [r["machine"] for r in results.values() if "machine" in r]
    lines = [("what", "measured (median / p95 / p99 ms)", "target", "met"), *table]
    widths = [max(len(line[i]) for line in lines) for i in range(4)]
    print("\nSpeed summary (process CPU time unless marked wall; one thread)")
    for line in lines:
        print("  ".join(cell.ljust(width) for cell, width in zip(line, widths)))
    print(machines[-1] if machines else "")


if __name__ == "__main__":
    main()
