"""The closed loop's planner defaults (tuned weights) survive a config file that sets only some planner keys."""

from __future__ import annotations

from pathlib import Path

from riskplan.config import load_config
from riskplan.experiments.config import SimulationConfig
from riskplan.planning.mpcc import MPCCConfig
from riskplan.risk.field import RiskFieldConfig

CONFIGS = Path(__file__).resolve().parents[2] / "configs"


def test_partial_planner_override_keeps_the_closed_loop_defaults(tmp_path):
    path = tmp_path / "sim.yaml"
    path.write_text("planner:\n  q_v: 0.5\n  risk:\n    b: 2.0\n")
    defaults = SimulationConfig().planner
    cfg = load_config(SimulationConfig, path)
    assert cfg.planner.q_v == 0.5 and cfg.planner.risk.b == 2.0
    assert cfg.planner.q_r == defaults.q_r and cfg.planner.risk.a == defaults.risk.a
    # Defaults of the closed loop differ from the planner's generic ones (which stay the planner's own).
    assert (defaults.q_r, defaults.risk.a) != (MPCCConfig().q_r, RiskFieldConfig().a)
    assert isinstance(cfg.planner, MPCCConfig)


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
