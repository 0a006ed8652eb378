"""The Python templates' literal and text wrapping (derivation/codegen/pyformat.py): round trip and width."""

import ast

import pytest

from robofish.derivation.codegen.pyformat import WIDTH, pyfmt, pystr, wraptext

LONG_DOC = "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): plant state: position and heading " * 3
VALUES = [
    "short",
    'with "quotes" and \'apostrophes\'',
    "back\\slash",
    LONG_DOC,
    tuple(f"name_{i}" for i in range(40)),
    [0.725, -0.217, 1e-09, 9.42477796076938] * 10,
    ("x", 6, 1, LONG_DOC, ["X", "Y", "psi"]),
    ("single",),
    {"double": {"tail": 1e-12, "floor_tail": 1e-09}, "float32": {"tail": 0.0001}, "a long key " * 9: 1},
    (("params", ("p",)), ("gains", ("k",))),
]


@pytest.mark.parametrize("col", [0, 12, 40])
@pytest.mark.parametrize("value", VALUES, ids=range(len(VALUES)))
def test_literal_reads_back_and_fits(value, col):
    text = pyfmt(value, col, col, 1)
    assert ast.literal_eval(text) == value
    assert type(ast.literal_eval(text)) is type(value)
    lines = (" " * col + text + ",").split("\n")
    assert max(len(line) for line in lines) <= WIDTH, text


def test_short_literal_stays_inline():
    assert pyfmt(("a", "b"), 0) == '("a", "b")'
    assert pyfmt(("a",), 0) == '("a",)'
    assert pystr("it's") == '"it\'s"'
    assert pystr('say "hi"') == repr('say "hi"')


def test_wraptext_width_and_words():
    text = " ".join(f"word{i}" for i in range(80))
    out = wraptext(text, indent=4, first=7, hanging=4)
    lines = out.split("\n")
    assert len(" " * 7 + lines[0]) <= WIDTH
    assert all(len(line) <= WIDTH and line.startswith("        ") for line in lines[1:])
    assert " ".join(out.split()) == text
