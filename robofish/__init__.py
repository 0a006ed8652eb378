"""robofish: backstepping trajectory tracking for a tail-actuated robotic fish (Castano & Tan).

Sub-packages: ``robofish.derivation`` (SymPy, build time only), ``robofish.generated`` (emitted code),
``robofish.runtime`` (simulation; imports generated code only). Command line: ``robofish`` or
``python -m robofish``.
"""

__version__ = "0.1.0"
