# NMPC baseline (included by the top Makefile; runtime/nmpc*.py, docs/nmpc.md).
#   make bench-nmpc      compute per step: Python (every solver), host C (backstepping and the generated NMPC),
#                        and the Cortex-M4F figures when make nmpc-embedded ran -> build/nmpc/bench_nmpc.json
#   make nmpc-c          generated NMPC C on the host: agreement with CasADi, ns/step -> build/nmpc/report_host.*
#   make nmpc-embedded   the same plus the firmware on TARGET (default m4f) under QEMU: instructions, stack, text,
#                        RAM beside the backstepping step -> build/nmpc/report_<target>.*
#   make nmpc-tuning     the design scans behind the defaults (horizon, solver, weights, ...; minutes)
NMPC_TARGET ?= m4f

.PHONY: bench-nmpc nmpc-c nmpc-embedded nmpc-tuning
bench-nmpc nmpc-c nmpc-tuning: setup-python
nmpc-embedded: setup

bench-nmpc: ## NMPC compute per step beside backstepping and PI (Python, host C, M4F) -> build/nmpc/bench_nmpc.json
	$(PYTHON) benchmarks/bench_nmpc.py --json build/nmpc/bench_nmpc.json

nmpc-c: ## generated NMPC C on the host: agreement with CasADi, ns/step -> build/nmpc/report_host.*
	$(PYTHON) embedded/run_nmpc.py --build build/nmpc

nmpc-embedded: ## generated NMPC on NMPC_TARGET (m4f) under QEMU: instructions, stack, text, RAM
	$(PYTHON) embedded/run_nmpc.py --build build/nmpc --target $(NMPC_TARGET)

nmpc-tuning: ## the NMPC design scans behind its defaults (horizon, solver, weights, ...; minutes)
	$(PYTHON) benchmarks/nmpc_tuning.py --group all --json build/nmpc/tuning.json
