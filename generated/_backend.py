# GENERATED FILE -- DO NOT EDIT BY HAND. Regenerate with `make generate`.
# Rendered from templates/python/backend.py.jinja by derivation/codegen/generate.py (CasADi 3.8.2, SymPy 1.14.0).

"""Python callables for the generated functions: compiled C through ctypes, CasADi VM as fallback.

``load(name)`` returns a ``GeneratedFunction``. Calling it validates every argument (shape, finiteness;
ValueError naming the argument and element) and returns a result object with the named outputs (copies).
``controller_step`` and ``tail_inverse`` also check cfg, the gains and max(zeta) dt (the C API's rules).
``.fast(*arrays)`` skips validation and returns the internal output buffers (valid until the next call;
not re-entrant: use ``.clone()`` per thread).

The C library is compiled on first use from generated/c (cc -O2 -std=c99 -fPIC -shared) into a cache keyed
by the sources' SHA-256: generated/_build/ if writable, else $ROBOFISH_CACHE or ~/.cache/robofish.
ROBOFISH_BACKEND=vm forces the CasADi VM (deserialised from generated/casadi/*.casadi).
"""

from __future__ import annotations

import ctypes
import os
import shutil
import subprocess
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from ._spec import C_SOURCES, C_SOURCES_F32, FUNCTIONS, SOURCE_SHA256, SOURCE_SHA256_F32
from .parameters import check_hold, validate_cfg, validate_gains, validate_governor, validate_integral_gains

_HERE = Path(__file__).resolve().parent
_FLAGS = {"ref_slow", "eta_singular", "saturated", "governed"}
_LIBS: dict[str, ctypes.CDLL] = {}


def _controller_step_domain(named: dict[str, np.ndarray]) -> None:
    cfg = validate_cfg(named["cfg"])
    check_hold(validate_gains(named["k"], warn=False), cfg[0])


def _controller_step_integral_domain(named: dict[str, np.ndarray]) -> None:
    _controller_step_domain(named)
    validate_integral_gains(named["ki"])


# Semantic checks of the validated call (beyond shape and finiteness), the same rules as the C API.
_DOMAIN = {
    "controller_step": _controller_step_domain,
    "controller_step_integral": _controller_step_integral_domain,
    "tail_inverse": lambda named: validate_cfg(named["cfg"]),
    "reference_governor": lambda named: validate_governor(named["gov"]),
}


class BackendError(RuntimeError):
    """The compiled backend could not be built or loaded."""


def _cache_dirs() -> list[Path]:
    dirs = []
    if os.environ.get("ROBOFISH_CACHE"):
        dirs.append(Path(os.environ["ROBOFISH_CACHE"]))
    dirs.append(_HERE / "_build")
    dirs.append(Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "robofish")
    return dirs


def _compile(sources: tuple[str, ...], digest: str, tag: str) -> Path:
    cc = os.environ.get("CC") or shutil.which("cc") or shutil.which("gcc")
    if not cc:
        raise BackendError("no C compiler found (set CC, or ROBOFISH_BACKEND=vm)")
    errors = []
    for d in _cache_dirs():
        target = d / f"librobofish_{tag}_{digest[:16]}.so"
        if target.exists():
            return target
        try:
            d.mkdir(parents=True, exist_ok=True)
            with tempfile.TemporaryDirectory(dir=d) as tmp:
                out = Path(tmp) / target.name
                cmd = [cc, "-O2", "-std=c99", "-fPIC", "-shared", "-o", str(out), *[str(_HERE / "c" / s) for s in sources], "-lm"]
                subprocess.run(cmd, check=True, capture_output=True, text=True)
                os.replace(out, target)
            return target
        except (OSError, subprocess.CalledProcessError) as exc:
            errors.append(f"{d}: {getattr(exc, 'stderr', '') or exc}")
    raise BackendError("could not build the generated C library:\n" + "\n".join(errors))


def library(precision: str = "double") -> ctypes.CDLL:
    """The compiled library of all generated functions in ``precision`` ("double" or "float32")."""
    if precision not in _LIBS:
        if precision == "double":
            path = _compile(C_SOURCES, SOURCE_SHA256, "d")
        elif precision == "float32":
            path = _compile(C_SOURCES_F32, SOURCE_SHA256_F32, "f32")
        else:
            raise ValueError(f"precision must be 'double' or 'float32', got {precision!r}")
        _LIBS[precision] = ctypes.CDLL(str(path))
    return _LIBS[precision]


class Result:
    """Named outputs of one call; vectors are numpy arrays, scalars floats, flags bools."""

    __slots__ = ("_fields", "_values")

    def __init__(self, fields: tuple[str, ...], values: tuple[Any, ...]) -> None:
        object.__setattr__(self, "_fields", fields)
        object.__setattr__(self, "_values", dict(zip(fields, values)))

    def __getattr__(self, name: str) -> Any:
        try:
            return self._values[name]
        except KeyError:
            raise AttributeError(f"result has no field {name!r}; fields: {self._fields}") from None

    def __getitem__(self, name: str) -> Any:
        return self._values[name]

    def as_dict(self) -> dict[str, Any]:
        """All fields as a dict."""
        return dict(self._values)

    def __repr__(self) -> str:
        body = ", ".join(f"{k}={v!r}" for k, v in self._values.items())
        return f"Result({body})"


class GeneratedFunction:
    """One generated function; see the module docstring."""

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
        self._shapes_in = [(p[1], p[2]) for p in self._inputs]
        self._sizes_in = [p[1] * p[2] for p in self._inputs]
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
            except BackendError:
                if chosen == "c" or precision == "float32":
                    raise
        if self.backend == "vm":
            self._setup_vm()

    def _docstring(self) -> str:
        lines = [self.spec["doc"], "", "Inputs:"]
        lines += [f"  {p[0]} ({p[1] * p[2]}): {p[3]}" for p in self.spec["inputs"]]
        lines += ["Outputs:"] + [f"  {p[0]} ({p[1]}x{p[2]}): {p[3]}" for p in self.spec["outputs"]]
        return "\n".join(lines)

    # ---- backends --------------------------------------------------------------------------------
    def _setup_c(self) -> None:
        lib = library(self.precision)
        dtype, ctype = (np.float64, ctypes.c_double) if self.precision == "double" else (np.float32, ctypes.c_float)
        c_name = self.spec["c_name"] + ("" if self.precision == "double" else "_f32")
        try:
            fn = getattr(lib, c_name)
        except AttributeError as exc:
            raise BackendError(f"{c_name} missing from the compiled library") from exc
        fn.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_int]
        fn.restype = ctypes.c_int
        self._dtype = dtype
        # all inputs are views into one flat buffer: one finiteness check covers every argument
        self._flat_in = np.zeros(sum(self._sizes_in), dtype=dtype)
        offsets = np.cumsum([0, *self._sizes_in])
        self._in = [self._flat_in[a:b] for a, b in zip(offsets[:-1], offsets[1:])]
        self._out = [np.zeros((p[1], p[2]), dtype=dtype, order="F") for p in self._outputs]
        sz_arg, sz_res = self.spec["sz_arg"], self.spec["sz_res"]
        self._arg = (ctypes.c_void_p * sz_arg)(*[b.ctypes.data for b in self._in], *([None] * (sz_arg - len(self._in))))
        self._res = (ctypes.c_void_p * sz_res)(*[b.ctypes.data for b in self._out], *([None] * (sz_res - len(self._out))))
        self._iw = (ctypes.c_int * max(1, self.spec["sz_iw"]))()
        self._w = (ctype * max(1, self.spec["sz_w"]))()
        self._cfn = fn
        # raw addresses as Python ints: the cheapest way through ctypes' c_void_p conversion
        self._ptrs = tuple(ctypes.addressof(b) for b in (self._arg, self._res, self._iw, self._w))
        self._out_views = tuple(o[:, 0] if o.shape[1] == 1 else o for o in self._out)
        self.fast = self._fast_c  # type: ignore[method-assign]

    def _setup_vm(self) -> None:
        import casadi

        text = (_HERE / "casadi" / f"{self.name}.casadi").read_text()
        self._vm = casadi.Function.deserialize(text)
        self.fast = self._fast_vm  # type: ignore[method-assign]

    def _fast_c(self, *args: np.ndarray) -> tuple[np.ndarray, ...]:
        for buf, a in zip(self._in, args):
            buf[:] = a
        return self._run_c()

    def _run_c(self) -> tuple[np.ndarray, ...]:
        a, r, iw, w = self._ptrs
        if self._cfn(a, r, iw, w, 0):
            raise RuntimeError(f"{self.name}: generated C returned an error")
        return self._out_views

    def _fast_vm(self, *args: np.ndarray) -> tuple[np.ndarray, ...]:
        res = self._vm.call([np.asarray(a, dtype=np.float64).reshape(-1, 1, order="F") if np.ndim(a) else float(a) for a in args])
        out = []
        for r, p in zip(res, self._outputs):
            arr = np.asarray(r.full() if hasattr(r, "full") else r, dtype=np.float64)
            out.append(arr.reshape(p[1], p[2], order="F")[:, 0] if p[2] == 1 else arr.reshape(p[1], p[2], order="F"))
        return tuple(out)

    def fast(self, *args: np.ndarray) -> tuple[np.ndarray, ...]:  # replaced per backend in __init__
        raise NotImplementedError

    def clone(self) -> "GeneratedFunction":
        """An independent instance with its own buffers (for threads)."""
        return GeneratedFunction(self.name, self.backend, self.precision)

    # ---- validated call ------------------------------------------------------------------------
    def _check(self, args: tuple[Any, ...], kwargs: dict[str, Any]) -> list[np.ndarray]:
        if len(args) > len(self.input_names):
            raise TypeError(f"{self.name}() takes {len(self.input_names)} arguments {self.input_names}, got {len(args)}")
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
                ok = a.size == n and (a.shape in ((rows, cols), (n, 1)) or (a.ndim == 0 and n == 1) or (cols == 1 and a.shape == (1, n)))
                if not ok:
                    want = f"({n},)" if cols == 1 else f"({rows}, {cols})"
                    raise ValueError(f"{self.name}: argument '{name}' must have shape {want}: {doc}; got shape {a.shape}")
                a = a.reshape(-1, order="F")
            out.append(a)
        domain = _DOMAIN.get(self.name)
        if domain is not None and all(np.isfinite(a).all() for a in out):
            try:
                domain(dict(zip(self.input_names, out)))
            except ValueError as exc:
                raise ValueError(f"{self.name}: {exc}") from None
        return out

    def _nonfinite(self, arrays: list[np.ndarray]) -> None:
        for (name, _r, _c, _doc, elements), flat in zip(self._inputs, arrays):
            bad = ~np.isfinite(flat)
            if bad.any():
                i = int(np.argmax(bad))
                label = elements[i] if i < len(elements) else str(i)
                raise ValueError(f"{self.name}: argument '{name}' element {i} ({label}) is {flat[i]}; all inputs must be finite")

    def __call__(self, *args: Any, **kwargs: Any) -> Result:
        arrays = self._check(args, kwargs)
        if self.backend == "c":
            for buf, a in zip(self._in, arrays):
                buf[:] = a
            if not np.isfinite(self._flat_in).all():
                self._nonfinite(arrays)
            raw = self._run_c()
        else:
            if not all(np.isfinite(a).all() for a in arrays):
                self._nonfinite(arrays)
            raw = self.fast(*arrays)
        values = []
        for (name, rows, cols, _doc), r in zip(self._outputs, raw):
            if rows * cols == 1:
                x = float(np.asarray(r).reshape(-1)[0])
                values.append(bool(x) if name in _FLAGS else x)
            else:
                values.append(np.array(r, dtype=np.float64, copy=True))
        return Result(self.output_names, tuple(values))

    def __repr__(self) -> str:
        sig = ", ".join(self.input_names)
        return f"<generated {self.name}({sig}) -> ({', '.join(self.output_names)}) [{self.backend}, {self.precision}]>"


def load(name: str, backend: str = "auto", precision: str = "double") -> GeneratedFunction:
    """A callable for the generated function ``name``."""
    return GeneratedFunction(name, backend, precision)


def casadi_function(name: str) -> Any:
    """The generated function as a CasADi ``Function`` (deserialised; for comparison and benchmarks)."""
    import casadi

    return casadi.Function.deserialize((_HERE / "casadi" / f"{name}.casadi").read_text())
