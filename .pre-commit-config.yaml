# pre-commit hooks: pip install pre-commit && pre-commit install (CONTRIBUTING.md).
# Every hook runs a tool of the project's .venv (make setup-python), at the version constraints.txt pins, so
# the hooks need no network and agree with make lint and make check-generated.
repos:
  - repo: local
    hooks:
      - id: ruff
        name: ruff check
        entry: .venv/bin/ruff check --force-exclude
        language: system
        types_or: [python, pyi, jupyter]
        require_serial: true
      - id: mypy
        name: mypy (the whole tree, as configured in pyproject.toml)
        entry: .venv/bin/mypy
        language: system
        types_or: [python, pyi]
        pass_filenames: false
        require_serial: true
      - id: check-generated
        name: generated/ is what make generate writes
        entry: make -s check-generated
        language: system
        files: ^(derivation|templates|generated)/
        pass_filenames: false
        require_serial: true
