"""Processor-in-the-loop (PIL): the backstepping controller runs on an emulated MCU, the plant on the host.

The target runs ``generated/c/test/robofish_pil_main.c`` (the stable C API: ``robofish_init`` or
``robofish_init_integral`` and ``robofish_set_governor`` once, ``robofish_step_full`` per hold) under QEMU; the link
is semihosting on the target and QEMU's stdin/stdout pipes here (frames documented in that file). ``PILLink`` is the
host end; ``CApiController`` is a ``Controller`` (runtime/control.py) for any backend with ``init(p, k, cfg, ki,
gov)`` / ``step(x, ref, dt)`` of the C API, either law, with or without the governor, so ``loop.simulate`` runs it
unchanged. ``firmware_command(target, precision)`` builds the firmware from a source checkout (embedded/run_pil.py)
and returns the QEMU command line. Status bits as in robofish.h: an error status (bits 4..14) fails the trial like a
Python validation error.
"""

from __future__ import annotations

import os
import select
import struct
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import IO

import numpy as np

from robofish import generated as G
from robofish.generated import _spec

from .actuation import TailLimits
from .control import ControlOutput

MAGIC, VERSION = 0x4C495046, 2
ERR_MASK = _spec.ERR_MASK  # robofish.h status bits (the one table: derivation/codegen/api_tables.py)
SATURATED, REF_SLOW, ETA_SINGULAR, GOVERNED = (
    _spec.STATUS[n][0] for n in ("SATURATED", "REF_SLOW", "ETA_SINGULAR", "GOVERNED")
)
_DIM_NAMES = ("x", "lam", "ref", "p", "k", "cfg", "tail", "u", "xi", "ki", "gov")
_HELLO_WORDS = 6 + len(_DIM_NAMES)  # magic, version, sizeof(real), dims, calibration num, den, read overhead


def expected_dims() -> tuple[int, ...]:
    """NX, NLAM, NREF, NP, NK, NCFG, NTAIL, NU, NXI, NKI, NGOV of the generated controller_step,
    controller_step_integral and reference_governor (the firmware must match)."""
    sizes = {}
    for fn in ("reference_governor", "controller_step_integral", "controller_step"):
        spec = G.FUNCTIONS[fn]
        sizes.update({n: s for n, s, *_ in (*spec["inputs"], *spec["outputs"])})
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
    xi_next: np.ndarray  # integral states after the step (0 for the paper's law)
    eta: float  # eq. 43 at this step
    g: float  # the governor's scale of u_r (1 without governor)


def _pipe(stream: IO[bytes] | None) -> IO[bytes]:
    """A stream of a process started with subprocess.PIPE (never None; the standard library types it Optional)."""
    if stream is None:
        raise PILError("PIL link: a pipe to the firmware is missing")
    return stream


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
        self._stdin, self._stdout, self._stderr_pipe = (_pipe(s) for s in (self.proc.stdin, self.proc.stdout,
                                                                           self.proc.stderr))
        hello = struct.unpack(f"<{_HELLO_WORDS}I", self._read(4 * _HELLO_WORDS))
        if hello[0] != MAGIC or hello[1] != VERSION:
            self.close()
            raise PILError(f"not a robofish PIL firmware (magic 0x{hello[0]:08x}, version {hello[1]})")
        self.real_size = hello[2]
        if self.real_size not in (4, 8):
            self.close()
            raise PILError(f"PIL firmware reports sizeof(real) = {self.real_size}")
        nd = len(_DIM_NAMES)
        self.dims = tuple(hello[3:3 + nd])
        if self.dims != expected_dims():
            self.close()
            raise PILError(f"PIL firmware dimensions {dict(zip(_DIM_NAMES, self.dims))} differ from the generated "
                           f"code's {dict(zip(_DIM_NAMES, expected_dims()))}: rebuild the firmware")
        self.calibration = {"num": hello[3 + nd], "den": hello[4 + nd], "read_overhead_ticks": hello[5 + nd]}
        self.precision = "float32" if self.real_size == 4 else "double"
        self.dtype = np.dtype("<f4") if self.real_size == 4 else np.dtype("<f8")
        self._dim = dict(zip(_DIM_NAMES, self.dims))
        d = self._dim
        self._n_reply = d["tail"] + 2 * d["u"] + d["lam"] + d["xi"] + 2

    def __enter__(self) -> PILLink:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def _read(self, n: int) -> bytes:
        buf = b""
        fd = self._stdout.fileno()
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
            return self._stderr_pipe.read().decode(errors="replace").strip()[:500]
        except (OSError, ValueError):
            return ""

    def _send(self, cmd: bytes, *arrays: np.ndarray) -> None:
        payload = b"".join(np.ascontiguousarray(a, dtype=self.dtype).tobytes() for a in arrays)
        try:
            self._stdin.write(cmd + payload)
        except (BrokenPipeError, ValueError) as exc:
            raise PILError(f"PIL firmware is gone (status {self.proc.poll()})") from exc

    def _vec(self, a, n: int, what: str) -> np.ndarray:
        a = np.asarray(a, dtype=float).reshape(-1)
        if a.size != n:
            raise ValueError(f"PIL: {what} needs {n} elements, got {a.size}")
        return a

    def init(self, p: np.ndarray, k: np.ndarray, cfg: np.ndarray, ki: np.ndarray | None = None,
             gov: np.ndarray | None = None) -> int:
        """On the target: robofish_init (ki None) or robofish_init_integral(ki), then robofish_set_governor(gov, or
        NULL for None); returns the init's status if not 0, else set_governor's (0 = ok)."""
        d = self._dim
        ki_v = np.zeros(d["ki"]) if ki is None else self._vec(ki, d["ki"], "ki")
        gov_v = np.zeros(d["gov"]) if gov is None else self._vec(gov, d["gov"], "gov")
        head = b"I" + struct.pack("<II", int(ki is not None), int(gov is not None))
        self._send(head, self._vec(p, d["p"], "p"), self._vec(k, d["k"], "k"), ki_v, gov_v,
                   self._vec(cfg, d["cfg"], "cfg"))
        return struct.unpack("<i", self._read(4))[0]

    def step(self, x: np.ndarray, ref: np.ndarray, dt: float) -> StepReply:
        """robofish_step_full on the target (x, ref, dt rounded to the target's precision)."""
        d = self._dim
        self._send(b"S", self._vec(x, d["x"], "x"), self._vec(ref, d["ref"], "ref"), np.array([dt], float))
        raw = self._read(12 + self.real_size * self._n_reply)
        status, instr, stack = struct.unpack("<iII", raw[:12])
        return reply_from_values(status, instr, stack, np.frombuffer(raw[12:], dtype=self.dtype).astype(float), d)

    def close(self, wait: float = 5.0) -> int | None:
        """Send 'Q' and wait for QEMU (killed after ``wait`` s); returns its exit status."""
        if self.proc.poll() is None:
            try:
                self._stdin.write(b"Q")
                self._stdin.close()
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


def reply_from_values(status: int, instructions: int, stack: int, vals: np.ndarray, d: dict) -> StepReply:
    """A StepReply from the output values in frame order: tail, u, v, lam_next, xi_next, eta, g (sizes from ``d``)."""
    cuts = np.cumsum([d["tail"], d["u"], d["u"], d["lam"], d["xi"], 1])
    tail, u, v, lam_next, xi_next, eta, g = np.split(np.asarray(vals, dtype=float), cuts)
    return StepReply(status, instructions, stack, tail, u, v, lam_next, xi_next, float(eta[0]), float(g[0]))


class CApiController:
    """Backstepping through the stable C API of a backend (``PILLink`` or a host build): ``init`` once per
    ``reset`` with cfg(dt of the first step), then one ``step`` per hold with that hold's dt.

    Constructed like ``BacksteppingController`` (``law``, ``ki``, ``ref_at_estimate_time``, ``governor``: the same
    meaning; the C API runs the law and the governor, the loop passes the reference at the estimate's time), with
    the same checks (cfg, max(zeta) dt, ki and the governor settings validated on the host first) and the same
    ``info`` keys except the governor's ``rho`` (the C API does not return it). Records the target's instructions
    and stack per step in ``instructions`` / ``stack``.
    """

    def __init__(self, backend, p: np.ndarray, k: np.ndarray, limits: TailLimits = TailLimits(), law: str = "paper",
                 ki: np.ndarray | None = None, ref_at_estimate_time: bool = False, governor: np.ndarray | None = None,
                 name: str = "backstepping (C API)") -> None:
        if law not in ("paper", "integral"):
            raise ValueError(f"unknown backstepping law {law!r}; expected 'paper' or 'integral'")
        self.backend, self.limits, self.name, self.law = backend, limits, name, law
        self.p = np.ascontiguousarray(p, dtype=float)
        self.k = np.ascontiguousarray(k, dtype=float)
        self.ki = None
        if law == "integral":
            self.ki = G.validate_integral_gains(np.array(G.DEFAULT_INTEGRAL_GAINS if ki is None else ki, dtype=float))
        self.governor = None if governor is None else G.validate_governor(np.array(governor, dtype=float))
        self.ref_at_estimate_time = bool(ref_at_estimate_time)
        self.lam, self.xi = np.zeros(4), np.zeros(2)
        self._initialised = False
        self._checked_dt: float | None = None
        self.instructions: list[int] = []
        self.stack: list[int] = []

    def reset(self) -> None:
        self.lam, self.xi = np.zeros(4), np.zeros(2)
        self._initialised, self._checked_dt = False, None
        self.instructions, self.stack = [], []

    def internal_state(self) -> np.ndarray:
        """lambda (4), followed by xi (2) for the integral law (as BacksteppingController)."""
        return self.lam.copy() if self.ki is None else np.concatenate([self.lam, self.xi])

    def step(self, t: float, x_hat: np.ndarray, ref: np.ndarray, dt: float) -> ControlOutput:
        if dt != self._checked_dt:
            cfg = G.validate_cfg(self.limits.cfg(dt))
            G.check_hold(self.k, dt)
            self._checked_dt = dt
            if not self._initialised:
                st = self.backend.init(self.p, self.k, cfg, self.ki, self.governor)
                if st != 0:
                    raise ValueError(f"robofish_init{'_integral' if self.ki is not None else ''} / set_governor on the "
                                     f"target rejected the settings: status 0x{st:x}")
                self._initialised = True
        r = self.backend.step(x_hat, ref, dt)
        if r.status & ERR_MASK:
            raise ValueError(f"robofish_step rejected the input at t = {t:.3f} s: status 0x{r.status:x}")
        self.lam = r.lam_next.copy()
        info = {"g": r.g, "governed": float(bool(r.status & GOVERNED))}
        if self.ki is not None:
            self.xi = r.xi_next.copy()
            info.update(xi_x=float(r.xi_next[0]), xi_y=float(r.xi_next[1]))
        info.update(ref_slow=float(bool(r.status & REF_SLOW)), eta_singular=float(bool(r.status & ETA_SINGULAR)),
                    eta=r.eta, instructions=float(r.instructions))
        self.instructions.append(r.instructions)
        self.stack.append(r.stack)
        return ControlOutput(tail=r.tail.copy(), u=r.u.copy(), v=r.v.copy(), saturated=bool(r.status & SATURATED),
                             info=info)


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
