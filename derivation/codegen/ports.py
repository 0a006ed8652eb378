"""Typed layouts of the generated functions' inputs and outputs: element names, units, equation numbers.

A ``Port`` is one argument or result of a generated function: its name, shape and, per element, a name, a unit
and a C identifier (the ``ROBOFISH_<PORT>_<IDENT>`` index macros of robofish_config.h). ``INPUTS`` is the
catalogue of every input vector (the orders of docs/interfaces.md, whose vector table is rendered from it by
``vector_table``); outputs are declared by the builders in functions.py with the same constructors. Orders are
part of the API: append, never reorder.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, replace

from ..params import GAINS, GOVERNOR, INTEGRAL_GAINS, PARAMS, Entry


@dataclass(frozen=True)
class Element:
    """One element of a vector port: display name, unit, and C identifier (index macro suffix)."""

    name: str
    unit: str
    ident: str


def _ident(name: str) -> str:
    """The C identifier of an element name: trailing primes become the derivative order (X_r'' -> X_r2)."""
    stem = name.rstrip("'")
    primes = len(name) - len(stem)
    out = stem + (str(primes) if primes else "")
    if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", out):
        raise ValueError(f"element name {name!r} has no C identifier; give one explicitly")
    return out


def element(name: str, unit: str, ident: str | None = None) -> Element:
    return Element(name, unit, ident or _ident(name))


@dataclass(frozen=True)
class Port:
    """A named input or output: shape, element layout (empty for matrices), description, equation numbers.

    ``flag``: 0/1 values (bools in the Python results, status bits in the C API). ``unit`` is the unit of every
    element of a port without an element layout (matrices)."""

    name: str
    rows: int
    cols: int
    what: str
    elements: tuple[Element, ...] = ()
    unit: str = ""
    eqs: str = ""
    flag: bool = False

    def __post_init__(self) -> None:
        if self.elements and len(self.elements) != self.rows * self.cols:
            raise ValueError(f"port {self.name}: {len(self.elements)} element names for {self.rows} x {self.cols}")
        if len({e.ident for e in self.elements}) != len(self.elements):
            raise ValueError(f"port {self.name}: duplicate element identifiers")

    @property
    def size(self) -> int:
        return self.rows * self.cols

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(e.name for e in self.elements)

    @property
    def units(self) -> tuple[str, ...]:
        """Per element (every element of a matrix has ``unit``)."""
        return tuple(e.unit for e in self.elements) if self.elements else (self.unit,) * self.size

    @property
    def unit_text(self) -> str:
        """The units in one string: one unit if all are equal, else the list."""
        units = self.units
        return units[0] if len(set(units)) == 1 else ", ".join(units)

    @property
    def doc(self) -> str:
        """One-line description (C banners, _spec, docstrings)."""
        eqs = f", {self.eqs}" if self.eqs else ""
        unit = f" ({self.unit_text})" if self.unit_text else ""
        if self.size == 1:
            return f"{self.what}{unit}{eqs}"
        if self.elements:
            return f"[{', '.join(self.names)}]{unit}: {self.what}{eqs}"
        return f"{self.what} ({self.rows} x {self.cols}{'; ' + self.unit if self.unit else ''}){eqs}"

    def renamed(self, name: str, what: str | None = None, eqs: str | None = None) -> Port:
        """The same layout under another port name (e.g. lam -> lam_next)."""
        return replace(self, name=name, what=self.what if what is None else what, eqs=self.eqs if eqs is None else eqs)

    def derivative(self, name: str, what: str, eqs: str = "") -> Port:
        """The layout of d/dt of this vector: names primed, units per s."""
        els = tuple(element(e.name + "'", _per_second(e.unit), e.ident + "_dot") for e in self.elements)
        return Port(name, self.rows, self.cols, what, els, eqs=eqs)


def _per_second(unit: str) -> str:
    if unit in ("", "1"):
        return "1/s"
    m = re.fullmatch(r"(.*)/s(\^(\d+))?", unit)
    if m:
        return f"{m.group(1)}/s^{int(m.group(3) or 1) + 1}"
    return f"{unit}/s"


def vector(
    name: str, what: str, elements: list[tuple[str, str]] | list[Element], eqs: str = "", flag: bool = False
) -> Port:
    """A column vector with named elements ``(name, unit)`` (or Elements)."""
    els = tuple(e if isinstance(e, Element) else element(*e) for e in elements)
    return Port(name, len(els), 1, what, els, eqs=eqs, flag=flag)


def scalar(name: str, what: str, unit: str = "", eqs: str = "", flag: bool = False) -> Port:
    """A scalar port; its one element carries the port's name."""
    return Port(name, 1, 1, what, (element(name, unit),), eqs=eqs, flag=flag)


def matrix(name: str, rows: int, cols: int, what: str, unit: str = "", eqs: str = "") -> Port:
    """A matrix port (column-major, no element names)."""
    return Port(name, rows, cols, what, unit=unit, eqs=eqs)


def from_entries(name: str, what: str, entries: tuple[Entry, ...], eqs: str = "") -> Port:
    """A vector whose elements are a parameter table (derivation/params.py)."""
    return vector(name, what, [(e.name, e.unit) for e in entries], eqs)


# Controller configuration cfg (the C API's and the validated call's; rules: domain.py CFG_RULES).
CFG: tuple[Entry, ...] = (
    Entry("dt", 0.66, "s", "hold period over which lambda is advanced", "any"),
    Entry("alpha0_min", math.radians(-50.0), "rad", "lower tail-bias limit (Sec. IV: -50 deg)", "any"),
    Entry("alpha0_max", math.radians(50.0), "rad", "upper tail-bias limit (Sec. IV: 50 deg)", "any"),
    Entry("alpha_a_max", math.radians(30.0), "rad", "tail-amplitude limit (Sec. IV: 30 deg; the minimum is 0)", "any"),
)

X = vector(
    "x",
    "plant state: position and heading in {I}, velocities in {B}",
    [("X", "m"), ("Y", "m"), ("psi", "rad"), ("V_cx", "m/s"), ("V_cy", "m/s"), ("omega_z", "rad/s")],
    "eqs. 2-4, 11-13",
)
LAM = vector(
    "lam",
    "auxiliary system state",
    [("lambda_1", "m"), ("lambda_2", "m/s"), ("lambda_3", "rad"), ("lambda_4", "rad/s")],
    "eqs. 48-51",
)
REF = vector(
    "ref",
    "reference jet: path X_r, Y_r and desired surge u_r with their derivatives",
    [
        ("X_r", "m"),
        ("X_r'", "m/s"),
        ("X_r''", "m/s^2"),
        ("X_r'''", "m/s^3"),
        ("Y_r", "m"),
        ("Y_r'", "m/s"),
        ("Y_r''", "m/s^2"),
        ("Y_r'''", "m/s^3"),
        ("u_r", "m/s"),
        ("u_r'", "m/s^2"),
        ("u_r''", "m/s^3"),
    ],
    "eq. 19",
)
U = vector("u", "implementable inputs", [element("u1", "rad^2", "u_1"), element("u2", "rad^3", "u_2")], "eqs. 22-23")
V = vector("v", "nominal inputs", [element("v1", "rad^2", "v_1"), element("v2", "rad^3", "v_2")], "eqs. 58-59")
TAIL = vector("tail", "tail bias and amplitude", [("alpha_0", "rad"), ("alpha_a", "rad")], "eqs. 22-23")
XI = vector("xi", "integral states of the integral law", [("xi_x", "m s"), ("xi_y", "m s")])
FLAGS = vector("flags", "status flags", [("saturated", "0/1"), ("ref_slow", "0/1"), ("eta_singular", "0/1")], flag=True)

_INPUT_LIST: tuple[Port, ...] = (
    X,
    LAM,
    REF,
    from_entries("p", "model parameters", PARAMS, "Table I"),
    from_entries("k", "controller gains", GAINS, "Sec. IV"),
    XI,
    from_entries("ki", "gains of the integral law", INTEGRAL_GAINS),
    from_entries("gov", "desired-surge governor settings", GOVERNOR),
    vector(
        "delta",
        "input terms B[0,:] (u - v), B[1,:] (u - v) of lambda_2', lambda_4'",
        [("delta_2", "m/s^2"), ("delta_4", "rad/s^2")],
        "eq. 38",
    ),
    from_entries("cfg", "controller configuration", CFG, "Sec. IV"),
    U,
    V,
    TAIL,
    vector(
        "alpha_jet",
        "instantaneous tail angle",
        [("alpha", "rad"), ("alpha'", "rad/s"), ("alpha''", "rad/s^2")],
        "eq. 1",
    ),
    scalar("t", "time; tail angle alpha(t) = alpha_0 + alpha_a sin(omega_a t)", "s"),
    scalar("t0", "start time of the beat", "s"),
    scalar("h", "step", "s"),
    vector("w", "uniform water current in {I}", [("w_x", "m/s"), ("w_y", "m/s")]),
    vector(
        "cur",
        "water current in {I} at t0 and its rate: w(t) = w(t0) + w' (t - t0)",
        [("w_x", "m/s"), ("w_y", "m/s"), ("w_x'", "m/s^2"), ("w_y'", "m/s^2")],
    ),
    matrix("cov", 6, 6, "state covariance, symmetric", "units of x squared"),
    vector(
        "q",
        "process noise spectral densities",
        [
            ("q_X", "m^2/s"),
            ("q_Y", "m^2/s"),
            ("q_psi", "rad^2/s"),
            ("q_Vcx", "m^2/s^3"),
            ("q_Vcy", "m^2/s^3"),
            ("q_omega", "rad^2/s^3"),
        ],
    ),
    vector("z", "measured pose", [("X_meas", "m"), ("Y_meas", "m"), ("psi_meas", "rad")]),
    vector("r", "measurement noise variances", [("r_X", "m^2"), ("r_Y", "m^2"), ("r_psi", "rad^2")]),
)
INPUTS: dict[str, Port] = {p.name: p for p in _INPUT_LIST}


def _md(text: str) -> str:
    return text.replace("|", "\\|")


VECTOR_TABLE_BEGIN = (
    "<!-- vector table: rendered from derivation/codegen/ports.py (vector_table); "
    "tests/test_interface_spec.py checks it -->"
)
VECTOR_TABLE_END = "<!-- end of vector table -->"


def vector_table() -> list[str]:
    """The vector table of docs/interfaces.md (rows of INPUTS and the controller flags), as Markdown lines."""
    rows = ["| name | length | order | units | eqs. | meaning |", "|---|---|---|---|---|---|"]
    for p in (*_INPUT_LIST, FLAGS):
        length = str(p.size) if p.cols == 1 else f"{p.rows}×{p.cols}"
        order = ", ".join(p.names) if p.elements else "column-major"
        rows.append(f"| `{p.name}` | {length} | {_md(order)} | {_md(p.unit_text)} | {p.eqs} | {_md(p.what)} |")
    return rows
