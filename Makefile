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
	$(BIN)/riskplan demo --out runs/demo

test: $(STAMP)
	$(BIN)/python -m pytest -q

test-fast: $(STAMP)
	$(BIN)/python -m pytest -q -m "not slow"

# The documentation site (mkdocs.yml, pages in docs/) into site/; --strict turns every warning into an error.
docs: $(STAMP)
	$(BIN)/python -m mkdocs build --strict

bench: $(STAMP)
	$(BIN)/python benchmarks/mpcc_solve_time.py --variant exact acados acados_sqp
	$(BIN)/python benchmarks/mpcc_solve_time.py --scenario stopped_car --variant exact acados acados_sqp
	$(BIN)/python benchmarks/decision_cycle.py
	$(BIN)/python benchmarks/closed_loop_speed.py
	$(BIN)/python benchmarks/safety_layer_cost.py

clean:
	rm -rf $(VENV) runs site
