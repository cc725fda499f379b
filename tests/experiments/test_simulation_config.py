"""The closed loop's planner defaults (tuned weights) survive a config file that sets only some planner keys."""

from __future__ import annotations

from pathlib import Path

from riskplan.config import load_config
from riskplan.experiments.config import SimulationConfig
from riskplan.planning.mpcc.config import MPCCConfig

CONFIGS = Path(__file__).resolve().parents[2] / "configs"


def test_partial_planner_override_keeps_the_closed_loop_defaults(tmp_path):
    path = tmp_path / "sim.yaml"
    path.write_text("planner:\n  q_v: 0.5\n  risk:\n    b: 2.0\n")
    cfg = load_config(SimulationConfig, path)
    assert isinstance(cfg.planner, MPCCConfig)
    assert cfg.planner.q_v == 0.5 and cfg.planner.risk.b == 2.0
    # The tuned closed-loop values stay in place around the two keys set.
    assert (cfg.planner.q_c, cfg.planner.q_r, cfg.planner.risk.a, cfg.planner.risk.time_gap_s) == (10.0, 100.0, 3.0, 0.4)
    assert SimulationConfig().planner == MPCCConfig()  # one set of planner defaults


def test_shipped_configs_state_the_defaults_of_the_plain_command():
    """`riskplan simulate` without --config runs what configs/simulate_csp.yaml describes (same planner), except the
    solver: the shipped configs pick acados, the code default stays IPOPT (it needs no optional package)."""
    default = SimulationConfig().planner
    shipped = load_config(SimulationConfig, CONFIGS / "simulate_csp.yaml")
    trtp = load_config(SimulationConfig, CONFIGS / "simulate_trtp.yaml")
    assert default.solver.backend == "ipopt" and trtp.predictor.name == "trtp"
    for config in (shipped, trtp):
        assert config.planner.solver.backend == "acados"
        assert config.planner.model_copy(update={"solver": default.solver}) == default
