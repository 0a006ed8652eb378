# Runtime targets (included by the top Makefile): the paper's study and the runtime benchmark.
REPRODUCE_OUT ?= results/reproduce

.PHONY: reproduce bench-runtime test-runtime
reproduce:
	$(PYTHON) -m robofish.runtime.cli reproduce --out $(REPRODUCE_OUT)

bench-runtime:
	$(PYTHON) benchmarks/bench_runtime.py --json $(REPRODUCE_OUT)/bench_runtime.json

test-runtime:
	$(PYTHON) -m pytest -q tests/test_resolved_model.py tests/test_runtime_*.py
