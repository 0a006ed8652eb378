# Runtime targets (included by the top Makefile): the paper's study and the runtime benchmark.
REPRODUCE_OUT ?= results/reproduce

.PHONY: reproduce bench-runtime test-runtime gain-map
reproduce: ## run the paper's study -> results/reproduce/ (REPRODUCE_OUT=)
	$(PYTHON) -m robofish.runtime.cli reproduce --out $(REPRODUCE_OUT)

bench-runtime: ## study wall time vs a solve_ivp + lambdify baseline, realtime factor
	$(PYTHON) benchmarks/bench_runtime.py --json results/bench_runtime.json

test-runtime: ## the runtime tests only
	$(PYTHON) -m pytest -q tests/test_resolved_model.py tests/test_runtime_*.py

# The sampled-data gain maps of docs/derivation.md (docs/figures/gain_map_*.png), about 90 s.
gain-map: ## the sampled-data gain maps of docs/derivation.md (about 90 s)
	$(PYTHON) studies/gain_maps.py --out docs/figures
