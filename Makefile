# robofish build entry points; `make help` lists every target. Sub-makefiles in mk/ add targets (runtime.mk,
# embedded.mk). Every user-facing target first sets up what it needs. A target's one-line help is the `## `
# comment on its rule line (sub-makefiles too).
export PYTHONHASHSEED := 0
VENV ?= .venv
PYTHON := $(abspath $(VENV))/bin/python
APT_PACKAGES := $(shell cat .ci/apt-packages.txt 2>/dev/null)

.PHONY: help setup setup-python setup-system lock generate check-generated test lint bench clean
help: ## list the targets
	@echo "robofish: make TARGET (README.md has the two main commands)"
	@grep -hE '^[a-zA-Z_-]+:.*## ' $(MAKEFILE_LIST) | sed -E 's/^([a-zA-Z_-]+):.*## (.*)/\1\t\2/' | \
	  awk -F '\t' '{ printf "  %-17s %s\n", $$1, $$2 }'

setup: setup-system setup-python ## set up everything: Debian toolchains (when root) and the Python venv

# Python 3.11 virtual environment: robofish (editable) with the test and lint extras, every package at the
# version constraints.txt pins (pip freeze of a working set-up; `make lock` rewrites it).
setup-python: $(VENV)/.installed ## create .venv with robofish[test,lint], versions from constraints.txt
$(VENV)/.installed: pyproject.toml constraints.txt
	@echo "setting up $(VENV): robofish[test,lint] (editable) with the versions of constraints.txt; first time about a minute"
	python3 -m venv $(VENV)
	$(VENV)/bin/pip install -q --progress-bar off -c constraints.txt -e ".[test,lint]"
	@echo "$(VENV) ready: $$($(VENV)/bin/robofish --version)"
	touch $@

lock: ## (needs .venv) rewrite constraints.txt from the packages installed in .venv
	$(VENV)/bin/pip freeze --all --exclude-editable | sed -E '/^(robofish|pip|setuptools)[ =@]/d' > constraints.txt.tmp
	{ echo "# Versions of the set-up that passed make test (make lock); make setup-python installs with -c constraints.txt."; \
	  cat constraints.txt.tmp; } > constraints.txt && rm constraints.txt.tmp

# Debian packages for the embedded build (.ci/apt-packages.txt: Arm and RISC-V cross compilers, newlib,
# picolibc, QEMU, newlib's source): apt-get runs only when one of them is not installed (dpkg) and we are root
# with apt-get, so after .ci/run has installed them it does nothing; ROBOFISH_NO_APT=1 never runs it.
# Otherwise the embedded tests skip and say why.
SYSTEM_TOOLS := arm-none-eabi-gcc qemu-system-arm riscv64-unknown-elf-gcc qemu-system-riscv32 /usr/src/newlib
setup-system: ## install the Debian cross toolchains and QEMU when missing (root with apt-get only)
	@missing=""; \
	if command -v dpkg-query >/dev/null; then \
	  for p in $(APT_PACKAGES); do dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "ok installed" || missing="$$missing $$p"; done; \
	else \
	  for t in $(SYSTEM_TOOLS); do command -v $$t >/dev/null || [ -e $$t ] || missing="$$missing $$t"; done; \
	fi; \
	if [ -z "$$missing" ]; then :; \
	elif [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null && [ -z "$$ROBOFISH_NO_APT" ]; then \
	  echo "installing Debian packages:$$missing (apt-get, a few minutes)"; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $$missing >/dev/null; \
	else echo "note: missing$$missing (embedded tests will skip; install: $(APT_PACKAGES))"; fi

generate: setup-python ## regenerate generated/ from the derivation (about 6 s)
	$(PYTHON) -m robofish.derivation.codegen.generate --out generated

check-generated: setup-python ## fail with a diff if generated/ is stale
	$(PYTHON) -m robofish.derivation.codegen.generate --check generated

test: setup ## set up, then run the whole test suite (a few minutes)
	$(PYTHON) -m pytest -q

# ruff ([tool.ruff]) and mypy ([tool.mypy]) over the whole tree; both always run, either failing fails the target.
lint: setup-python ## ruff check and mypy over the tree (config in pyproject.toml; about 20 s, 1 s cached)
	@status=0; \
	echo "ruff check ."; $(VENV)/bin/ruff check . || status=1; \
	echo "mypy"; $(VENV)/bin/mypy || status=1; \
	exit $$status

bench: setup-python ## codegen benchmark vs SymPy/SymForce C, lambdify, CasADi (installs robofish[bench] once)
	@$(PYTHON) -c "import symforce" 2>/dev/null || $(VENV)/bin/pip install -q --progress-bar off -c constraints.txt -e ".[bench]"
	$(PYTHON) benchmarks/bench_codegen.py

clean: ## remove build/, results/ and caches (the compiled library cache lives in the user cache)
	rm -rf build results generated/_build .pytest_cache .mypy_cache .ruff_cache

-include mk/*.mk

# targets of the sub-makefiles also set up first
reproduce bench-runtime test-runtime gain-map: setup-python
c-test embedded pil fuzz embedded-all: setup
