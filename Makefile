# riskplan: `make demo` and `make test` do all the set-up on a fresh machine.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
CASADI := $(shell grep -o '"casadi==[0-9.]*"' pyproject.toml | tr -d '"')
export OMP_NUM_THREADS ?= 1
export MPLBACKEND := Agg

.PHONY: venv demo test test-fast docs bench clean

# The acados extra (comma-deps-acados) ships a slim casadi as the top-level package 'casadi': the pinned full
# casadi (IPOPT, interpolants) is put back over it.
$(STAMP): pyproject.toml
	$(PY) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip
	$(BIN)/pip install -q "torch==2.13.0"
	$(BIN)/pip install -q -e ".[test,acados,docs,viz]"
	$(BIN)/pip install -q --force-reinstall --no-deps "$(CASADI)"
	$(BIN)/python -c "import casadi; assert casadi.has_nlpsol('ipopt'), casadi.__file__"
	touch $(STAMP)

venv: $(STAMP)

demo: $(STAMP)
	$(BIN)/riskplan demo --out runs/demo --config configs/simulate_trtp.yaml

test: $(STAMP)
	$(BIN)/python -m pytest -q

test-fast: $(STAMP)
	$(BIN)/python -m pytest -q -m "not slow"

# The documentation site (mkdocs.yml, pages in docs/) into site/; --strict turns every warning into an error.
docs: $(STAMP)
	$(BIN)/python -m mkdocs build --strict

# Each benchmark appends its results to BENCH_JSON; the summary table of the speed targets comes last.
BENCH_JSON := build/bench.jsonl
bench: $(STAMP)
	rm -f $(BENCH_JSON)
	$(BIN)/python benchmarks/mpcc_solve_time.py --variant exact acados acados_sqp --json $(BENCH_JSON)
	$(BIN)/python benchmarks/mpcc_solve_time.py --scenario stopped_car --variant exact acados acados_sqp --json $(BENCH_JSON)
	$(BIN)/python benchmarks/decision_cycle.py --json $(BENCH_JSON)
	$(BIN)/python benchmarks/closed_loop_speed.py --json $(BENCH_JSON)
	$(BIN)/python benchmarks/closed_loop_speed.py --config configs/simulate_trtp.yaml --backend acados --json $(BENCH_JSON)
	$(BIN)/python benchmarks/safety_layer_cost.py
	$(BIN)/python benchmarks/summary.py $(BENCH_JSON)

clean:
	rm -rf $(VENV) runs site
