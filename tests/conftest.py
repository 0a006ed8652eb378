"""Shared pytest configuration: make tests/ importable for the helper modules."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import warnings  # noqa: E402

import pytest  # noqa: E402


@pytest.fixture
def quiet_warnings():
    """Silence warnings (e.g. the expected GainConditionWarning for the paper's gains) inside a test."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        yield
