"""Accepted domain of the generated functions' inputs: the one set of tables the C API and the Python validated
call are both rendered from (robofish_config.h's rule tables, ``templates/python/parameters.py.jinja``,
``templates/python/backend.py.jinja`` through ``_spec.py``).

- Element rules of ``p``, ``k``, ``ki`` and the parameter combination rules: ``derivation/params.py`` (the
  combination rules as SymPy relations, ``combination_rules``), printed with SymPy's C and Python printers.
- ``CFG_RULES`` / ``GOV_RULES``: the configuration and governor rules, as conjunctions of comparisons between
  vector elements, guard names (``DT_MAX``, ``HALF_PI``; a leading ``-`` negates) and numbers. A comparison is
  false for NaN, and the bounds make +-inf fail, so the rules also enforce finiteness. Both sides evaluate them in
  the call's precision (C: ``robofish_real``; Python: the dtype of the call).
- ``HOLD``: the cross rule of the gains and the hold period (``robofish_dt_ok`` / ``check_hold``), whose zeta
  gains are also the poles the auxiliary update uses (law.zeta_of).
- ``checks_for``: which of these checks apply to a generated function, from its input ports (by name and
  size), so that every new function with a ``p``, ``k`` or ``cfg`` input gets them without a name list.
- Numeric failure (both sides, every function): finite inputs whose outputs are not all finite are rejected
  (C: ``ERR_NUMERIC`` with the safe output; Python: ValueError naming the output).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import sympy as sp

from ..params import PARAM_COMBINATION_RULES, PARAMS

Comparison = tuple[str, str, str]
Rule = tuple[str, tuple[Comparison, ...], str]

# (element, ((lhs, op, rhs), ...), message with {GUARD} placeholders). All comparisons must hold. Order = check order
# (the first failing rule is the one reported, by robofish_check_cfg's *bad and by the Python message).
CFG_RULES: tuple[Rule, ...] = (
    ("dt", (("dt", ">", "0"), ("dt", "<=", "DT_MAX")), "cfg 'dt' must be in (0, {DT_MAX}] s"),
    ("alpha0_min", (("alpha0_min", ">=", "-HALF_PI"),), "cfg needs -pi/2 <= alpha0_min < alpha0_max <= pi/2 (rad)"),
    (
        "alpha0_max",
        (("alpha0_max", ">", "alpha0_min"), ("alpha0_max", "<=", "HALF_PI")),
        "cfg needs -pi/2 <= alpha0_min < alpha0_max <= pi/2 (rad)",
    ),
    (
        "alpha_a_max",
        (("alpha_a_max", ">", "0"), ("alpha_a_max", "<=", "HALF_PI")),
        "cfg 'alpha_a_max' must be in (0, pi/2] rad",
    ),
)
# The desired-surge governor's settings gov (robofish_check_governor: ERR_CFG; validate_governor).
GOV_RULES: tuple[Rule, ...] = (
    ("rho_min", (("rho_min", ">", "0"), ("rho_min", "<", "1")), "governor 'rho_min' must be in (0, 1)"),
    ("g_min", (("g_min", ">", "0"), ("g_min", "<=", "1")), "governor 'g_min' must be in (0, 1]"),
)


@dataclass(frozen=True)
class HoldRule:
    """0 < dt <= DT_MAX and max(zeta) * dt <= ZETA_DT_MAX: the auxiliary update is exact only there."""

    zeta: tuple[str, ...] = ("zeta_1", "zeta_2", "zeta_3", "zeta_4")
    dt_max: str = "DT_MAX"
    bound: str = "ZETA_DT_MAX"

    @property
    def text(self) -> str:
        return f"0 < dt <= {self.dt_max} and max({self.zeta[0]}..{self.zeta[-1]}) * dt <= {self.bound}"


HOLD = HoldRule()

# Input port name -> (check, what the C API reports for it; None: no C API function takes this input as such).
# Sizes must match the vectors of the rules.
INPUT_CHECKS = {
    "p": ("params", "ERR_PARAM"),
    "k": ("gains", "ERR_GAIN"),
    "cfg": ("cfg", "ERR_CFG"),
    "ki": ("integral_gains", "ERR_GAIN"),
    "gov": ("governor", "ERR_CFG"),
}
HOLD_CHECK = ("hold", "ERR_CFG")  # needs both k and cfg


def checks_for(
    name: str, inputs: Iterable[tuple[str, int]], sizes: dict[str, int]
) -> tuple[tuple[str, tuple[str, ...]], ...]:
    """Checks of function ``name`` with input ports ``(port, size)``: ``((check, (ports...)), ...)``.

    ``sizes`` maps each port of INPUT_CHECKS to the lengths the rules are written for; a port of that name with
    another size is a generation error (the rules would not fit it), never a silently unchecked input.
    """
    ports = dict(inputs)
    out: list[tuple[str, tuple[str, ...]]] = []
    for port, (check, _bit) in INPUT_CHECKS.items():
        if port in ports:
            if ports[port] != sizes[port]:
                raise ValueError(
                    f"generated function {name}: input '{port}' has size {ports[port]}, the {check} rules "
                    f"are written for {sizes[port]}; extend derivation/codegen/domain.py"
                )
            out.append((check, (port,)))
    if "k" in ports and "cfg" in ports:
        out.append((HOLD_CHECK[0], ("k", "cfg")))
    return tuple(out)


def combination_rules() -> list[tuple[str, sp.Rel, str]]:
    """The parameter combination rules of derivation/params.py: (text, SymPy relation over the parameter symbols,
    message)."""
    symbols = {e.name: sp.Symbol(e.name, real=True) for e in PARAMS}
    out = []
    for text, msg in PARAM_COMBINATION_RULES:
        rel = sp.sympify(text, locals=symbols)
        if not isinstance(rel, sp.core.relational.Relational) or rel.free_symbols - set(symbols.values()):
            raise ValueError(f"combination rule {text!r} is not a relation of the parameters")
        out.append((text, rel, msg))
    return out


def rule_text(comparisons: tuple[Comparison, ...]) -> str:
    """Human-readable form of one rule: ``dt > 0 and dt <= DT_MAX``."""
    return " and ".join(f"{a} {op} {b}" for a, op, b in comparisons)
