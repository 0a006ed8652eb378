"""Python literals and docstring text for the Python templates, wrapped at the project's 120 columns.

The generated Python must pass ``ruff check`` (E501 at 120 columns) without a formatter run after rendering, and
stay byte-for-byte reproducible: these Jinja filters lay out a literal deterministically. A literal that fits on
its line is written inline (``repr``, strings in double quotes where that needs no escape); one that does not is
written one element per line with a trailing comma (tuples, lists, dicts), and a long string as implicitly
concatenated pieces split at spaces, inside parentheses. Every rendering is checked with ``ast.literal_eval``.
An atom wider than its room (a number, one word of a string) is written as it is: ruff reports that line.
"""

from __future__ import annotations

import ast
import textwrap
from typing import Any

WIDTH = 120
_STEP = 4


def pystr(s: str) -> str:
    """``repr(s)``, in double quotes unless that would need escapes."""
    r = repr(s)
    if r.startswith("'") and '"' not in s and "\\" not in s:
        r = '"' + r[1:-1].replace("\\'", "'") + '"'
    return r


def _inline(value: Any) -> str:
    if isinstance(value, str):
        return pystr(value)
    if isinstance(value, tuple):
        body = ", ".join(_inline(v) for v in value)
        return f"({body},)" if len(value) == 1 else f"({body})"
    if isinstance(value, list):
        return "[" + ", ".join(_inline(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{_inline(k)}: {_inline(v)}" for k, v in value.items()) + "}"
    return repr(value)


def _split_string(s: str, room: int) -> list[str]:
    """``s`` as pieces whose literals are at most ``room`` characters, split after spaces."""
    pieces: list[str] = []
    cur = ""
    for word in s.split(" "):
        cand = word if not cur else cur + " " + word
        if cur and len(pystr(cand + " ")) > room:
            pieces.append(cur + " ")
            cur = word
        else:
            cur = cand
    pieces.append(cur)
    return pieces


def _layout(value: Any, col: int, indent: int, tail: int) -> str:
    flat = _inline(value)
    if col + len(flat) + tail <= WIDTH:
        return flat
    inner = indent + _STEP
    pad = " " * inner
    if isinstance(value, str):
        parts = _split_string(value, WIDTH - inner)
        return "(\n" + "".join(f"{pad}{pystr(p)}\n" for p in parts) + " " * indent + ")"
    if isinstance(value, tuple | list):
        items = [_layout(v, inner, inner, 1) + "," for v in value]
        opening, closing = ("(", ")") if isinstance(value, tuple) else ("[", "]")
    elif isinstance(value, dict):
        items = []
        for k, v in value.items():
            flat_v = _inline(v)
            key = _layout(k, inner, inner, 2 + (len(flat_v) + 1 if len(flat_v) <= 20 else 0)) + ": "
            last = key.rsplit("\n", 1)[-1]
            col_v = len(last) if "\n" in key else inner + len(key)
            items.append(f"{key}{_layout(v, col_v, inner, 1)},")
        opening, closing = "{", "}"
    else:
        return flat  # a number or a name: nothing to wrap
    # fill: consecutive one-line items share a line up to the width; a multi-line item stands alone
    lines: list[str] = []
    for item in items:
        if lines and "\n" not in item and "\n" not in lines[-1] and len(lines[-1]) + 1 + len(item) <= WIDTH:
            lines[-1] += " " + item
        else:
            lines.append(pad + item)
    return opening + "\n" + "\n".join(lines) + "\n" + " " * indent + closing


def pyfmt(value: Any, col: int = 0, indent: int | None = None, tail: int = 0) -> str:
    """Jinja filter: ``value`` as a Python literal starting at column ``col`` of a line indented by ``indent``
    (default: ``col``), followed by ``tail`` characters on its last line (a comma, a closing bracket)."""
    text = _layout(value, col, col if indent is None else indent, tail)
    if ast.literal_eval(text) != value:
        raise ValueError(f"pyfmt: {text!r} does not read back as {value!r}")
    return text


def wraptext(text: str, indent: int = 0, first: int = 0, hanging: int = 0) -> str:
    """Jinja filter: ``text`` wrapped at 120 columns for a docstring or comment; the first line starts at column
    ``first`` (what the template writes before it), continuation lines are indented by ``indent + hanging``."""
    lines = textwrap.wrap(text, width=WIDTH - indent, initial_indent=" " * (first - indent) if first > indent else "",
                          subsequent_indent=" " * hanging, break_long_words=False, break_on_hyphens=False)
    if not lines:
        return ""
    lines[0] = lines[0].lstrip(" ")
    return ("\n" + " " * indent).join(lines)
