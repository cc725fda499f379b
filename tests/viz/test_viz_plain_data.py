"""Viz draws what it is handed: importing every drawing module loads no experiments code (their types are named
for the reader only), so records, options and predictions come in as plain data."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

PROBE = """
import importlib, json, pkgutil, sys
import riskplan.viz
for info in pkgutil.iter_modules(riskplan.viz.__path__, "riskplan.viz."):
    importlib.import_module(info.name)
print(json.dumps(sorted(m for m in sys.modules if m.startswith(("riskplan.viz.", "riskplan.experiments")))))
"""


def test_viz_modules_load_no_experiments_code():
    env = {**os.environ, "PYTHONPATH": str(ROOT), "MPLBACKEND": "Agg"}
    result = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True, cwd=ROOT, env=env,
                            timeout=120, check=True)
    loaded = json.loads(result.stdout.strip().splitlines()[-1])
    assert "riskplan.viz.frames" in loaded and "riskplan.viz.prediction_plots" in loaded  # the probe saw them
    assert [m for m in loaded if m.startswith("riskplan.experiments")] == []
