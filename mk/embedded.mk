# Embedded C targets (included by the top Makefile). Owner: embedded C API (issue 4).
#   make c-test    host: strict warnings + ASan/UBSan, API checks, golden vectors, ns/step (both precisions)
#   make embedded  Cortex-M4F: cross-compile, QEMU mps2-an386 golden run, size/stack/instructions report
#   make fuzz      host: >= 10^6 random/extreme/NaN inputs per precision under ASan/UBSan
# Outputs go to $(EMBEDDED_BUILD) (report.txt, report.json, c_test.json, fuzz.json).
PYTHON ?= python3
EMBEDDED_GEN ?= generated/c
EMBEDDED_BUILD ?= build/embedded
FUZZ_N ?= 1000000

.PHONY: c-test embedded fuzz embedded-all
c-test:
	$(PYTHON) embedded/c_test.py --gen $(EMBEDDED_GEN) --build $(EMBEDDED_BUILD)

embedded:
	$(PYTHON) embedded/run_embedded.py --gen $(EMBEDDED_GEN) --build $(EMBEDDED_BUILD)

fuzz:
	$(PYTHON) embedded/fuzz.py --gen $(EMBEDDED_GEN) --build $(EMBEDDED_BUILD) -n $(FUZZ_N)

embedded-all: c-test fuzz embedded
