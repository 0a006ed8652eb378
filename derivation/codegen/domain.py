"""Accepted domain of the generated functions' inputs: the one table the C API and the Python validated call
are both rendered from (``templates/c/robofish.c.jinja``, ``templates/python/parameters.py.jinja``,
``templates/python/backend.py.jinja`` through ``_spec.py``).

- Element rules of ``p`` and ``k`` and the parameter combination rules: ``derivation/params.py``.
- ``CFG_RULES``: the configuration rules, as conjunctions of comparisons between cfg elements, guard names
  (``DT_MAX``, ``HALF_PI``; a leading ``-`` negates) and numbers. A comparison is false for NaN, and the
  bounds make +-inf fail, so the rules also enforce finiteness. Both sides evaluate them in the call's
  precision (C: ``robofish_real``; Python: the dtype of the call).
- ``HOLD_RULE``: the cross rule of the gains and the hold period (``robofish_dt_ok`` / ``check_hold``).
- ``checks_for``: which of these checks apply to a generated function, from its input ports (by name and
  size), so that every new function with a ``p``, ``k`` or ``cfg`` input gets them without a name list.
- Numeric failure (both sides, every function): finite inputs whose outputs are not all finite are rejected
  (C: ``ERR_NUMERIC`` with the safe output; Python: ValueError naming the output).
"""

from __future__ import annotations

import re
from typing import Callable, Iterable

# (cfg element, ((lhs, op, rhs), ...), message with {GUARD} placeholders). All comparisons must hold. Order = check order (the first
# failing rule is the one reported, by robofish_check_cfg's *bad and by the Python message).
CFG_RULES: tuple[tuple[str, tuple[tuple[str, str, str], ...], str], ...] = (
    ("dt", (("dt", ">", "0"), ("dt", "<=", "DT_MAX")), "cfg 'dt' must be in (0, {DT_MAX}] s"),
    ("alpha0_min", (("alpha0_min", ">=", "-HALF_PI"),), "cfg needs -pi/2 <= alpha0_min < alpha0_max <= pi/2 (rad)"),
    ("alpha0_max", (("alpha0_max", ">", "alpha0_min"), ("alpha0_max", "<=", "HALF_PI")),
     "cfg needs -pi/2 <= alpha0_min < alpha0_max <= pi/2 (rad)"),
    ("alpha_a_max", (("alpha_a_max", ">", "0"), ("alpha_a_max", "<=", "HALF_PI")), "cfg 'alpha_a_max' must be in (0, pi/2] rad"),
)
HOLD_RULE = "0 < dt <= DT_MAX and max(zeta_1..zeta_4) * dt <= ZETA_DT_MAX"

# Input port name -> (check, what the C API reports for it; None: no C API function takes this input, the
# rule is the Python runtime's). Sizes must match the vectors of the rules.
INPUT_CHECKS = {"p": ("params", "ERR_PARAM"), "k": ("gains", "ERR_GAIN"), "cfg": ("cfg", "ERR_CFG"),
                "ki": ("integral_gains", None), "gov": ("governor", None)}
HOLD_CHECK = ("hold", "ERR_CFG")  # needs both k and cfg


def checks_for(name: str, inputs: Iterable[tuple[str, int]], sizes: dict[str, int]) -> tuple[tuple[str, tuple[str, ...]], ...]:
    """Checks of function ``name`` with input ports ``(port, size)``: ``((check, (ports...)), ...)``.

    ``sizes`` maps each port of INPUT_CHECKS to the lengths the rules are written for; a port of that name with
    another size is a generation error (the rules would not fit it), never a silently unchecked input.
    """
    ports = dict(inputs)
    out: list[tuple[str, tuple[str, ...]]] = []
    for port, (check, _bit) in INPUT_CHECKS.items():
        if port in ports:
            if ports[port] != sizes[port]:
                raise ValueError(f"generated function {name}: input '{port}' has size {ports[port]}, the {check} rules "
                                 f"are written for {sizes[port]}; extend derivation/codegen/domain.py")
            out.append((check, (port,)))
    if "k" in ports and "cfg" in ports:
        out.append((HOLD_CHECK[0], ("k", "cfg")))
    return tuple(out)


_TOKEN = re.compile(r"[A-Za-z_][A-Za-z0-9_]*|\d+\.?\d*(?:[eE][+-]?\d+)?")


def translate(expr: str, name: Callable[[str], str], number: Callable[[str], str]) -> str:
    """Rewrite the identifiers and numbers of a rule expression (``'K_1*K_Xe - 1/4 > 0'``) with ``name`` and
    ``number``; operators and parentheses are kept. Used for both the C and the Python rendering."""
    if not re.fullmatch(r"[A-Za-z0-9_ .+\-*/()<>=]+", expr):
        raise ValueError(f"cannot translate rule {expr!r}")
    out, pos = [], 0
    for m in _TOKEN.finditer(expr):
        out.append(expr[pos:m.start()])
        tok = m.group(0)
        out.append(number(tok) if tok[0].isdigit() else name(tok))
        pos = m.end()
    out.append(expr[pos:])
    return "".join(out)


def cfg_rule_text(comparisons: tuple[tuple[str, str, str], ...]) -> str:
    """Human-readable form of one rule: ``dt > 0 and dt <= DT_MAX``."""
    return " and ".join(f"{a} {op} {b}" for a, op, b in comparisons)
