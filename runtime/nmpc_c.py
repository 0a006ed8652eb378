"""Generated C of the NMPC: CasADi code generation of the same solver the controller runs (``nmpc_ocp``).

The solver Function (sqpmethod + qrqp: ``rti`` or ``sqp``; the interior-point plugins call compiled libraries
CasADi cannot emit) is built with ``expand=False`` (its stages are calls of one stage Function, compact C) and
written with ``initial_stage`` and ``disturbance_update`` (the whole controller step but the shift of the
plan) into one C file per configuration:

    robofish_nmpc_<solver>_N<horizon>[_f32].c / .h   (robofish_nmpc_<solver>, robofish_nmpc_initial_stage,
                                                      robofish_nmpc_disturbance_update)

with the CasADi calling convention (``SZ_ARG``, ``SZ_RES``, ``SZ_IW``, ``SZ_W`` in the header; inputs x0, p, lbx,
ubx, lbg, ubg, lam_x0, lam_g0; outputs x, f, g, lam_x, lam_g, lam_p). ``float32`` writes casadi_real = float,
casadi_int = int and a math header (``robofish_nmpc_f32math.h``, to be force-included with
``-fsingle-precision-constant``) that maps libm to its float functions.

These files are not committed under generated/: at N = 15 the C is ~0.5 MB per configuration, it depends on
run-time options (horizon, solver, QP solver), and it is the code generation of a run-time problem, not of
the derivation. They go into the ``nmpc`` subfolder of the generated library's cache (``$ROBOFISH_CACHE``, else the
user cache ``~/.cache/robofish``, else a private temporary folder; generated/_backend.py), named by the SHA-256 of
the C text and the flags, and are compiled there on first use.
``load_host`` gives the compiled double library as CasADi Functions (``casadi.external``), called exactly like
the CasADi solver it came from; ``load_host_f32`` the float32 library through ctypes (float64 at the boundary).
"""

from __future__ import annotations

import ctypes
import hashlib
import os
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

import casadi as ca
import numpy as np

from ..generated import _backend
from . import nmpc_ocp as O

CODEGEN_SOLVERS = ("rti", "sqp")  # sqpmethod + qrqp: self-contained C (ipopt/fatrop link compiled libraries)
PRECISIONS = ("double", "float32")
F32_MATH_HEADER = "robofish_nmpc_f32math.h"
F32_FLAGS = ("-fsingle-precision-constant", "-include", F32_MATH_HEADER)
_F32_MATH = """/* Written by robofish/runtime/nmpc_c.py: force-included into the float32 NMPC C so that the generated
 * calls of libm use the float functions (no double arithmetic on a single-precision FPU). */
#include <math.h>
#define cos cosf
#define sin sinf
#define sqrt sqrtf
#define atan atanf
#define atan2 atan2f
#define fabs fabsf
#define fmax fmaxf
#define fmin fminf
#define exp expf
#define log logf
#define pow powf
#define floor floorf
#define ceil ceilf
"""


@dataclass(frozen=True)
class NMPCCode:
    """One configuration of the generated NMPC (the NMPCOptions fields the C depends on)."""

    horizon: int = O.DEFAULT_HORIZON
    solver: str = "rti"
    n_rk4: int = 1
    max_iter: int = 100
    tol: float = 1e-6
    qpsol: str = "qrqp"

    def __post_init__(self) -> None:
        if self.solver not in CODEGEN_SOLVERS:
            raise ValueError(f"CasADi emits C for the NMPC solvers {CODEGEN_SOLVERS} (sqpmethod + qrqp), "
                             f"not {self.solver!r}")
        if self.qpsol != "qrqp":
            raise ValueError(f"the generated NMPC uses qrqp (self-contained C), not {self.qpsol!r}")

    @property
    def function_name(self) -> str:
        return f"robofish_nmpc_{self.solver}"

    def stem(self, precision: str = "double") -> str:
        return f"robofish_nmpc_{self.solver}_N{self.horizon}" + ("_f32" if precision == "float32" else "")

    def solver_function(self) -> ca.Function:
        """The CasADi solver the C is generated from (MX, not expanded)."""
        return O.build_solver(self.horizon, self.n_rk4, self.solver, self.max_iter, float(self.tol), self.qpsol,
                              expand=False)


def generate_sources(code: NMPCCode, out_dir: Path, precision: str = "double", int32: bool = False) -> Path:
    """Write <stem>.c/.h (solver, initial_stage, disturbance_update) into ``out_dir``; returns the .c path.

    ``int32``: casadi_int = int (halves the integer work and the sparsity tables on a 32-bit MCU; always so in
    float32); the double default (long long) is what ``casadi.external`` loads."""
    if precision not in PRECISIONS:
        raise ValueError(f"precision must be one of {PRECISIONS}, got {precision!r}")
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    opts: dict = {"with_header": True}
    if int32 or precision == "float32":
        opts.update(casadi_int="int")
    if precision == "float32":
        opts.update(casadi_real="float")
        (out_dir / F32_MATH_HEADER).write_text(_F32_MATH)
    stem = code.stem(precision)
    cg = ca.CodeGenerator(f"{stem}.c", opts)
    cg.add(code.solver_function())
    cg.add(O.initial_stage(code.n_rk4))
    cg.add(O.disturbance_update(code.n_rk4))
    cg.generate(str(out_dir) + os.sep)
    return out_dir / f"{stem}.c"


def _cache_dirs() -> list[Path]:
    """The generated library's cache folders (generated/_backend.py's rules: $ROBOFISH_CACHE, the user cache, a
    private temporary folder), each with an ``nmpc`` subfolder."""
    return [d / "nmpc" for d in _backend._cache_dirs()]


def build_host(code: NMPCCode, precision: str = "double", opt: str = "-O2") -> Path:
    """Generate and compile the host shared library (cached by the SHA-256 of the C and the flags); its path."""
    cc = os.environ.get("CC") or shutil.which("cc") or shutil.which("gcc")
    if not cc:
        raise RuntimeError("no C compiler found (set CC) for the generated NMPC")
    with tempfile.TemporaryDirectory() as tmp:
        src = generate_sources(code, Path(tmp), precision)
        flags = [opt, "-std=c99", "-fPIC", "-shared", *(F32_FLAGS if precision == "float32" else ())]
        digest = hashlib.sha256(src.read_bytes() + " ".join(flags).encode()).hexdigest()[:16]
        errors = []
        for d in _cache_dirs():
            target = d / f"lib{src.stem}_{digest}.so"
            if target.exists():
                return target
            try:
                if d.parent == _backend._private_tmp_dir():
                    _backend._claim_private(d.parent)
                d.mkdir(parents=True, exist_ok=True)
                with tempfile.TemporaryDirectory(dir=d) as work:
                    for f in Path(tmp).iterdir():
                        shutil.copy(f, work)
                    out = Path(work) / target.name
                    subprocess.run([cc, *flags, "-o", str(out), src.name, "-lm"], cwd=work, check=True,
                                   capture_output=True, text=True)
                    os.replace(out, target)
                return target
            except (OSError, subprocess.CalledProcessError) as exc:
                errors.append(f"{d}: {getattr(exc, 'stderr', '') or exc}")
    raise RuntimeError("could not build the generated NMPC C:\n" + "\n".join(errors))


def load_host(code: NMPCCode) -> tuple[ca.Function, ca.Function, ca.Function]:
    """(solver, initial_stage, disturbance_update) from the compiled double library, as CasADi Functions
    (``casadi.external``)."""
    lib = str(build_host(code, "double"))
    solver, initial_stage, disturbance_update = (ca.external(name, lib) for name in (
        code.function_name, "robofish_nmpc_initial_stage", "robofish_nmpc_disturbance_update"))
    return solver, initial_stage, disturbance_update


class _F32Function:
    """A generated float32 function (casadi_real = float, casadi_int = int) called through ctypes; inputs and
    outputs are float64 numpy arrays converted at the boundary, by name like a CasADi Function."""

    def __init__(self, lib: ctypes.CDLL, name: str) -> None:
        self._fn = getattr(lib, name)
        self._fn.restype = ctypes.c_int
        n_in, n_out = getattr(lib, f"{name}_n_in"), getattr(lib, f"{name}_n_out")
        n_in.restype = n_out.restype = ctypes.c_int
        name_in, name_out = getattr(lib, f"{name}_name_in"), getattr(lib, f"{name}_name_out")
        name_in.restype = name_out.restype = ctypes.c_char_p
        name_in.argtypes = name_out.argtypes = [ctypes.c_int]
        sp_in, sp_out = getattr(lib, f"{name}_sparsity_in"), getattr(lib, f"{name}_sparsity_out")
        sp_in.restype = sp_out.restype = ctypes.POINTER(ctypes.c_int)
        sp_in.argtypes = sp_out.argtypes = [ctypes.c_int]
        work = getattr(lib, f"{name}_work")
        sz = [ctypes.c_int() for _ in range(4)]
        work(*[ctypes.byref(v) for v in sz])
        self.names_in = [name_in(i).decode() for i in range(n_in())]
        self.names_out = [name_out(i).decode() for i in range(n_out())]
        self._nnz_in = [self._nnz(sp_in(i)) for i in range(n_in())]
        self._nnz_out = [self._nnz(sp_out(i)) for i in range(n_out())]
        self._arg = (ctypes.c_void_p * sz[0].value)()
        self._res = (ctypes.c_void_p * sz[1].value)()
        self._iw = (ctypes.c_int * max(1, sz[2].value))()
        self._w = (ctypes.c_float * max(1, sz[3].value))()
        self._out = [np.zeros(n, dtype=np.float32) for n in self._nnz_out]

    @staticmethod
    def _nnz(sp) -> int:
        """Nonzeros of a generated sparsity: [nrow, ncol, 1] is dense; else [nrow, ncol, colind (ncol + 1), row]."""
        nrow, ncol = sp[0], sp[1]
        return nrow * ncol if sp[2] == 1 else sp[2 + ncol]

    def __call__(self, *args, **kwargs) -> dict:
        vals = dict(zip(self.names_in, args))
        vals.update(kwargs)
        bufs = []
        for i, (name, n) in enumerate(zip(self.names_in, self._nnz_in)):
            if name in vals:
                a = np.ascontiguousarray(np.broadcast_to(np.asarray(vals[name], dtype=np.float32).ravel(), (n,)))
                bufs.append(a)
                self._arg[i] = a.ctypes.data
            else:
                self._arg[i] = None
        for i, o in enumerate(self._out):
            self._res[i] = o.ctypes.data
        if self._fn(self._arg, self._res, self._iw, self._w, 0):
            raise RuntimeError("generated float32 function returned an error")
        return {name: o.astype(np.float64) for name, o in zip(self.names_out, self._out)}


def load_host_f32(code: NMPCCode) -> tuple[_F32Function, _F32Function, _F32Function]:
    """(solver, initial_stage, disturbance_update) of the compiled float32 library (what an FPU-single MCU runs),
    for the host closed loop; called by name like the CasADi Functions, float64 in and out."""
    lib = ctypes.CDLL(str(build_host(code, "float32")))
    solver, initial_stage, disturbance_update = (_F32Function(lib, name) for name in (
        code.function_name, "robofish_nmpc_initial_stage", "robofish_nmpc_disturbance_update"))
    return solver, initial_stage, disturbance_update
