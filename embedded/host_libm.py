"""Host builds of the stable C API (robofish.c + the double CasADi files, with -DROBOFISH_WITH_INTEGRAL: both laws
and the governor) for the PIL references. Build-time only.

``HostCApi(libm="glibc")``: the API compiled with the host's gcc -O2 and linked against glibc's libm.
``HostCApi(libm="newlib")``: the same, but its sin/cos/atan/atan2 (every libm function the controller calls
besides the correctly rounded sqrt and the exact fabs/fmin/fmax, which glibc and newlib also agree on for signed
zeros) come from newlib 3.3.0's fdlibm sources, compiled for the
host from Debian's ``newlib-source`` (/usr/src/newlib/newlib-*.tar.xz, the source package of the Arm targets'
libnewlib-arm-none-eabi). The renaming is done on the objects (objcopy --redefine-sym), so glibc's own math
stays untouched. Why: newlib's fdlibm and glibc differ by an ulp in a few per cent of calls (measured: 3-16 % of
sin/cos/atan/atan2 calls on random arguments), so a double PIL run can be bit-identical only to a host loop with the
target's libm; picolibc 1.8 (the RISC-V target) gave the same bits as newlib on the same measurement.

Both expose ``init(p, k, cfg, ki, gov)`` / ``step(x, ref, dt)`` like ``robofish.runtime.pil.PILLink`` (instructions
and stack 0), so ``CApiController`` drives them.
"""

from __future__ import annotations

import ctypes
import hashlib
import pathlib
import shutil
import tarfile

import numpy as np

from _common import API, DEFAULT_GEN, INTEGRAL_DEFS, ROOT, VARIANTS, includes, run
from capi_layout import OUTPUT_FIELDS, output_struct
from robofish.runtime.pil import StepReply, expected_dims, reply_from_values

NEWLIB_SRC_DIR = pathlib.Path("/usr/src/newlib")
# fdlibm files providing sin, cos, atan, atan2 and their kernels (newlib/libm/{math,common}).
FDLIBM_FILES = (
    "math/s_sin.c", "math/s_cos.c", "math/k_sin.c", "math/k_cos.c", "math/e_rem_pio2.c", "math/k_rem_pio2.c",
    "math/s_atan.c", "math/e_atan2.c", "math/w_atan2.c", "common/s_scalbn.c", "math/s_floor.c", "math/s_fabs.c",
    "common/fdlibm.h",
)
# Defined by those objects (the controller calls the first four): renamed to rfnl_* in every object, so the
# library's own calls bind to them.
RENAMED = ("sin", "cos", "atan", "atan2", "scalbn", "floor", "fabs", "__ieee754_atan2", "__ieee754_rem_pio2",
           "__kernel_cos", "__kernel_rem_pio2", "__kernel_sin")


def newlib_tarball() -> pathlib.Path:
    found = sorted(NEWLIB_SRC_DIR.glob("newlib-*.tar.*"))
    if not found:
        raise FileNotFoundError(f"no newlib source in {NEWLIB_SRC_DIR}: apt-get install newlib-source "
                                "(listed in .ci/apt-packages.txt)")
    return found[-1]


def _extract_fdlibm(out: pathlib.Path) -> pathlib.Path:
    """The fdlibm files of the newlib tarball into out/fdlibm (flat, plus a machine/ieeefp.h shim)."""
    dst = out / "fdlibm"
    if (dst / "fdlibm.h").exists():
        return dst
    dst.mkdir(parents=True, exist_ok=True)
    want = {f"newlib/libm/{f}": pathlib.Path(f).name for f in FDLIBM_FILES}
    with tarfile.open(newlib_tarball()) as tf:
        for m in tf.getmembers():
            rel = m.name.split("/", 1)[-1]
            if rel in want:
                member = tf.extractfile(m)
                if member is None:
                    raise RuntimeError(f"{m.name} in {newlib_tarball()} is not a regular file")
                (dst / want[rel]).write_bytes(member.read())
    missing = [f for f in want.values() if not (dst / f).exists()]
    if missing:
        raise FileNotFoundError(f"{newlib_tarball()}: missing {missing}")
    (dst / "machine").mkdir(exist_ok=True)
    (dst / "machine" / "ieeefp.h").write_text("#define __IEEE_LITTLE_ENDIAN 1\n")  # x86-64
    return dst


def build(libm: str, gen: pathlib.Path = DEFAULT_GEN, out: pathlib.Path | None = None) -> pathlib.Path:
    """Shared library of the double C API with the given libm ("glibc" or "newlib"); cached by source hash."""
    if libm not in ("glibc", "newlib"):
        raise ValueError(f"libm must be 'glibc' or 'newlib', got {libm!r}")
    gen = pathlib.Path(gen).resolve()
    out = pathlib.Path(out or ROOT / "build" / "embedded" / "host_capi").resolve()
    v = next(v for v in VARIANTS if v.name == "double")
    srcs = [gen / API / "robofish.c", gen / v.casadi, *(gen / c for c in v.integral_casadi)]
    h = hashlib.sha256(libm.encode())
    headers = [gen / API / "robofish.h", gen / API / "robofish_config.h", *(c.with_suffix(".h") for c in srcs[1:])]
    for s in [*srcs, *headers]:
        h.update(s.read_bytes())
    if libm == "newlib":
        h.update(newlib_tarball().name.encode())
    lib = out / f"librobofish_capi_{libm}_{h.hexdigest()[:16]}.so"
    if lib.exists():
        return lib
    cc = shutil.which("gcc") or shutil.which("cc")
    if cc is None:
        raise SystemExit("no C compiler found (gcc or cc): apt-get install gcc")
    work = out / f"{libm}_objs"
    work.mkdir(parents=True, exist_ok=True)
    objs = []
    for s in srcs:
        o = work / f"{s.stem}.o"
        run([cc, "-O2", "-std=c99", "-fPIC", "-fno-builtin", *INTEGRAL_DEFS, *includes(gen), "-c", s, "-o", o])
        objs.append(o)
    if libm == "newlib":
        src = _extract_fdlibm(out)
        for f in FDLIBM_FILES:
            if f.endswith(".c"):
                o = work / f"nl_{pathlib.Path(f).stem}.o"
                run(
                    [
                        cc,
                        "-O2",
                        "-std=gnu99",
                        "-fPIC",
                        "-fno-builtin",
                        f"-I{src}",
                        "-w",
                        "-c",
                        src / pathlib.Path(f).name,
                        "-o",
                        o,
                    ]
                )
                objs.append(o)
        redefine = [a for s in RENAMED for a in ("--redefine-sym", f"{s}=rfnl_{s}")]
        for o in objs:
            run(["objcopy", *redefine, o])
    tmp = lib.with_suffix(".tmp")
    run([cc, "-shared", "-o", tmp, *objs, "-lm"])
    tmp.replace(lib)
    return lib


_Output = output_struct(ctypes.c_double)


class HostCApi:
    """The double C API on the host (robofish_init[_integral] / set_governor / step_full through ctypes)."""

    precision = "double"

    def __init__(self, libm: str = "glibc", gen: pathlib.Path = DEFAULT_GEN, out: pathlib.Path | None = None) -> None:
        self.dims = dict(zip(("x", "lam", "ref", "p", "k", "cfg", "tail", "u", "xi", "ki", "gov"), expected_dims()))
        d = self.dims
        # _Output mirrors robofish_output (capi_layout.OUTPUT_FIELDS); the struct buffer below holds any robofish_ctrl
        # up to 120 doubles (p, k, cfg, lambda, xi, ki, gov + three ints)
        if any(d[a] != n for a, n in (("tail", 2), ("u", 2), ("lam", 4), ("xi", 2))) or len(OUTPUT_FIELDS) != 7 or \
                d["p"] + d["k"] + d["cfg"] + d["lam"] + d["xi"] + d["ki"] + d["gov"] + 2 > 120:
            raise RuntimeError("HostCApi's ctypes layout needs updating for the generated dimensions")
        self.libm = libm
        self.lib = ctypes.CDLL(str(build(libm, gen, out)))
        dp, vp = ctypes.POINTER(ctypes.c_double), ctypes.c_void_p
        self.lib.robofish_init.argtypes = [vp, dp, dp, dp]
        self.lib.robofish_init_integral.argtypes = [vp, dp, dp, dp, dp]
        self.lib.robofish_set_governor.argtypes = [vp, dp]
        self.lib.robofish_step_full.argtypes = [vp, dp, dp, ctypes.c_double, ctypes.POINTER(_Output)]
        self._ctrl = ctypes.create_string_buffer(1024)  # robofish_ctrl: 55 doubles + three ints
        self._out = _Output()

    @staticmethod
    def _ptr(a: np.ndarray):
        return np.ascontiguousarray(a, dtype=np.float64).ctypes.data_as(ctypes.POINTER(ctypes.c_double))

    def init(self, p, k, cfg, ki=None, gov=None) -> int:
        """robofish_init (ki None) or robofish_init_integral, then robofish_set_governor(gov or NULL), as the PIL
        'I'."""
        p, k, cfg = (np.ascontiguousarray(a, dtype=np.float64) for a in (p, k, cfg))
        if ki is None:
            st = self.lib.robofish_init(self._ctrl, self._ptr(p), self._ptr(k), self._ptr(cfg))
        else:
            st = self.lib.robofish_init_integral(self._ctrl, self._ptr(p), self._ptr(k), self._ptr(ki), self._ptr(cfg))
        if st:
            return st
        return self.lib.robofish_set_governor(self._ctrl, None if gov is None else self._ptr(gov))

    def step(self, x, ref, dt) -> StepReply:
        x, ref = (np.ascontiguousarray(a, dtype=np.float64) for a in (x, ref))
        st = self.lib.robofish_step_full(self._ctrl, self._ptr(x), self._ptr(ref), float(dt), ctypes.byref(self._out))
        o = self._out
        vals = np.array([v for n, k in OUTPUT_FIELDS for v in (getattr(o, n)[:] if k > 1 else [getattr(o, n)])])
        return reply_from_values(st, 0, 0, vals, self.dims)
