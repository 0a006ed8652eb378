# robofish build entry points. Sub-makefiles in mk/ add targets (runtime.mk, embedded.mk).
PYTHON ?= python3
export PYTHONHASHSEED := 0

.PHONY: help generate check-generated test bench
help:
	@echo "make generate | check-generated | test | bench | reproduce | embedded"

generate:
	$(PYTHON) -m robofish.derivation.codegen.generate --out generated

check-generated:
	$(PYTHON) -m robofish.derivation.codegen.generate --check generated

test:
	$(PYTHON) -m pytest -q

bench:
	$(PYTHON) benchmarks/bench_codegen.py

-include mk/*.mk
