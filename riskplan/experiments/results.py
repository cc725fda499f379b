"""A run folder: ``episodes.jsonl`` (one line per finished episode, appended as it ends, so reruns resume),
``run.json`` (config, seed, version, commit, machine and the sha256 of every input: config, scenario files,
checkpoint) and the summary tables ``summary.md`` / ``summary.csv``. A rerun into the folder resumes it only when
every input is the same; a line of ``episodes.jsonl`` that cannot be read is refused until it is repaired."""

from __future__ import annotations

import csv
import io
import json
import math
import os
import platform
import re
import shutil
import subprocess
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

import riskplan
from riskplan.errors import UserError
from riskplan.experiments.config import SimulationConfig
from riskplan.experiments.metrics import EpisodeMetrics, RunSummary
from riskplan.experiments.predictors import resolve_checkpoint
from riskplan.io import atomic_write_json, atomic_write_text, check_output_folder, make_output_folder, sha256_file, \
    sha256_json
from riskplan.planning.base import SAFETY_STATUSES, SOLVER_FALLBACKS
from riskplan.sim.scenario import load_scenario, scenario_file

EPISODES_FILE = "episodes.jsonl"
BAD_EPISODES_FILE = "episodes.jsonl.bad"
RUN_FILE = "run.json"
SUMMARY_MD = "summary.md"
SUMMARY_CSV = "summary.csv"

# Keys of the config that may change between a run and its resumption (more episodes, other pictures).
RESUMABLE_KEYS = ("episodes", "render")


def slug(label: str) -> str:
    """A folder name for a method label ("TRTP + MPCC" -> "trtp_mpcc")."""
    return re.sub(r"[^a-z0-9]+", "_", label.lower()).strip("_") or "method"


def scenario_names(scenarios: list[str]) -> dict[str, str]:
    """A distinct folder and file name for each scenario of a list: a library name stays as it is; a scenario
    given as a path gets its file's stem (its folder's name for a ``scenario.yaml`` or a folder), as a slug; a name
    taken already gets ``_2``, ``_3``, ... So that run folders and report files stay inside the output folder."""
    names: dict[str, str] = {}
    for scenario in scenarios:
        path = Path(scenario)
        if re.fullmatch(r"[A-Za-z0-9_-]+", scenario) and not path.exists():
            base = scenario
        else:
            stem = path.stem if path.suffix in (".yaml", ".yml") else path.name
            base = slug(path.resolve().parent.name if stem == "scenario" else stem)
        name, n = base, 1
        while name in names.values():
            n += 1
            name = f"{base}_{n}"
        names[scenario] = name
    return names


def git_commit() -> str | None:
    """The project's git commit (with '-dirty' for uncommitted changes), or None outside a checkout."""
    root = Path(riskplan.__file__).resolve().parent.parent
    def git(*args: str) -> subprocess.CompletedProcess:
        return subprocess.run(["git", "-C", str(root), *args], capture_output=True, text=True, timeout=10)

    try:
        commit = git("rev-parse", "HEAD")
        if commit.returncode != 0:
            return None
        dirty = git("status", "--porcelain")
    except (OSError, subprocess.SubprocessError):
        return None
    return commit.stdout.strip() + ("-dirty" if dirty.stdout.strip() else "")


def machine_info() -> dict[str, Any]:
    """Where the run happened: platform, CPU, core count, Python."""
    return {
        "platform": platform.platform(),
        "processor": platform.processor() or platform.machine(),
        "cpu_count": os.cpu_count(),
        "python": platform.python_version(),
        "omp_num_threads": os.environ.get("OMP_NUM_THREADS"),
    }


def _comparable(config: dict[str, Any]) -> dict[str, Any]:
    return {k: v for k, v in config.items() if k not in RESUMABLE_KEYS}


# Predictors that read a model checkpoint: its bytes are an input of the run.
LEARNED_PREDICTORS = ("trtp",)


def run_inputs(config: SimulationConfig) -> dict[str, dict[str, Any]]:
    """What defines a run's episodes, by content: ``config`` (sha256 of the resolved config without the resumable
    keys), ``scenario`` (its YAML and the net it names: absolute paths and the sha256 over their bytes) and, for a
    learned predictor, ``checkpoint`` (absolute path and sha256 of the file)."""
    spec = load_scenario(config.scenario, config.scenario_overrides)
    files = {"yaml": scenario_file(config.scenario).resolve(), "net": spec.net_path.resolve()}
    inputs: dict[str, dict[str, Any]] = {
        "config": {"sha256": sha256_json(_comparable(config.model_dump(mode="json")))},
        "scenario": {"files": {k: str(v) for k, v in files.items()},
                     "sha256": sha256_json({k: sha256_file(v) for k, v in files.items()})},
    }
    if config.predictor.name in LEARNED_PREDICTORS:
        checkpoint = resolve_checkpoint(config.predictor.checkpoint)
        if not checkpoint.is_file():
            raise UserError(f"{config.predictor.name} checkpoint not found: {checkpoint} (pass an existing "
                            "--checkpoint)")
        inputs["checkpoint"] = {"path": str(checkpoint.resolve()), "sha256": sha256_file(checkpoint)}
    return inputs


def _changed_input(old: dict[str, Any], new: dict[str, Any]) -> str | None:
    """The first input whose sha256 differs between two ``run_inputs`` (one missing from a run folder written
    before inputs were recorded is not compared), as words for the error; None when they agree."""
    for name, entry in new.items():
        before = old.get(name)
        if before is not None and before.get("sha256") != entry["sha256"]:
            was, now = (f"{e['path']}, sha256 {e['sha256'][:12]}" if "path" in e else e["sha256"][:12]
                        for e in (before, entry))
            return f"{name} ({was} -> {now})"
    return None


class RunFolder:
    """Reads and appends one run's results; rerunning into the same folder skips the seeds already done."""

    def __init__(self, path: str | Path):
        self.path = Path(path)

    @property
    def episodes_path(self) -> Path:
        return self.path / EPISODES_FILE

    def read_config(self) -> SimulationConfig:
        """The config the run was made with (from ``run.json``)."""
        run_file = self.path / RUN_FILE
        if not run_file.is_file():
            raise UserError(f"{self.path} is not a run folder (no {RUN_FILE}); make one with `riskplan simulate --out`")
        try:
            return SimulationConfig.model_validate(json.loads(run_file.read_text())["config"])
        except (ValueError, KeyError) as exc:
            problem = exc.__class__.__name__
            raise UserError(f"{run_file} is not a run file of this riskplan version ({problem})") from exc

    def check(self, config: SimulationConfig, repair: bool = False) -> dict[str, Any]:
        """The ``run.json`` content for a run of ``config`` here; writes nothing. An existing run must have the same
        config (up to the resumable keys) and the same input hashes, and (unless ``repair``) readable episode
        lines; else a one-line ``UserError``."""
        check_output_folder(self.path)
        run_file = self.path / RUN_FILE
        new = config.model_dump(mode="json")
        inputs = run_inputs(config)
        if run_file.is_file():
            old = self.read_config().model_dump(mode="json")  # defaults filled in, as for ``new``
            if _comparable(old) != _comparable(new):
                changed = sorted(k for k in set(old) | set(new) if old.get(k) != new.get(k) and k not in RESUMABLE_KEYS)
                raise UserError(
                    f"{self.path} holds a run with a different config ({', '.join(changed)} differ): "
                    "choose another --out or delete the folder"
                )
            changed_input = _changed_input(json.loads(run_file.read_text()).get("inputs", {}), inputs)
            if changed_input is not None:
                raise UserError(f"{self.path} holds a run made with another {changed_input}: use a new --out or "
                                "delete the folder")
            if not repair:
                self.episodes()
        return {
            "config": new,
            "seed": config.seed,
            "riskplan_version": riskplan.__version__,
            "git_commit": git_commit(),
            "machine": machine_info(),
            "updated": datetime.now(timezone.utc).isoformat(timespec="seconds"),
            "inputs": inputs,
        }

    def start(self, config: SimulationConfig, repair: bool = False) -> bool:
        """Check (``check``), then create the folder and write ``run.json``; with ``repair``, unreadable episode
        lines move to ``episodes.jsonl.bad`` (their seeds then run again). True when this start made the folder."""
        info = self.check(config, repair)
        created = not self.path.exists()
        make_output_folder(self.path)
        atomic_write_json(self.path / RUN_FILE, info)
        self._repair_tail()
        if repair:
            self.repair()
        return created

    def discard(self) -> None:
        """Remove the folder when no episode was written to it (a run that stopped before its first episode)."""
        if self.path.is_dir() and not self.episodes_path.exists():
            shutil.rmtree(self.path)

    def _repair_tail(self) -> None:
        """Drop a half-written last line (a crash while appending), so the next append starts a clean line."""
        path = self.episodes_path
        if not path.is_file():
            return
        data = path.read_bytes()
        if data and not data.endswith(b"\n"):
            path.write_bytes(data[: data.rfind(b"\n") + 1])

    def _lines(self) -> list[tuple[int, str, EpisodeMetrics | None]]:
        """Every complete line of ``episodes.jsonl`` (a truncated last line is left out): number, text, episode
        (None when the line is not an episode record)."""
        if not self.episodes_path.is_file():
            return []
        out = []
        for number, line in enumerate(self.episodes_path.read_text(errors="replace").splitlines(keepends=True), 1):
            if not line.endswith("\n"):
                break
            try:
                out.append((number, line, EpisodeMetrics.model_validate_json(line)))
            except ValueError:
                out.append((number, line, None))
        return out

    def episodes(self) -> list[EpisodeMetrics]:
        """Every complete episode line, in file order (a truncated last line is ignored); an unreadable line is a
        ``UserError`` saying how to repair the file."""
        out = []
        for number, _line, episode in self._lines():
            if episode is None:
                raise UserError(
                    f"{self.episodes_path}:{number} is not an episode record: rerun `riskplan simulate` (or "
                    f"`campaign`) with --repair to move unreadable lines to {BAD_EPISODES_FILE} and rerun their seeds"
                )
            out.append(episode)
        return out

    def repair(self) -> None:
        """Move the unreadable lines of ``episodes.jsonl`` to the end of ``episodes.jsonl.bad`` (kept for a look);
        their seeds count as not done."""
        lines = self._lines()
        bad = [line for _, line, episode in lines if episode is None]
        if bad:
            with (self.path / BAD_EPISODES_FILE).open("a") as fh:
                fh.write("".join(bad))
            atomic_write_text(self.episodes_path, "".join(line for _, line, episode in lines if episode is not None))

    def done_seeds(self) -> set[int]:
        return {e.seed for e in self.episodes()}

    def append(self, episode: EpisodeMetrics) -> None:
        """Append one episode as a single line and flush it to disk."""
        with self.episodes_path.open("a") as fh:
            fh.write(episode.model_dump_json() + "\n")
            fh.flush()
            os.fsync(fh.fileno())

    def write_summary(self, rows: list[RunSummary]) -> None:
        atomic_write_text(self.path / SUMMARY_MD, markdown_table(rows))
        atomic_write_text(self.path / SUMMARY_CSV, csv_table(rows))


def _ms(seconds: float) -> str:
    return f"{1000 * seconds:.0f}"


def _statuses(row: RunSummary, kinds: tuple[str, ...]) -> str:
    return ", ".join(f"{k} {row.fallbacks[k]}" for k in kinds if row.fallbacks.get(k)) or "0"


def _solver_fallbacks(row: RunSummary) -> str:
    counts = _statuses(row, SOLVER_FALLBACKS)
    if not row.acados_failures:
        return counts
    return f"acados -> ipopt {row.acados_failures}" + ("" if counts == "0" else f", {counts}")


def _ratio(row: RunSummary) -> str:
    if row.free_flow_time_s is None or row.time_s.n == 0:
        return "n/a"
    ff = row.free_flow_time_s
    low = f"{row.time_s.low / ff:.2f}" if math.isfinite(row.time_s.low) else ""
    interval = f" [{low}, {row.time_s.high / ff:.2f}]" if low else ""
    return f"{row.time_s.mean / ff:.2f}{interval} (free flow {ff:.2f} s)"


def _rate(ci, fallback: float, count: int) -> str:
    return ci.format() if ci is not None else f"{100 * fallback:.0f} % ({count})"


TABLE_HEADER = [
    "scenario",
    "method",
    "time (s)",
    "time / free flow",
    "avg speed (m/s)",
    "success",
    "collisions",
    "at fault",
    "episodes",
    "closest gap (m, median / min)",
    "solver fallbacks",
    "safety steps",
    "solve ms (median / p95)",
    "predict ms (median / p95)",
]


def table_cells(row: RunSummary) -> list[str]:
    """One summary row as the strings of ``TABLE_HEADER`` (shared by markdown and the terminal table)."""
    gap = "n/a" if row.min_distance_m is None else f"{row.median_min_distance_m:.2f} / {row.min_distance_m:.2f}"
    return [
        row.scenario,
        row.method,
        row.time_s.format(),
        _ratio(row),
        row.avg_speed_mps.format(),
        _rate(row.success, row.success_rate, row.successes),
        _rate(row.collision, row.collision_rate, row.collisions),
        _rate(row.at_fault, math.nan, row.at_fault_collisions) if row.at_fault is not None else "n/a",
        str(row.episodes) + (f" (+{row.invalid_traffic} invalid traffic)" if row.invalid_traffic else ""),
        gap,
        _solver_fallbacks(row),
        _statuses(row, SAFETY_STATUSES),
        f"{_ms(row.solve_time_median_s)} / {_ms(row.solve_time_p95_s)}",
        "n/a" if math.isnan(row.predict_time_median_s)
        else f"{1000 * row.predict_time_median_s:.1f} / {1000 * row.predict_time_p95_s:.1f}",
    ]


# The terminal's table: the figures people look at first, in 100 columns (the full table is summary.md).
SHORT_HEADER = ["scenario", "method", "time (s)", "/ free flow", "success", "collisions"]


def short_cells(row: RunSummary) -> list[str]:
    """One summary row as the strings of ``SHORT_HEADER``: mean time +- the half width of its 95 % interval, its
    ratio to free flow, successes / episodes and collisions with the at-fault ones in brackets."""
    time = row.time_s
    half = f" ± {(time.high - time.low) / 2:.2f}" if time.n and math.isfinite(time.low) else ""
    ratio = "n/a" if row.free_flow_time_s is None or time.n == 0 else f"{time.mean / row.free_flow_time_s:.2f}x"
    return [row.scenario, row.method, "n/a" if time.n == 0 else f"{time.mean:.2f}{half}", ratio,
            f"{row.successes}/{row.episodes}", f"{row.collisions} ({row.at_fault_collisions} at fault)"]


TABLE_NOTE = (
    "time and avg speed: mean over the successful episodes with a 95 % confidence interval (t-distribution) in "
    "brackets; avg speed = distance driven / time; time / free flow: that mean (and interval) over the time of the "
    "same scenario and method without traffic. Rates over all episodes: percentage (count) [95 % Wilson interval]; at"
    " fault: nuPlan's rules (riskplan.sim.fault). episodes: those whose traffic SUMO inserted as specified (each "
    "vehicle within 0.5 s of its depart time); invalid traffic: episodes left out of every figure because a vehicle "
    "was inserted late or never (episodes.jsonl names it). closest gap: each episode's smallest box-to-box distance "
    "to any vehicle, median and minimum over the episodes. solver fallbacks: steps re-solved by IPOPT after acados "
    "failed (acados -> ipopt), steps served by the shifted previous plan or braking; safety steps: steps whose plan "
    "the safety layer replaced (yield: stop before the conflict, commit: clear it, unsafe: no clear candidate). solve"
    " ms: the solver per planner step; predict ms: the predictor per prediction made (every predictor.period_s), both"
    " wall time."
)


def markdown_table(rows: list[RunSummary]) -> str:
    """The paper's results table (scenario | method | time | avg speed | collision rate | ...) in markdown."""
    lines = ["| " + " | ".join(TABLE_HEADER) + " |", "|" + " --- |" * len(TABLE_HEADER)]
    lines += ["| " + " | ".join(table_cells(r)) + " |" for r in rows]
    return "\n".join(lines) + "\n\n" + TABLE_NOTE + "\n"


def _rounded(*values: float) -> list[str]:
    return [f"{v:.3f}" for v in values]


def _optional(*values: float | None) -> list[str]:
    return ["" if v is None else f"{v:.3f}" for v in values]


def csv_table(rows: list[RunSummary]) -> str:
    """The summary with one number per column (interval bounds and percentiles split out)."""
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow([
        "scenario", "method", "episodes", "invalid_traffic_episodes", "successes", "collisions", "at_fault_collisions",
        "timeouts",
        "success_rate", "success_ci_low", "success_ci_high", "collision_rate", "collision_ci_low", "collision_ci_high",
        "free_flow_time_s",
        "time_s_mean", "time_s_ci_low", "time_s_ci_high", "avg_speed_mps_mean", "avg_speed_mps_ci_low",
        "avg_speed_mps_ci_high", "median_closest_gap_m", "min_closest_gap_m", "fallback_steps", "solve_ms_median",
        "solve_ms_p95", "planner_ms_median", "planner_ms_p95", "predict_ms_median", "predict_ms_p95",
    ])  # fmt: skip
    for r in rows:
        writer.writerow([
            r.scenario, r.method, r.episodes, r.invalid_traffic, r.successes, r.collisions, r.at_fault_collisions,
            r.timeouts,
            f"{r.success_rate:.4f}", *_optional(*((r.success.low, r.success.high) if r.success else (None, None))),
            f"{r.collision_rate:.4f}", *_optional(*((r.collision.low, r.collision.high) if r.collision else (None, None))),
            *_optional(r.free_flow_time_s), *_rounded(r.time_s.mean, r.time_s.low, r.time_s.high, r.avg_speed_mps.mean,
            r.avg_speed_mps.low, r.avg_speed_mps.high), *_optional(r.median_min_distance_m, r.min_distance_m),
            sum(r.fallbacks.values()), *_rounded(1000 * r.solve_time_median_s, 1000 * r.solve_time_p95_s,
            1000 * r.planner_time_median_s, 1000 * r.planner_time_p95_s, 1000 * r.predict_time_median_s,
            1000 * r.predict_time_p95_s),
        ])  # fmt: skip
    return buf.getvalue()
