# Embedded C targets (included by the top Makefile). Owner: embedded C API (issue 4).
#   make c-test    host: strict warnings + ASan/UBSan, API checks, golden vectors, ns/step (both precisions)
#   make embedded [TARGET=m4f|m3|rv32|all]  cross-compile, QEMU golden run, size/stack/instructions report
#                  (m4f: Cortex-M4F mps2-an386, default; m3: Cortex-M3 soft float mps2-an385; rv32: RISC-V
#                  rv32imafc virt; all: every target, then the cross-target table targets.md)
#   make pil [TARGET=...] [PIL_TRIALS=2]  processor-in-the-loop: line and circle with the controller on the
#                  emulated target (double and float32), compared with the host closed loop
#   make fuzz      host: >= 10^6 random/extreme/NaN inputs per precision under ASan/UBSan
# Outputs go to $(EMBEDDED_BUILD) (report_<target>.txt/.json, pil_<target>.txt/.json, targets.md, c_test.json,
# fuzz.json).
PYTHON ?= python3
EMBEDDED_GEN ?= generated/c
EMBEDDED_BUILD ?= build/embedded
FUZZ_N ?= 1000000
TARGET ?= m4f
PIL_TRIALS ?= 2

.PHONY: c-test embedded pil fuzz embedded-all
c-test: ## host C: strict warnings, ASan/UBSan, API checks, golden vectors, ns/step
	$(PYTHON) embedded/c_test.py --gen $(EMBEDDED_GEN) --build $(EMBEDDED_BUILD)

embedded: ## cross-compile, QEMU golden run, size/stack/instructions [TARGET=m4f|m3|rv32|all]
	$(PYTHON) embedded/run_embedded.py --gen $(EMBEDDED_GEN) --build $(EMBEDDED_BUILD) --target $(TARGET)

pil: ## processor in the loop: line and circle with the controller on the emulated target [TARGET=, PIL_TRIALS=]
	$(PYTHON) embedded/run_pil.py --gen $(EMBEDDED_GEN) --build $(EMBEDDED_BUILD) --target $(TARGET) --trials $(PIL_TRIALS)

fuzz: ## host C: >= 10^6 random/extreme/NaN inputs per precision under ASan/UBSan
	$(PYTHON) embedded/fuzz.py --gen $(EMBEDDED_GEN) --build $(EMBEDDED_BUILD) -n $(FUZZ_N)

embedded-all: c-test fuzz embedded ## c-test, fuzz and embedded in one go
