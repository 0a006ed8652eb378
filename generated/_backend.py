# GENERATED FILE -- DO NOT EDIT BY HAND. Regenerate with `make generate`.
# Rendered from templates/python/backend.py.jinja by derivation/codegen/generate.py (CasADi 3.8.2, SymPy 1.14.0).

"""Python callables for the generated functions: compiled C through ctypes, CasADi VM as fallback.

``load(name)`` returns a ``GeneratedFunction``. Calling it validates every argument and returns a result
object with the named outputs (copies). The validated call follows the C API's rules exactly (the same
tables, evaluated in the call's precision; docs/contracts.md):

- shape; finiteness of every input after the cast to the call's precision (float32: a finite float64 value
  that overflows float32 is rejected, naming the argument);
- the accepted domain, per input port (``_spec.FUNCTIONS[name]["checks"]``): ``p`` the parameter rules,
  ``k`` the gain rules, ``cfg`` the configuration rules, ``k`` with ``cfg`` the max(zeta) dt rule;
- numeric failure: finite inputs whose outputs are not all finite (C API: ERR_NUMERIC) raise, naming the
  output; a validated call never returns NaN or inf.

Every failure is a ValueError naming the function and the cause. Thread safety: the validated call is
re-entrant (per-thread buffers). ``.fast(*arrays)`` skips every check and returns the internal output
buffers (valid until the next call on that instance; not re-entrant: use ``.clone()`` per thread, or
``.for_thread()`` for the calling thread's own clone).

Batches: any argument may carry a leading batch dimension N ((N, n) for a vector port); arguments without it
are shared by every row (broadcast). The validated call then checks every row (the element and domain rules
once per distinct row of each checked port) and returns the same result fields with a leading N; the
unchecked ``.batch(*arrays, threads=1, lanes=True)`` returns fresh output arrays of shape (N, ...). Both loop in
C (``sim/robofish_batch.c``), optionally over ``threads`` POSIX threads; in double, functions with a lane kernel
(``sim/robofish_batch_lanes.c``, on CPUs with AVX2) run four rows per call (``lanes=False``: one by one). In
double the rows are bit-identical to single calls either way.

The C library is compiled on first use from generated/c/kernels and generated/c/sim (``cc`` with ``CFLAGS``, plus
``CFLAGS_FAST`` where the compiler accepts them; $CC if set) into a cache keyed by the sources' SHA-256 and the
flags, the first of these folders that works:

1. ``$ROBOFISH_CACHE`` if set and not empty;
2. the user cache folder, as ``platformdirs.user_cache_dir("robofish")`` places it: ``$XDG_CACHE_HOME/robofish``
   (only an absolute ``$XDG_CACHE_HOME``: the XDG spec ignores relative and empty values), else
   ``~/.cache/robofish``; ``~/Library/Caches/robofish`` on macOS; ``%LOCALAPPDATA%\\robofish\\Cache`` on Windows;
3. a private folder of this user in the temporary directory (``robofish-cache-UID``, mode 0700).

Never site-packages, the package folder or the current directory (``pip uninstall`` leaves nothing behind but
the cache). A cached library that does not load (corrupted, truncated, foreign) is deleted and rebuilt. If no
library can be built or loaded, ``backend="auto"`` falls back to the CasADi VM (same results, about 3x slower)
with one ``BackendWarning`` per process, in one line; the attempts are logged (logger ``robofish``, DEBUG) and
not repeated for the other functions. ROBOFISH_BACKEND=vm forces the CasADi VM (deserialised from
generated/casadi/*.casadi). ``cache_dir()`` is the folder in use.
"""

from __future__ import annotations

import ctypes
import functools
import hashlib
import logging
import os
import shutil
import subprocess
import sys
import tempfile
import threading
import warnings
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any, Generic, TypeVar, cast

import numpy as np

from ._spec import C_INCLUDE_DIRS, C_SOURCES, C_SOURCES_F32, FUNCTIONS, SOURCE_SHA256, SOURCE_SHA256_F32, FunctionSpec
from .parameters import check_hold, validate_cfg, validate_gains, validate_governor, validate_integral_gains
from .parameters import validate_params
from .results import FLAG_OUTPUTS, RESULT_TYPES, Result

R = TypeVar("R", bound=Result)  # the result dataclass of one generated function (results.py)
CReal = type[ctypes.c_double] | type[ctypes.c_float]  # the C real of a precision
FastArg = np.ndarray | float  # an argument of .fast: an array of the port's size, or a float for a scalar port

_HERE = Path(__file__).resolve().parent
_LIBS: dict[str, ctypes.CDLL] = {}
_LIB_LOCK = threading.Lock()
_WARNED: set[str] = set()
_FAILED: dict[str, BackendError] = {}  # precision -> why no library could be built (not retried)
_LOG = logging.getLogger("robofish")

# Accepted-domain checks by name (the check names of _spec.FUNCTIONS[...]["checks"]); each gets the input
# arrays in the call's precision and that dtype, and raises ValueError. params/gains/cfg/hold are the C API's
# rules; integral_gains and governor belong to functions the C API does not wrap (Python rules only).
_CHECKS: dict[str, Callable[..., Any]] = {
    "params": lambda p, dtype: validate_params(p, dtype=dtype),
    "gains": lambda k, dtype: validate_gains(k, warn=False, dtype=dtype),
    "cfg": lambda cfg, dtype: validate_cfg(cfg, dtype=dtype),
    "hold": lambda k, cfg, dtype: check_hold(k, cfg[0], dtype=dtype),
    "integral_gains": lambda ki, dtype: validate_integral_gains(ki, dtype=dtype),
    "governor": lambda gov, dtype: validate_governor(gov, dtype=dtype),
}


class BackendError(RuntimeError):
    """The compiled backend could not be built or loaded."""


class BackendWarning(RuntimeWarning):
    """The compiled backend is unavailable; the CasADi VM is used instead (same results, slower)."""


def user_cache_dir() -> Path:
    """The user cache folder of robofish, following platformdirs' ``user_cache_dir("robofish")`` (see the module
    docstring; a relative or empty $XDG_CACHE_HOME is ignored, as the XDG spec says)."""
    if sys.platform == "win32":
        return Path(os.environ.get("LOCALAPPDATA") or Path.home() / "AppData" / "Local") / "robofish" / "Cache"
    if sys.platform == "darwin":
        return Path.home() / "Library" / "Caches" / "robofish"
    xdg = os.environ.get("XDG_CACHE_HOME", "")
    return (Path(xdg) if xdg.strip() and os.path.isabs(xdg) else Path.home() / ".cache") / "robofish"


def _private_tmp_dir() -> Path:
    """``<tmp>/robofish-cache-UID`` (not created here)."""
    return Path(tempfile.gettempdir()) / f"robofish-cache-{os.getuid() if hasattr(os, 'getuid') else 0}"


def _claim_private(d: Path) -> None:
    """Create ``d`` with mode 0700; OSError if it is a symlink or another user's (a shared /tmp)."""
    d.mkdir(mode=0o700, exist_ok=True)
    if d.is_symlink() or (hasattr(os, "getuid") and os.lstat(d).st_uid != os.getuid()):
        raise OSError(f"{d} is a symlink or belongs to another user")


def _cache_dirs() -> list[Path]:
    """Candidate cache folders, in the order of the module docstring."""
    dirs = []
    if os.environ.get("ROBOFISH_CACHE", "").strip():
        dirs.append(Path(os.environ["ROBOFISH_CACHE"]).absolute())
    dirs.append(user_cache_dir())
    dirs.append(_private_tmp_dir())
    return dirs


_CACHE_IN_USE: dict[str, Path] = {}


def cache_dir(precision: str = "double") -> Path | None:
    """The folder the compiled library of ``precision`` was loaded from (None: not loaded, or the VM)."""
    return _CACHE_IN_USE.get(precision)


# The library's compiler flags. CFLAGS_FAST changes no computed value: -fno-semantic-interposition lets the
# compiler inline the library's own small functions (CasADi's casadi_sq, casadi_fabs, ...), which -fPIC otherwise
# calls through the PLT (measured: 4 % of a resolved beat, 7-10 % of a batch of backstepping_law); compilers
# that refuse it get CFLAGS alone.
CFLAGS = ("-O2", "-std=c99", "-fPIC", "-shared", "-pthread")
CFLAGS_FAST = ("-fno-semantic-interposition",)


def _library_name(tag: str, digest: str) -> str:
    """Cache file name of the library: the sources' digest and the flags (a change of either is a new file)."""
    key = hashlib.sha256(" ".join((digest, *CFLAGS, *CFLAGS_FAST)).encode()).hexdigest()
    return f"librobofish_{tag}_{key[:16]}.so"


def _compile_jobs() -> int:
    """Compiler processes run at once for the library: the CPUs this process may use, at most 8."""
    try:
        n = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):  # not on Linux
        n = os.cpu_count() or 1
    return max(1, min(n, 8))


def _build(sources: tuple[str, ...], target: Path) -> None:
    """Compile ``sources`` (one object each, ``_compile_jobs()`` compilers at once, the largest first) and link
    them into the shared library ``target``; with ``CFLAGS`` alone if the compiler refuses ``CFLAGS_FAST``."""
    cc = os.environ.get("CC") or shutil.which("cc") or shutil.which("gcc")
    if not cc:
        raise BackendError("no C compiler found (set CC, or ROBOFISH_BACKEND=vm)")
    target.parent.mkdir(parents=True, exist_ok=True)
    paths = [_HERE / "c" / s for s in sources]
    include = [f"-I{_HERE / 'c' / d}" for d in C_INCLUDE_DIRS]
    with tempfile.TemporaryDirectory(dir=target.parent) as tmp:
        out = Path(tmp) / target.name
        objects = [Path(tmp) / f"{k}_{p.stem}.o" for k, p in enumerate(paths)]
        largest_first = sorted(range(len(paths)), key=lambda k: -paths[k].stat().st_size)

        def run(cmd: list[str]) -> None:
            subprocess.run(cmd, check=True, capture_output=True, text=True)

        def build(flags: tuple[str, ...]) -> None:
            cmds = [[cc, *flags, *include, "-c", str(paths[k]), "-o", str(objects[k])] for k in largest_first]
            try:
                with ThreadPoolExecutor(_compile_jobs()) as pool:
                    list(pool.map(run, cmds))
            except RuntimeError:  # no new threads (interpreter shutdown, e.g. an atexit handler): one at a time
                for cmd in cmds:
                    run(cmd)
            run([cc, *flags, "-o", str(out), *map(str, objects), "-lm"])

        try:
            build((*CFLAGS, *CFLAGS_FAST))
        except subprocess.CalledProcessError:
            build(CFLAGS)
        os.replace(out, target)


def _open(path: Path, symbol: str) -> ctypes.CDLL:
    """Load ``path``; OSError if it is not a loadable library holding ``symbol`` (corrupted or foreign)."""
    lib = ctypes.CDLL(str(path))
    if not hasattr(lib, symbol):
        raise OSError(f"{path.name} does not define {symbol}")
    return lib


def _open_fresh(path: Path, symbol: str) -> ctypes.CDLL:
    """Load ``path`` through a uniquely named copy: after a foreign file was loaded under ``path``, the dynamic
    loader would hand that object back for the same name."""
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=".so", dir=path.parent)
    os.close(fd)
    try:
        shutil.copyfile(path, tmp)
        return _open(Path(tmp), symbol)
    finally:
        os.unlink(tmp)


def _load(sources: tuple[str, ...], digest: str, tag: str) -> tuple[ctypes.CDLL, Path]:
    """The cached library for these sources and its folder; a cached file that does not load or lacks the first
    source's function (corrupted, truncated, foreign) is deleted and rebuilt. BackendError if no folder works."""
    symbol = Path(sources[0]).stem  # CasADi names each file's function after the file
    errors = []
    for d in _cache_dirs():
        target = d / _library_name(tag, digest)
        try:
            if d == _private_tmp_dir():
                _claim_private(d)
            if target.exists():
                try:
                    return _open(target, symbol), d
                except OSError as exc:
                    errors.append(f"{target}: unusable cached library ({exc})")
                    target.unlink()
                    _build(sources, target)
                    return _open_fresh(target, symbol), d
            _LOG.info("compiling the generated C library (%s, first use; takes a few seconds) into %s", tag, d)
            _build(sources, target)
            return _open(target, symbol), d
        except (OSError, subprocess.CalledProcessError, BackendError) as exc:
            errors.append(f"{d}: {(getattr(exc, 'stderr', '') or str(exc)).strip()}")
            _LOG.debug("C library cache %s not usable: %s", d, errors[-1])
    raise BackendError(
        "could not build or load the generated C library: " + "; ".join(e.replace("\n", " ") for e in errors)
    )


def library(precision: str = "double") -> ctypes.CDLL:
    """The compiled library of all generated functions in ``precision`` ("double" or "float32"). A failure is
    remembered: later calls raise the same BackendError without compiling again."""
    with _LIB_LOCK:
        if precision not in _LIBS:
            if precision in _FAILED:
                raise _FAILED[precision]
            sources: tuple[str, ...]
            if precision == "double":
                sources, digest, tag = C_SOURCES, SOURCE_SHA256, "d"
            elif precision == "float32":
                sources, digest, tag = C_SOURCES_F32, SOURCE_SHA256_F32, "f32"
            else:
                raise ValueError(f"precision must be 'double' or 'float32', got {precision!r}")
            try:
                _LIBS[precision], _CACHE_IN_USE[precision] = _load(sources, digest, tag)
            except BackendError as exc:
                _FAILED[precision] = exc
                raise
            _LOG.debug("C library (%s) loaded from %s", precision, _CACHE_IN_USE[precision])
        return _LIBS[precision]


@functools.cache
def _lane_width(lib: ctypes.CDLL) -> int:
    """4 if ``lib`` has the lane kernels and this CPU runs them (AVX2), else 0."""
    fn = getattr(lib, "robofish_batch_lanes_width", None)
    if fn is None:
        return 0
    fn.argtypes, fn.restype = [], ctypes.c_int
    return int(fn())


def _lane_kernel(lib: ctypes.CDLL, c_name: str) -> int | None:
    """The address of ``<c_name>_x4`` (four rows per call) if this CPU runs it, else None."""
    fn = getattr(lib, c_name + "_x4", None) if _lane_width(lib) == 4 else None
    return None if fn is None else ctypes.cast(fn, ctypes.c_void_p).value


class _Workspace:
    """Buffers of one C caller: inputs and outputs (views into one flat array each, so that one finiteness
    check covers all), the CasADi work arrays and the pointer tables (raw addresses)."""

    __slots__ = ("flat_in", "ins", "flat_out", "out_views", "ptrs", "_keep", "passed")

    def __init__(self, spec: FunctionSpec, dtype: type, ctype: CReal) -> None:
        sizes_in = [p[1] * p[2] for p in spec["inputs"]]
        sizes_out = [p[1] * p[2] for p in spec["outputs"]]
        self.flat_in: np.ndarray = np.zeros(sum(sizes_in), dtype=dtype)
        self.flat_out: np.ndarray = np.zeros(sum(sizes_out), dtype=dtype)
        oi, oo = np.cumsum([0, *sizes_in]), np.cumsum([0, *sizes_out])
        self.ins = [self.flat_in[a:b] for a, b in zip(oi[:-1], oi[1:])]
        outs = [self.flat_out[a:b] for a, b in zip(oo[:-1], oo[1:])]
        self.out_views = tuple(
            o if p[2] == 1 else o.reshape(p[1], p[2], order="F") for o, p in zip(outs, spec["outputs"])
        )
        sz_arg, sz_res = spec["sz_arg"], spec["sz_res"]
        arg = (ctypes.c_void_p * sz_arg)(*[b.ctypes.data for b in self.ins], *([None] * (sz_arg - len(self.ins))))
        res = (ctypes.c_void_p * sz_res)(*[b.ctypes.data for b in outs], *([None] * (sz_res - len(outs))))
        iw = (ctypes.c_int * max(1, spec["sz_iw"]))()
        w = (ctype * max(1, spec["sz_w"]))()
        self._keep = (arg, res, iw, w)
        self.passed: dict[str, bytes] = {}  # domain check -> the input bytes it last accepted (checks are pure)
        # raw addresses as Python ints: the cheapest way through ctypes' c_void_p conversion
        self.ptrs = tuple(ctypes.addressof(b) for b in self._keep)


class GeneratedFunction(Generic[R]):
    """One generated function; see the module docstring. ``R``: its result dataclass (``result_type``)."""

    def __init__(self, name: str, backend: str = "auto", precision: str = "double") -> None:
        if name not in FUNCTIONS:
            raise KeyError(f"no generated function {name!r}; available: {sorted(FUNCTIONS)}")
        self.name = name
        self.spec = FUNCTIONS[name]
        self.precision = precision
        self.__doc__ = self._docstring()
        self._inputs = self.spec["inputs"]
        self._outputs = self.spec["outputs"]
        self.input_names = tuple(p[0] for p in self._inputs)
        self.output_names = tuple(p[0] for p in self._outputs)
        self._sizes_in = [p[1] * p[2] for p in self._inputs]
        self._sizes_out = [p[1] * p[2] for p in self._outputs]
        self._at_out = [sum(self._sizes_out[:j]) for j in range(len(self._sizes_out))]  # offsets in a batch's row
        self._size_out = sum(self._sizes_out)
        self._single_shapes = tuple((p[1],) if p[2] == 1 else None for p in self._inputs)  # matrix ports: parsed
        # per output: 0 float array, 1 float, 2 flag (bool), 3 flag vector (bool array)
        self._out_kinds = tuple(
            (3 if p[0] in FLAG_OUTPUTS else 0) if p[1] * p[2] > 1 else (2 if p[0] in FLAG_OUTPUTS else 1)
            for p in self._outputs
        )
        ends = np.cumsum([0, *[p[1] * p[2] for p in self._outputs]]).tolist()
        self._out_slices = tuple(zip(ends[:-1], ends[1:]))
        self._checks = self.spec["checks"]
        # RESULT_TYPES maps each name to its own dataclass; the typed module attributes (__init__.py) name it
        self.result_type = cast("type[R]", RESULT_TYPES[name])
        self._tls = threading.local()
        chosen = os.environ.get("ROBOFISH_BACKEND", backend)
        if chosen not in ("auto", "c", "vm"):
            raise ValueError(f"backend must be 'auto', 'c' or 'vm', got {chosen!r}")
        if precision == "float32" and chosen == "vm":
            raise ValueError("the float32 variant exists only as compiled C")
        self.backend = "vm"
        if chosen in ("auto", "c"):
            try:
                self._setup_c()
                self.backend = "c"
            except BackendError as exc:
                if chosen == "c" or precision == "float32":
                    raise
                with _LIB_LOCK:
                    first = precision not in _WARNED
                    _WARNED.add(precision)
                if first:
                    reason = str(exc).split(": ", 1)[-1][:300]
                    warnings.warn(
                        f"compiled C backend unavailable, using the CasADi VM (same results, about 3x slower; "
                        f"set CC or ROBOFISH_CACHE to fix, ROBOFISH_BACKEND=vm to silence): {reason}",
                        BackendWarning,
                        stacklevel=3,
                    )
        if self.backend == "vm":
            self._setup_vm()

    def _docstring(self) -> str:
        lines = [self.spec["doc"], "", "Inputs:"]
        lines += [f"  {p[0]} ({p[1] * p[2]}): {p[3]}" for p in self.spec["inputs"]]
        lines += ["Outputs:"] + [f"  {p[0]} ({p[1]}x{p[2]}): {p[3]}" for p in self.spec["outputs"]]
        if self.spec["checks"]:
            lines += [
                "Checks (as the C API): " + ", ".join(c for c, _ in self.spec["checks"]) + "; non-finite outputs raise"
            ]
        return "\n".join(lines)

    # ---- backends --------------------------------------------------------------------------------
    def _setup_c(self) -> None:
        lib = library(self.precision)
        dtype: type
        ctype: CReal
        dtype, ctype = (np.float64, ctypes.c_double) if self.precision == "double" else (np.float32, ctypes.c_float)
        c_name = self.spec["c_name"] + ("" if self.precision == "double" else "_f32")
        try:
            fn = getattr(lib, c_name)
        except AttributeError as exc:
            raise BackendError(f"{c_name} missing from the compiled library") from exc
        fn.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_int]
        fn.restype = ctypes.c_int
        self._dtype, self._ctype, self._cfn = dtype, ctype, fn
        self._fn_addr = ctypes.cast(fn, ctypes.c_void_p).value
        bname = "robofish_batch" + ("" if self.precision == "double" else "_f32")
        bfn = getattr(lib, bname, None)  # None: a library built without the batch loop (rows run one by one)
        if bfn is not None:
            cp, lp = ctypes.c_void_p, ctypes.c_long
            bfn.argtypes = [
                cp, cp, lp, ctypes.c_int, cp, cp, ctypes.c_int, cp, cp, ctypes.c_int, ctypes.c_int, cp, lp, cp, lp,
                ctypes.c_int,
            ]
            bfn.restype = ctypes.c_int
        self._batch_fn = bfn
        self._batch_fn4 = _lane_kernel(lib, c_name) if bfn is not None and self.precision == "double" else None
        self._in_base_t = ctypes.c_void_p * len(self._inputs)
        self._in_stride_t = ctypes.c_long * len(self._inputs)
        self._out_base_t = ctypes.c_void_p * len(self._outputs)
        self._out_stride = (ctypes.c_long * len(self._outputs))(*self._sizes_out)
        ws = _Workspace(self.spec, dtype, ctype)  # the .fast path's own buffers
        self._in, self._ptrs, self._out_views = ws.ins, ws.ptrs, ws.out_views
        self._fast_ws = ws
        self.fast = self._fast_c  # type: ignore[method-assign]  # .fast is bound once per instance, by backend

    def _setup_vm(self) -> None:
        import casadi

        text = (_HERE / "casadi" / f"{self.name}.casadi").read_text()
        self._vm = casadi.Function.deserialize(text)
        self._dtype = np.float64
        self.fast = self._fast_vm  # type: ignore[method-assign]  # .fast is bound once per instance, by backend

    def _fast_c(self, *args: FastArg) -> tuple[np.ndarray, ...]:
        for buf, a in zip(self._in, args):
            buf[:] = a
        self._run_c(self._ptrs)
        return self._out_views

    def _run_c(self, ptrs: tuple[int, ...]) -> None:
        """Call the generated C with the pointer table (arg, res, iw, w)."""
        a, r, iw, w = ptrs
        if self._cfn(a, r, iw, w, 0):
            raise RuntimeError(f"{self.name}: generated C returned an error")

    def _workspace(self) -> _Workspace:
        """The calling thread's buffers for the validated call (created on its first call)."""
        ws = getattr(self._tls, "ws", None)
        if ws is None:
            ws = self._tls.ws = _Workspace(self.spec, self._dtype, self._ctype)
        return ws

    def _fast_vm(self, *args: FastArg) -> tuple[np.ndarray, ...]:
        res = self._vm.call(
            [np.asarray(a, dtype=np.float64).reshape(-1, 1, order="F") if np.ndim(a) else float(a) for a in args]
        )
        out = []
        for r, p in zip(res, self._outputs):
            arr = np.asarray(r.full() if hasattr(r, "full") else r, dtype=np.float64)
            out.append(arr.reshape(p[1], p[2], order="F")[:, 0] if p[2] == 1 else arr.reshape(p[1], p[2], order="F"))
        return tuple(out)

    def fast(self, *args: FastArg) -> tuple[np.ndarray, ...]:  # replaced per backend in __init__
        raise NotImplementedError

    # ---- batches -------------------------------------------------------------------------------
    def _batch_rows(self, arrays: list[np.ndarray]) -> tuple[int, list[np.ndarray], list[bool]]:
        """N, the arguments as (N or 1, size) column-major rows in the call's dtype, and which ones are batched."""
        rows_out, batched, n = [], [], None
        for (name, rows, cols, doc, _e), size, a in zip(self._inputs, self._sizes_in, arrays):
            a = np.asarray(a)
            single_nd = 1 if cols == 1 else 2
            if a.ndim == single_nd + 1 or (a.ndim == 1 and size == 1 and a.size > 1):
                m = a.shape[0]
                want = (size,) if cols == 1 else (rows, cols)
                if a.shape[1:] != want and not (size == 1 and a.ndim == 1):
                    raise ValueError(
                        f"{self.name}: argument '{name}' must have shape {want} or (N, {', '.join(map(str, want))}): "
                        f"{doc}; got shape {a.shape}"
                    )
                flat = a.reshape(m, size) if cols == 1 else np.swapaxes(a.reshape(m, rows, cols), 1, 2).reshape(m, size)
                if n is not None and m != n:
                    raise ValueError(f"{self.name}: argument '{name}' has {m} rows, another batched argument {n}")
                n = m
                batched.append(True)
            else:
                if a.size != size:
                    raise ValueError(
                        f"{self.name}: argument '{name}' must have shape ({size},) or (N, {size}): {doc}; got {a.shape}"
                    )
                flat = a.reshape(1, size, order="F")
                batched.append(False)
            with np.errstate(over="ignore", invalid="ignore"):
                rows_out.append(np.ascontiguousarray(flat, dtype=self._dtype))
        return (1 if n is None else n), rows_out, batched

    def _run_batch(
        self, n: int, rows: list[np.ndarray], batched: list[bool], threads: int, lanes: bool = True
    ) -> list[np.ndarray]:
        """Outputs (N, size) each, filled by the C batch loop (four rows per call with the lane kernel). The outputs
        are consecutive C-contiguous parts of one fresh block (one allocation, one address: the per-call cost of
        a batch is dominated by ctypes address look-ups otherwise)."""
        block = np.empty(n * self._size_out, dtype=self._dtype)
        outs = [block[n * at : n * (at + size)].reshape(n, size) for at, size in zip(self._at_out, self._sizes_out)]
        if n == 0:
            return outs
        if self._batch_fn is None:
            for i in range(n):
                for buf, r, b in zip(self._in, rows, batched):
                    buf[:] = r[i if b else 0]
                self._run_c(self._ptrs)
                for o, v in zip(outs, self._out_views):
                    o[i] = np.asarray(v).reshape(-1, order="F")
            return outs
        base, step = block.ctypes.data, block.itemsize * n
        out_base = [base + step * at for at in self._at_out]
        in_base = self._in_base_t(*[r.ctypes.data for r in rows])
        in_stride = self._in_stride_t(*[r.shape[1] if b else 0 for r, b in zip(rows, batched)])
        threads = max(1, min(int(threads), 64, n))
        sz_iw, sz_w = max(1, self.spec["sz_iw"]), max(1, self.spec["sz_w"])
        iw = (ctypes.c_int * (threads * sz_iw))()
        w = (self._ctype * (threads * sz_w))()
        st = self._batch_fn(self._fn_addr, self._batch_fn4 if lanes else None, n, len(rows), in_base, in_stride,
                            len(outs), self._out_base_t(*out_base), self._out_stride, self.spec["sz_arg"],
                            self.spec["sz_res"], iw, sz_iw, w, sz_w, threads)
        if st:
            raise RuntimeError(f"{self.name}: generated C returned an error in the batch")
        return outs

    def _shape_outputs(self, outs: list[np.ndarray]) -> list[np.ndarray]:
        shaped = []
        for p, o in zip(self._outputs, outs):
            if p[1] * p[2] == 1:
                shaped.append(o[:, 0])
            elif p[2] == 1:
                shaped.append(o)
            else:
                shaped.append(np.swapaxes(o.reshape(o.shape[0], p[2], p[1]), 1, 2))
        return shaped

    def batch(self, *args: np.ndarray, threads: int = 1, lanes: bool = True) -> tuple[np.ndarray, ...]:
        """Unchecked batch call (see the module docstring): outputs with a leading N, new arrays (C-contiguous parts
        of one new block). ``lanes=False`` runs the rows one by one even where a lane kernel is available (same
        results)."""
        if self.backend != "c" or self._batch_fn is None:
            return self._batch_vm(list(args))
        n, rows, batched = self._batch_rows(list(args))
        return tuple(self._shape_outputs(self._run_batch(n, rows, batched, threads, lanes)))

    @property
    def lane_kernel(self) -> bool:
        """True if batches of this function run four rows per call (a lane kernel, on a CPU with AVX2)."""
        return getattr(self, "_batch_fn4", None) is not None

    def _batch_vm(self, arrays: list[np.ndarray]) -> tuple[np.ndarray, ...]:
        n, rows, batched = self._batch_rows(arrays)
        per_row = [self.fast(*[r[i if b else 0] for r, b in zip(rows, batched)]) for i in range(n)]
        outs = [
            np.array([np.asarray(pr[j]).reshape(-1, order="F") for pr in per_row]).reshape(n, -1)
            for j in range(len(self._outputs))
        ]
        return tuple(self._shape_outputs(outs))

    def _call_batch(self, named: dict[str, Any], threads: int = 1) -> R:
        """The validated batch call: every row checked like a single call; errors name the row."""
        arrays = [np.asarray(named[name], dtype=np.float64) for name in self.input_names]
        n, rows, batched = self._batch_rows(arrays)
        for (name, _r, _c, _doc, elements), r, orig in zip(self._inputs, rows, arrays):
            bad = ~np.isfinite(r)
            if bad.any():
                i, j = (int(v) for v in np.argwhere(bad)[0])
                o = orig.reshape(r.shape[0], -1) if orig.ndim > 1 else orig.reshape(1, -1)
                what = (
                    "overflows the call's precision" if np.isfinite(o[min(i, o.shape[0] - 1), j]) else "is not finite"
                )
                raise ValueError(
                    f"{self.name}: argument '{name}' row {i} element {j} ({elements[j] if j < len(elements) else j}) "
                    f"{what}; "
                    "all inputs must be finite"
                )
        by_name = dict(zip(self.input_names, zip(rows, batched)))
        for check, ports in self._checks:
            stacked = np.hstack(
                [
                    by_name[p][0]
                    if by_name[p][1]
                    else np.repeat(by_name[p][0], n if any(by_name[q][1] for q in ports) else 1, axis=0)
                    for p in ports
                ]
            )
            uniq, first = np.unique(stacked, axis=0, return_index=True)
            sizes = np.cumsum([0, *[by_name[p][0].shape[1] for p in ports]])
            for row, i in zip(uniq, first):
                try:
                    _CHECKS[check](*[row[a:b] for a, b in zip(sizes[:-1], sizes[1:])], dtype=self._dtype)
                except ValueError as exc:
                    raise ValueError(f"{self.name}: row {int(i)}: {exc}") from None
        outs = self._run_batch(n, rows, batched, threads)
        for (name, _r, _c, _doc, _e), o in zip(self._outputs, outs):
            bad = ~np.isfinite(o)
            if bad.any():
                i, j = (int(v) for v in np.argwhere(bad)[0])
                raise ValueError(
                    f"{self.name}: numerical overflow in row {i}: output '{name}' element {j} is {o[i, j]} although "
                    "every input is finite (the C API reports ERR_NUMERIC)"
                )
        values = []
        for (name, _r, _c, _doc, _e), o in zip(self._outputs, self._shape_outputs(outs)):
            values.append(o > 0.5 if name in FLAG_OUTPUTS else np.asarray(o, dtype=np.float64))
        return self.result_type(*values)

    def clone(self) -> GeneratedFunction[R]:
        """An independent instance with its own ``.fast`` buffers (one per thread)."""
        return GeneratedFunction[R](self.name, self.backend, self.precision)

    def for_thread(self) -> GeneratedFunction[R]:
        """The calling thread's own clone of this function (created on its first use there): its ``.fast`` may
        run while other threads use theirs. For module-level helpers; objects should own a ``clone()``."""
        inst = getattr(self._tls, "clone", None)
        if inst is None:
            inst = self._tls.clone = self.clone()
        return inst

    # ---- validated call ------------------------------------------------------------------------
    def _parse(self, args: tuple[Any, ...], kwargs: dict[str, Any]) -> list[np.ndarray]:
        """The arguments as flat float64 arrays in port order (shape-checked)."""
        if len(args) > len(self.input_names):
            raise TypeError(
                f"{self.name}() takes {len(self.input_names)} arguments {self.input_names}, got {len(args)}"
            )
        named = dict(zip(self.input_names, args))
        for k, v in kwargs.items():
            if k not in self.input_names:
                raise TypeError(f"{self.name}() got an unexpected argument {k!r}; arguments: {self.input_names}")
            if k in named:
                raise TypeError(f"{self.name}() got argument {k!r} twice")
            named[k] = v
        missing = [n for n in self.input_names if n not in named]
        if missing:
            raise TypeError(f"{self.name}() missing arguments {missing}")
        out = []
        for (name, rows, cols, doc, _elements), n in zip(self._inputs, self._sizes_in):
            try:
                a = np.asarray(named[name], dtype=np.float64)
            except (TypeError, ValueError):
                raise ValueError(f"{self.name}: argument '{name}' must be numeric: {doc}") from None
            if a.shape != (n,):
                ok = a.size == n and (
                    a.shape in ((rows, cols), (n, 1)) or (a.ndim == 0 and n == 1) or (cols == 1 and a.shape == (1, n))
                )
                if not ok:
                    want = f"({n},)" if cols == 1 else f"({rows}, {cols})"
                    raise ValueError(
                        f"{self.name}: argument '{name}' must have shape {want}: {doc}; got shape {a.shape}"
                    )
                a = a.reshape(-1, order="F")
            out.append(a)
        return out

    def _nonfinite(self, originals: list[np.ndarray], cast: list[np.ndarray]) -> ValueError:
        """The error for the first non-finite input element (as the generated code would see it)."""
        for (name, _r, _c, _doc, elements), a, q in zip(self._inputs, originals, cast):
            bad = ~np.isfinite(q)
            if bad.any():
                i = int(np.argmax(bad))
                label = elements[i] if i < len(elements) else str(i)
                if np.isfinite(a[i]):
                    return ValueError(
                        f"{self.name}: argument '{name}' element {i} ({label}) is {a[i]}, which overflows "
                        f"{np.dtype(self._dtype).name} (|value| > {float(np.finfo(self._dtype).max):.4g}); "
                        f"all inputs must be finite in that precision"
                    )
                return ValueError(
                    f"{self.name}: argument '{name}' element {i} ({label}) is {a[i]}; all inputs must be finite"
                )
        return ValueError(f"{self.name}: non-finite input")  # pragma: no cover - callers check first

    def _domain(self, cast: list[np.ndarray], passed: dict[str, bytes] | None = None) -> None:
        """The domain checks of the input ports; ``passed`` (a workspace's memo) skips a check whose inputs are
        byte-identical to the ones it last accepted (the checks are pure functions of the values)."""
        named = dict(zip(self.input_names, cast))
        for check, ports in self._checks:
            vals = [named[p] for p in ports]
            key = b"".join(v.tobytes() for v in vals) if passed is not None else b""
            if passed is not None and passed.get(check) == key:
                continue
            try:
                _CHECKS[check](*vals, dtype=self._dtype)
            except ValueError as exc:
                raise ValueError(f"{self.name}: {exc}") from None
            if passed is not None:
                passed[check] = key

    def _numeric(self, raw: tuple[np.ndarray, ...]) -> ValueError:
        """The error for the first non-finite output (finite inputs: the C API's ERR_NUMERIC)."""
        for (name, _r, _c, _doc, elements), r in zip(self._outputs, raw):
            flat = np.asarray(r).reshape(-1, order="F")
            bad = ~np.isfinite(flat)
            if bad.any():
                i = int(np.argmax(bad))
                label = elements[i] if i < len(elements) else str(i)
                return ValueError(
                    f"{self.name}: numerical overflow: output '{name}' element {i} ({label}) is {flat[i]} "
                    "although every input is finite (the C API reports ERR_NUMERIC); the inputs are outside "
                    "the range the generated code can evaluate"
                )
        return ValueError(f"{self.name}: numerical overflow")  # pragma: no cover

    def _is_batch(self, args: tuple[Any, ...], kwargs: dict[str, Any]) -> dict[str, Any] | None:
        """The named arguments if any carries a batch dimension, else None."""
        named = dict(zip(self.input_names, args))
        named.update({k: v for k, v in kwargs.items() if k in self.input_names})
        if len(named) != len(self.input_names) or len(args) > len(self.input_names):
            return None  # _parse reports the signature error
        for (name, _rows, cols, _doc, _e), size in zip(self._inputs, self._sizes_in):
            try:
                nd = np.ndim(named[name])
            except Exception:  # noqa: BLE001 - _parse reports non-numeric input
                return None
            if nd == (1 if cols == 1 else 2) + 1 or (size == 1 and nd == 1 and np.size(named[name]) > 1):
                return named
        return None

    def __call__(self, *args: Any, **kwargs: Any) -> R:
        """The validated call; returns this function's result dataclass (``self.result_type``); a batch call
        (leading batch dimension on some argument) returns it with a leading N on every field."""
        if not kwargs and self.backend == "c" and len(args) == len(self._single_shapes) and all(
                type(a) is np.ndarray and a.shape == shp for a, shp in zip(args, self._single_shapes)):
            arrays = [a if a.dtype == np.float64 else a.astype(np.float64) for a in args]  # the common case: no parsing
        else:
            named = self._is_batch(args, kwargs)
            if named is not None and self.backend == "c":
                return self._call_batch(named)
            arrays = self._parse(args, kwargs)
        if self.backend == "c":
            ws = self._workspace()
            if self._dtype is np.float64:
                np.concatenate(arrays, out=ws.flat_in)
            else:
                with np.errstate(over="ignore", invalid="ignore"):
                    np.concatenate(
                        arrays, out=ws.flat_in, casting="unsafe"
                    )  # to the call's precision (overflow -> inf, reported below)
            if not np.isfinite(ws.flat_in).all():
                raise self._nonfinite(arrays, ws.ins)
            self._domain(ws.ins, ws.passed)
            self._run_c(ws.ptrs)
            raw = ws.out_views
            finite = bool(np.isfinite(ws.flat_out).all())
            if finite:  # one copy of every output; scalars from one tolist()
                flat = ws.flat_out.astype(np.float64)
                scalars = flat.tolist()
                values: list[np.ndarray | bool | float] = []
                for kind, (a, b), p in zip(self._out_kinds, self._out_slices, self._outputs):
                    if kind == 0:
                        values.append(flat[a:b] if p[2] == 1 else flat[a:b].reshape(p[1], p[2], order="F"))
                    elif kind == 3:
                        values.append(flat[a:b] > 0.5 if p[2] == 1 else flat[a:b].reshape(p[1], p[2], order="F") > 0.5)
                    else:
                        values.append(scalars[a] > 0.5 if kind == 2 else scalars[a])
                return self.result_type(*values)
        else:
            if not all(np.isfinite(a).all() for a in arrays):
                raise self._nonfinite(arrays, arrays)
            self._domain(arrays)
            raw = self.fast(*arrays)
            finite = all(np.isfinite(r).all() for r in raw)
        if not finite:
            raise self._numeric(raw)
        values = []
        for kind, r in zip(self._out_kinds, raw):
            if kind == 0:
                values.append(np.array(r, dtype=np.float64, copy=True))
            elif kind == 3:
                values.append(np.asarray(r) > 0.5)  # a new bool array
            else:
                x = float(r[0]) if r.ndim else float(r)
                values.append(x > 0.5 if kind == 2 else x)
        return self.result_type(*values)

    def __repr__(self) -> str:
        sig = ", ".join(self.input_names)
        return f"<generated {self.name}({sig}) -> ({', '.join(self.output_names)}) [{self.backend}, {self.precision}]>"


def load(name: str, backend: str = "auto", precision: str = "double") -> GeneratedFunction[Any]:
    """A callable for the generated function ``name`` (typed by name: the attributes of robofish.generated)."""
    return GeneratedFunction(name, backend, precision)


def casadi_function(name: str) -> Any:
    """The generated function as a CasADi ``Function`` (deserialised; for comparison and benchmarks)."""
    import casadi

    return casadi.Function.deserialize((_HERE / "casadi" / f"{name}.casadi").read_text())
