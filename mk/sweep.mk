# Sweeps and the robustness study on Dask (included by the top Makefile; issue 11). Needs the `sweep` extra
# (installed by `make setup-python` through the test extra).
#   make robustness       the robustness study -> results/robustness/ (resumable; minutes on 2 cores)
#   make bench-sweep      trials/s on 1 and 2 LocalCluster workers, scheduling overhead, 10^4-trial time
#   make sweep-examples   the example basin and gain sweeps (examples/sweeps/) with their reports -> results/
ROBUSTNESS_OUT ?= results/robustness
BENCH_SWEEP_ARGS ?=

.PHONY: robustness bench-sweep sweep-examples
robustness bench-sweep sweep-examples: setup-python

robustness: ## the robustness study (mismatch, sensing, current, actuation) -> results/robustness/ (resumable; ~20 min)
	$(PYTHON) -m robofish.runtime.cli robustness --out $(ROBUSTNESS_OUT)

bench-sweep: ## sweep throughput on 1 and 2 LocalCluster workers vs a serial loop and a process pool
	$(PYTHON) benchmarks/bench_sweep.py --json results/bench_sweep.json $(BENCH_SWEEP_ARGS)

sweep-examples: ## the example basin and gain sweeps (examples/sweeps/) with their reports -> results/
	$(PYTHON) -m robofish.runtime.cli sweep examples/sweeps/basin.toml --out results/basin.parquet
	$(PYTHON) -m robofish.runtime.cli sweep --report results/basin.parquet
	$(PYTHON) -m robofish.runtime.cli sweep examples/sweeps/gains.toml --out results/gains.parquet
	$(PYTHON) -m robofish.runtime.cli sweep --report results/gains.parquet
