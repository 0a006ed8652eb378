"""Shared pytest configuration: make tests/ importable for the helper modules."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
