"""Processor-in-the-loop (PIL): the backstepping controller runs on an emulated MCU, the plant on the host.

The target runs ``generated/c/robofish_pil_main.c`` (the stable C API: ``robofish_init`` once, ``robofish_step_full``
per hold) under QEMU; the link is semihosting on the target and QEMU's stdin/stdout pipes here (frames documented
in that file). ``PILLink`` is the host end; ``CApiController`` is a ``Controller`` (runtime/control.py) for any
backend with ``init(p, k, cfg)`` / ``step(x, ref, dt)`` of the C API, so ``loop.simulate`` runs it unchanged.
``firmware_command(target, precision)`` builds the firmware from a source checkout (embedded/run_pil.py) and returns
the QEMU command line. Status bits as in robofish.h: an error status (bits 4..14) fails the trial like a Python
validation error.
"""

from __future__ import annotations

import os
import select
import struct
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from robofish import generated as G

from .actuation import TailLimits
from .control import ControlOutput

MAGIC, VERSION = 0x4C495046, 1
ERR_MASK, SATURATED, REF_SLOW, ETA_SINGULAR = 0xFFF0, 0x1, 0x2, 0x4  # robofish.h status bits
_DIM_NAMES = ("x", "lam", "ref", "p", "k", "cfg", "tail", "u")


def expected_dims() -> tuple[int, ...]:
    """NX, NLAM, NREF, NP, NK, NCFG, NTAIL, NU of the generated controller_step (the firmware must match)."""
    spec = G.FUNCTIONS["controller_step"]
    sizes = {n: s for n, s, *_ in (*spec["inputs"], *spec["outputs"])}
    return tuple(sizes[n] for n in _DIM_NAMES)


class PILError(RuntimeError):
    """The PIL link failed: firmware did not start, answered a malformed frame, exited or timed out."""


@dataclass(frozen=True)
class StepReply:
    """One step on the target (values in the target's precision, converted to float64)."""

    status: int
    instructions: int  # counted around robofish_step_full on the target (0 for host backends)
    stack: int  # bytes (painted high-water mark of the step; 0 for host backends)
    tail: np.ndarray
    u: np.ndarray
    v: np.ndarray
    lam_next: np.ndarray


class PILLink:
    """Host end of the serial link: starts ``cmd`` (QEMU with the PIL firmware) and exchanges frames.

    ``timeout`` (s) bounds every read; a context manager (``with PILLink(cmd) as link``) closes QEMU.
    """

    def __init__(self, cmd: list[str], timeout: float = 60.0) -> None:
        self.cmd, self.timeout = [str(c) for c in cmd], timeout
        try:
            self.proc = subprocess.Popen(self.cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                         stderr=subprocess.PIPE, bufsize=0)
        except OSError as exc:
            raise PILError(f"cannot start {self.cmd[0]}: {exc}") from exc
        hello = struct.unpack("<14I", self._read(56))
        if hello[0] != MAGIC or hello[1] != VERSION:
            self.close()
            raise PILError(f"not a robofish PIL firmware (magic 0x{hello[0]:08x}, version {hello[1]})")
        self.real_size = hello[2]
        if self.real_size not in (4, 8):
            self.close()
            raise PILError(f"PIL firmware reports sizeof(real) = {self.real_size}")
        self.dims = tuple(hello[3:11])
        if self.dims != expected_dims():
            self.close()
            raise PILError(f"PIL firmware dimensions {dict(zip(_DIM_NAMES, self.dims))} differ from the generated "
                           f"code's {dict(zip(_DIM_NAMES, expected_dims()))}: rebuild the firmware")
        self.calibration = {"num": hello[11], "den": hello[12], "read_overhead_ticks": hello[13]}
        self.precision = "float32" if self.real_size == 4 else "double"
        self.dtype = np.dtype("<f4") if self.real_size == 4 else np.dtype("<f8")
        nx, nlam, nref, n_p, nk, ncfg, ntail, nu = self.dims
        self._n_reply = ntail + 2 * nu + nlam

    def __enter__(self) -> "PILLink":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def _read(self, n: int) -> bytes:
        buf = b""
        fd = self.proc.stdout.fileno()
        while len(buf) < n:
            ready, _, _ = select.select([fd], [], [], self.timeout)
            if not ready:
                self.close(wait=0.0)
                raise PILError(f"PIL firmware: no answer within {self.timeout} s")
            chunk = os.read(fd, n - len(buf))
            if not chunk:
                err = self._stderr()
                raise PILError(f"PIL firmware exited (status {self.proc.wait()}){': ' + err if err else ''}")
            buf += chunk
        return buf

    def _stderr(self) -> str:
        try:
            return self.proc.stderr.read().decode(errors="replace").strip()[:500]
        except (OSError, ValueError):
            return ""

    def _send(self, cmd: bytes, *arrays: np.ndarray) -> None:
        payload = b"".join(np.ascontiguousarray(a, dtype=self.dtype).tobytes() for a in arrays)
        try:
            self.proc.stdin.write(cmd + payload)
        except (BrokenPipeError, ValueError) as exc:
            raise PILError(f"PIL firmware is gone (status {self.proc.poll()})") from exc

    def _vec(self, a, n: int, what: str) -> np.ndarray:
        a = np.asarray(a, dtype=float).reshape(-1)
        if a.size != n:
            raise ValueError(f"PIL: {what} needs {n} elements, got {a.size}")
        return a

    def init(self, p: np.ndarray, k: np.ndarray, cfg: np.ndarray) -> int:
        """robofish_init on the target; returns its status (0 = ok)."""
        _, _, _, n_p, nk, ncfg, _, _ = self.dims
        self._send(b"I", self._vec(p, n_p, "p"), self._vec(k, nk, "k"), self._vec(cfg, ncfg, "cfg"))
        return struct.unpack("<i", self._read(4))[0]

    def step(self, x: np.ndarray, ref: np.ndarray, dt: float) -> StepReply:
        """robofish_step_full on the target (x, ref, dt rounded to the target's precision)."""
        nx, nlam, nref, _, _, _, ntail, nu = self.dims
        self._send(b"S", self._vec(x, nx, "x"), self._vec(ref, nref, "ref"), np.array([dt], float))
        raw = self._read(12 + self.real_size * self._n_reply)
        status, instr, stack = struct.unpack("<iII", raw[:12])
        vals = np.frombuffer(raw[12:], dtype=self.dtype).astype(float)
        return StepReply(status, instr, stack, vals[:ntail], vals[ntail:ntail + nu], vals[ntail + nu:ntail + 2 * nu],
                         vals[ntail + 2 * nu:])

    def close(self, wait: float = 5.0) -> int | None:
        """Send 'Q' and wait for QEMU (killed after ``wait`` s); returns its exit status."""
        if self.proc.poll() is None:
            try:
                self.proc.stdin.write(b"Q")
                self.proc.stdin.close()
            except (BrokenPipeError, ValueError, OSError):
                pass
            try:
                self.proc.wait(timeout=wait)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        for f in (self.proc.stdout, self.proc.stderr):
            if f:
                f.close()
        return self.proc.returncode


class CApiController:
    """Backstepping through the stable C API of a backend (``PILLink`` or a host build): ``init`` once per
    ``reset`` with cfg(dt of the first step), then one ``step`` per hold with that hold's dt.

    Same interface and checks as ``BacksteppingController`` (cfg and max(zeta) dt validated on the host first);
    records the target's instructions and stack per step in ``instructions`` / ``stack``.
    """

    def __init__(self, backend, p: np.ndarray, k: np.ndarray, limits: TailLimits = TailLimits(),
                 name: str = "backstepping (C API)") -> None:
        self.backend, self.limits, self.name = backend, limits, name
        self.p = np.ascontiguousarray(p, dtype=float)
        self.k = np.ascontiguousarray(k, dtype=float)
        self.lam = np.zeros(4)
        self._initialised, self._checked_dt = False, None
        self.instructions: list[int] = []
        self.stack: list[int] = []

    def reset(self) -> None:
        self.lam = np.zeros(4)
        self._initialised, self._checked_dt = False, None
        self.instructions, self.stack = [], []

    def internal_state(self) -> np.ndarray:
        return self.lam.copy()

    def step(self, t: float, x_hat: np.ndarray, ref: np.ndarray, dt: float) -> ControlOutput:
        if dt != self._checked_dt:
            cfg = G.validate_cfg(self.limits.cfg(dt))
            G.check_hold(self.k, dt)
            self._checked_dt = dt
            if not self._initialised:
                st = self.backend.init(self.p, self.k, cfg)
                if st != 0:
                    raise ValueError(f"robofish_init on the target rejected p/k/cfg: status 0x{st:x}")
                self._initialised = True
        r = self.backend.step(x_hat, ref, dt)
        if r.status & ERR_MASK:
            raise ValueError(f"robofish_step rejected the input at t = {t:.3f} s: status 0x{r.status:x}")
        self.lam = r.lam_next.copy()
        self.instructions.append(r.instructions)
        self.stack.append(r.stack)
        return ControlOutput(tail=r.tail.copy(), u=r.u.copy(), v=r.v.copy(), saturated=bool(r.status & SATURATED),
                             info={"ref_slow": float(bool(r.status & REF_SLOW)),
                                   "eta_singular": float(bool(r.status & ETA_SINGULAR)),
                                   "instructions": float(r.instructions)})


def _embedded_dir() -> Path:
    d = Path(__file__).resolve().parents[1] / "embedded"
    if not (d / "run_pil.py").exists():
        raise ValueError("PIL needs a source checkout of robofish (embedded/run_pil.py builds the firmware)")
    return d


def firmware_command(target: str = "m4f", precision: str = "float32", build: Path | None = None) -> list[str]:
    """Cross-compile the PIL firmware for ``target`` (m4f, m3, rv32) and ``precision``; return its QEMU command."""
    emb = _embedded_dir()
    if str(emb) not in sys.path:
        sys.path.insert(0, str(emb))
    import run_pil  # embedded/run_pil.py (build-time script, not part of the installed package)

    return run_pil.firmware_command(target, precision, build)
