"""Console messages of the ``robofish`` command: logging (``-q``/``-v``), warnings as one clean line each, the
gain-condition note once per run, and whether to draw a progress bar.

Everything goes to stderr through the logger ``robofish`` (results go to stdout): ``robofish: text`` for notes,
``robofish: warning: text`` for warnings. Levels: ``-q`` errors only; default notes and warnings; ``-v`` also
details (backend and cache folder, settings used, files written).
"""

from __future__ import annotations

import logging
import sys
import warnings
from typing import TextIO

LOG = logging.getLogger("robofish")
_LEVELS = {-1: logging.ERROR, 0: logging.INFO, 1: logging.DEBUG}


class _Format(logging.Formatter):
    def format(self, record: logging.LogRecord) -> str:
        kind = f"{record.levelname.lower()}: " if record.levelno >= logging.WARNING else ""
        return "robofish: " + kind + " ".join(record.getMessage().split())  # one line


def setup_logging(verbosity: int, stream: TextIO | None = None) -> None:
    """Route the logger ``robofish`` to ``stream`` (default: the current sys.stderr) at the level of
    ``verbosity`` (-1 quiet, 0 default, 1 verbose); replaces the handler of an earlier call."""
    for h in [h for h in LOG.handlers if getattr(h, "_robofish_cli", False)]:
        LOG.removeHandler(h)
    handler = logging.StreamHandler(stream if stream is not None else sys.stderr)
    handler.setFormatter(_Format())
    handler._robofish_cli = True  # type: ignore[attr-defined]  # our marker on a stdlib handler (removed above)
    LOG.addHandler(handler)
    LOG.setLevel(_LEVELS[max(-1, min(1, verbosity))])
    LOG.propagate = False


def progress_enabled(no_progress: bool, verbosity: int, stream: TextIO | None = None) -> bool:
    """A progress bar only on a terminal, and not with --no-progress or -q."""
    s = stream if stream is not None else sys.stderr
    return not no_progress and verbosity >= 0 and bool(getattr(s, "isatty", lambda: False)())


class WarningRouter:
    """Context manager: every warning becomes one log line (each distinct text once, no source line); gain-
    condition warnings are collected and said together in one line by ``flush_gains()`` (call it once the run
    is set up, before it starts) or at exit."""

    def __init__(self) -> None:
        self._seen: set[tuple[type, str]] = set()
        self._gains: dict[str, tuple[tuple[str, ...], tuple[float, ...]]] = {}
        self._said_gains = False
        self._ctx = warnings.catch_warnings()

    def __enter__(self) -> WarningRouter:
        self._ctx.__enter__()
        if not sys.warnoptions:  # -W / PYTHONWARNINGS given: the user's filters decide what is shown
            warnings.simplefilter("always")
        warnings.showwarning = self._show
        return self

    def __exit__(self, *exc) -> None:
        try:
            if exc[0] is None:
                self.flush_gains()
        finally:
            self._ctx.__exit__(*exc)

    def _show(self, message, category, filename, lineno, file=None, line=None) -> None:  # noqa: ANN001
        from robofish.generated import GainConditionWarning

        if isinstance(message, GainConditionWarning) and message.gains:
            if message.gains not in self._gains:
                self._gains[message.gains] = (message.conditions, message.values)
                if self._said_gains:  # a new gain set after the note: say it too
                    self._said_gains = False
            return
        key = (category, str(message))
        if key not in self._seen:
            self._seen.add(key)
            LOG.warning("%s", message)

    def flush_gains(self) -> None:
        """Say the collected gain-condition violations, once, in one line."""
        if self._said_gains or not self._gains:
            return
        self._said_gains = True
        LOG.warning("%s", gain_note(self._gains))


def gain_note(found: dict[str, tuple[tuple[str, ...], tuple[float, ...]]]) -> str:
    """One line for the violated continuous-time gain conditions, naming the gain sets and the presets."""
    from robofish import generated as G

    parts = [f"{gains} violates " + ", ".join(f"{c} ({v:.3g})" for c, v in zip(conds, vals))
             for gains, (conds, vals) in found.items()]
    presets = "; ".join(f"{n}: {G.GAIN_PRESET_NOTES.get(n, '')}" for n in G.GAIN_PRESETS)
    return ("; ".join(parts) + ": no continuous-time Lyapunov guarantee; check the sampled loop with robofish gains. "
            f"Gain presets (--preset): {presets}")
