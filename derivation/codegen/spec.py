"""The typed spec of one generated function: its CasADi Function, typed ports, doc, precisions, role, sizes.

``make(name, inputs, outputs, doc)`` is the one constructor the builders of functions.py use: inputs are port
names of ``ports.INPUTS`` with their CasADi symbols, outputs ``(Port, SX)`` pairs (densified: the C buffers hold
every entry, column-major). Everything downstream (C, Python, docs, the C API's index macros) reads the spec.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import casadi as ca
import sympy as sp

from .ports import INPUTS, Port

BOTH: tuple[str, ...] = ("double", "float32")
DOUBLE: tuple[str, ...] = ("double",)  # host-only functions (simulation plant, analysis Jacobians, EKF)
# Roles: the folder of generated/c a function's C goes to. KERNEL: the controller's functions, what the embedded
# C API and a firmware can call (both precisions: float32 is the MCU's); SIM: host only, used by the Python
# runtime and the host simulation (plants, references, estimator, analysis Jacobians).
KERNEL = "kernels"
SIM = "sim"
ROLES: tuple[str, ...] = (KERNEL, SIM)


@dataclass(frozen=True)
class FunctionSpec:
    """One generated function."""

    name: str
    function: ca.Function
    inputs: tuple[Port, ...]
    outputs: tuple[Port, ...]
    doc: str
    precisions: tuple[str, ...] = BOTH
    role: str = KERNEL  # KERNEL or SIM: generated/c/<role>/
    sympy_size: int = 0  # count_ops of the un-shared SymPy expressions it was built from (0 if not SymPy-built)
    loop_ops: int = 0  # for MX loops (resolved_beat*): SX instructions executed per call (body x iterations)

    def __post_init__(self) -> None:
        if self.role not in ROLES:
            raise ValueError(f"{self.name}: role {self.role!r} is not one of {ROLES}")
        if self.role == KERNEL and "float32" not in self.precisions:
            raise ValueError(f"{self.name}: a kernel (embedded) function needs a float32 variant; host only: role SIM")

    @property
    def op_count(self) -> int:
        """SX instructions per call (the CasADi instruction count, or loop_ops for MX loops)."""
        return self.loop_ops or int(self.function.n_instructions())

    def port(self, name: str) -> Port:
        """The input or output named ``name``."""
        for p in (*self.inputs, *self.outputs):
            if p.name == name:
                return p
        raise KeyError(f"{self.name} has no port {name!r}")


Output = tuple[Port, ca.SX]


def _check(name: str, ports: Sequence[Port], shapes: Sequence[tuple[int, int]]) -> None:
    for p, shape in zip(ports, shapes):
        if (p.rows, p.cols) != tuple(shape):
            raise ValueError(f"{name}: port {p.name} is declared {p.rows} x {p.cols}, its expression is {shape}")


def make(
    name: str,
    symbols: Mapping[str, ca.SX],
    inputs: Sequence[str],
    outputs: Sequence[Output],
    doc: str,
    sympy_size: int = 0,
    precisions: tuple[str, ...] = BOTH,
    role: str = KERNEL,
) -> FunctionSpec:
    """An SX function ``robofish_<name>`` of the input ports ``inputs`` (their symbols from ``symbols``)."""
    in_ports = tuple(INPUTS[n] for n in inputs)
    out_ports = tuple(p for p, _ in outputs)
    _check(name, in_ports, [symbols[n].shape for n in inputs])
    _check(name, out_ports, [e.shape for _, e in outputs])
    f = ca.Function(
        f"robofish_{name}",
        [symbols[n] for n in inputs],
        [ca.densify(e) for _, e in outputs],
        list(inputs),
        [p.name for p in out_ports],
        {"cse": True},
    )
    return FunctionSpec(name, f, in_ports, out_ports, doc, precisions, role, sympy_size)


def make_mx(
    name: str,
    function: ca.Function,
    outputs: Sequence[Port],
    doc: str,
    loop_ops: int,
    precisions: tuple[str, ...] = BOTH,
    role: str = KERNEL,
) -> FunctionSpec:
    """The spec of an MX function (the beat loops) whose inputs are ports of ``INPUTS`` by name."""
    in_ports = tuple(INPUTS[n] for n in function.name_in())
    _check(name, in_ports, [function.size_in(i) for i in range(function.n_in())])
    _check(name, outputs, [function.size_out(i) for i in range(function.n_out())])
    if tuple(function.name_out()) != tuple(p.name for p in outputs):
        raise ValueError(f"{name}: output names {function.name_out()} differ from the ports")
    return FunctionSpec(name, function, in_ports, tuple(outputs), doc, precisions, role, 0, loop_ops)


def sympy_size(exprs: Sequence[sp.Expr]) -> int:
    """Operation count of the expression trees, every repeated sub-tree counted again (no sharing)."""
    return int(sum(sp.count_ops(e, visual=False) for e in exprs))
