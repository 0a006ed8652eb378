# robofish build entry points. Sub-makefiles in mk/ add targets (runtime.mk: reproduce, bench-runtime;
# embedded.mk: c-test, embedded, fuzz). Every user-facing target first runs `setup`.
#
#   make reproduce        set up, then run the paper's study (main job)   -> results/reproduce/
#   make test             set up, then run the whole test suite
#   make generate         regenerate generated/ from the derivation
#   make check-generated  fail with a diff if generated/ is stale
#   make bench            codegen benchmark (C, fast Python, CasADi, lambdify, generate time)
export PYTHONHASHSEED := 0
VENV ?= .venv
PYTHON := $(abspath $(VENV))/bin/python
APT_PACKAGES := $(shell cat .ci/apt-packages.txt 2>/dev/null)

.PHONY: help setup setup-python setup-system generate check-generated test bench clean
help:
	@sed -n '2,9p' Makefile

setup: setup-system setup-python

# Python 3.11 virtual environment with the pinned generators and test tools.
setup-python: $(VENV)/.installed
$(VENV)/.installed: pyproject.toml
	python3 -m venv $(VENV)
	$(VENV)/bin/pip install -q -e ".[test]"
	touch $@

# Debian packages for the embedded build (Arm and RISC-V cross compilers, newlib, picolibc, QEMU, newlib's
# source for the host build of the targets' libm): installed when missing and we are root with apt-get;
# otherwise the embedded tests skip and say why.
SYSTEM_TOOLS := arm-none-eabi-gcc qemu-system-arm riscv64-unknown-elf-gcc qemu-system-riscv32 /usr/src/newlib
setup-system:
	@missing=""; for t in $(SYSTEM_TOOLS); do command -v $$t >/dev/null || [ -e $$t ] || missing="$$missing $$t"; done; \
	if [ -n "$$missing" ] && [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
	  echo "installing Debian packages: $(APT_PACKAGES)"; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $(APT_PACKAGES) >/dev/null; \
	elif [ -n "$$missing" ]; then echo "note: missing$$missing (embedded tests will skip; install: $(APT_PACKAGES))"; fi

generate: setup-python
	$(PYTHON) -m robofish.derivation.codegen.generate --out generated

check-generated: setup-python
	$(PYTHON) -m robofish.derivation.codegen.generate --check generated

test: setup
	$(PYTHON) -m pytest -q

bench: setup-python
	$(PYTHON) benchmarks/bench_codegen.py

clean:
	rm -rf build results generated/_build .pytest_cache

-include mk/*.mk

# targets of the sub-makefiles also set up first
reproduce bench-runtime test-runtime gain-map: setup-python
c-test embedded pil fuzz embedded-all: setup
