"""Fixtures shared by the C API tests: a fresh rendering of templates/c next to the CasADi C files."""

from __future__ import annotations

import ctypes
import pathlib
import shutil
import subprocess
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
GEN_C = ROOT / "generated" / "c"
CASADI_FILES = tuple(f"kernels/robofish_{fn}{sfx}.{ext}" for fn in ("controller_step", "controller_step_integral",
                                                                  "reference_governor")
                     for sfx in ("", "_f32") for ext in ("c", "h"))  # the C API's generated functions, both laws
sys.path.insert(0, str(ROOT / "embedded"))

from capi_layout import ERR_MASK, OUTPUT_FIELDS, output_struct  # noqa: E402


def include_flags(gen: pathlib.Path) -> list[str]:
    """-I of a generated/c tree (files include each other by name; embedded/_common.includes)."""
    return [f"-I{gen / d}" for d in ("api", "kernels", "test")]


def have_generated() -> bool:
    return all((GEN_C / f).exists() for f in CASADI_FILES)


def make_ctx():
    """The generator's own C-API context (what `make generate` renders the templates with)."""
    from robofish.derivation.codegen.generate import c_api_context

    return c_api_context()


def render_fresh(out: pathlib.Path) -> pathlib.Path:
    """CasADi files from generated/c/kernels + templates/c rendered now (the committed API files may be stale), in
    the layout of generated/c (api/, kernels/, test/, robofish.mk)."""
    from robofish.derivation.codegen.c_api import render_c_api
    from robofish.derivation.codegen.generate import environment

    (out / "kernels").mkdir(parents=True, exist_ok=True)
    for f in CASADI_FILES:
        shutil.copy(GEN_C / f, out / f)
    render_c_api(environment(), make_ctx(), out)
    return out


class HostCApi:
    """The stable C API (generated/c/api/robofish.c + the CasADi controller_step) built as a host shared library and
    called through ctypes: init / reset / step_full, as an embedded caller would use it."""

    ERR_MASK = ERR_MASK

    def __init__(self, out: pathlib.Path, precision: str = "double", integral: bool = False) -> None:
        f32 = precision == "float32"
        self.dtype = np.float32 if f32 else np.float64
        real = ctypes.c_float if f32 else ctypes.c_double
        out.mkdir(parents=True, exist_ok=True)
        lib_path = out / f"librobofish_api_{precision}{'_integral' if integral else ''}.so"
        sfx = "_f32" if f32 else ""
        kernels = GEN_C / "kernels"
        casadi = [kernels / f"robofish_controller_step{sfx}.c"]
        if integral:  # -DROBOFISH_WITH_INTEGRAL and its two generated functions (robofish.mk's ROBOFISH_INTEGRAL = 1)
            casadi += [kernels / f"robofish_controller_step_integral{sfx}.c",
                       kernels / f"robofish_reference_governor{sfx}.c"]
        defs = [*(["-DROBOFISH_FLOAT32"] if f32 else []), *(["-DROBOFISH_WITH_INTEGRAL"] if integral else [])]
        subprocess.run(["gcc", "-O2", "-std=c99", "-fPIC", "-shared", *defs,
                        *include_flags(GEN_C), "-o", str(lib_path), str(GEN_C / "api" / "robofish.c"),
                        *map(str, casadi), "-lm"],
                       check=True)
        lib = ctypes.CDLL(str(lib_path))
        pre = "robofish_f32_" if f32 else "robofish_"

        Output = output_struct(real)
        ptr = ctypes.c_void_p
        self._init, self._reset, self._step = (getattr(lib, pre + n) for n in ("init", "reset", "step_full"))
        self._init_integral, self._set_governor = lib[pre + "init_integral"], lib[pre + "set_governor"]
        for fn, args in ((self._init, [ptr] * 4), (self._reset, [ptr] * 2), (self._step, [ptr, ptr, ptr, real, ptr]),
                         (self._init_integral, [ptr] * 5), (self._set_governor, [ptr] * 2)):
            fn.argtypes, fn.restype = args, ctypes.c_int
        self._ctrl = ctypes.create_string_buffer(1024)  # robofish_ctrl is plain data, far smaller than this
        self._out = Output()
        self._out_ptr = ctypes.addressof(self._out)
        self._real = real

    def _arr(self, v):
        with np.errstate(over="ignore"):
            a = np.ascontiguousarray(v, dtype=self.dtype)
        return a, a.ctypes.data

    # ---- a persistent controller (init once, step per hold), as a firmware uses it ----
    def init(self, p, k, cfg, ki=None) -> int:
        """robofish_init, or robofish_init_integral when ``ki`` is given."""
        self._keep = [self._arr(v) for v in (p, k, cfg, *([] if ki is None else [ki]))]
        ptrs = [a[1] for a in self._keep]
        if ki is None:
            return self._init(self._ctrl, *ptrs)
        pp, kp, cp, kip = ptrs
        return self._init_integral(self._ctrl, pp, kp, kip, cp)

    def set_governor(self, gov) -> int:
        """robofish_set_governor (None: off)."""
        if gov is None:
            return self._set_governor(self._ctrl, None)
        a, ptr = self._arr(gov)
        self._gov_keep = a
        return self._set_governor(self._ctrl, ptr)

    def step(self, x, ref, dt) -> tuple[int, dict]:
        """robofish_step_full: (status, every output field)."""
        (_, xp), (_, rp) = self._arr(x), self._arr(ref)
        st = self._step(self._ctrl, xp, rp, self._real(dt), self._out_ptr)
        o = self._out
        return st, {n: np.array(getattr(o, n)[:] if k > 1 else getattr(o, n), dtype=np.float64)
                    for n, k in OUTPUT_FIELDS}

    def run(self, x, lam, ref, p, k, cfg) -> tuple[int, str, dict | None]:
        """(status bits, stage "init"/"reset"/"step", outputs or None when rejected) for one controller period of
        length cfg[dt] from lambda = lam."""
        keep = [self._arr(v) for v in (x, lam, ref, p, k, cfg)]
        (_, xp), (_, lp), (_, rp), (_, pp), (_, kp), (ca, cp) = keep
        with np.errstate(over="ignore", invalid="ignore"):
            st = self._init(self._ctrl, pp, kp, cp)
            if st:
                return st, "init", None
            st = self._reset(self._ctrl, lp)
            if st:
                return st, "reset", None
            st = self._step(self._ctrl, xp, rp, self._real(ca[0]), self._out_ptr)
        o = self._out
        if st & self.ERR_MASK:
            return st, "step", None
        outs = {n: np.array(getattr(o, n)[:], dtype=np.float64) for n in ("tail", "u", "v", "lam_next")}
        return st, "step", outs
