"""Backstepping controller with input constraints (paper Sec. III-A.3, eqs. 38 (aux.), 48-59).

One update is the generated ``controller_step(x, lam, ref, p, k, cfg)``: law (eqs. 53-59) -> inversion of
eqs. 22-23 -> saturation -> exact zero-order-hold update of the auxiliary system lambda_1..4 over cfg[0] = dt.
The Python runtime and the embedded C run this same generated function; this class only carries lambda.
"""

from __future__ import annotations

import numpy as np

from robofish import generated as G

from .actuation import TailLimits
from .control import ControlOutput


class BacksteppingController:
    """Constrained backstepping law; internal state lambda (4) of the auxiliary system, starts at 0."""

    name = "backstepping"

    def __init__(self, p: np.ndarray, k: np.ndarray, limits: TailLimits = TailLimits()) -> None:
        self.p = np.ascontiguousarray(p, dtype=float)
        self.k = np.ascontiguousarray(k, dtype=float)
        self.limits = limits
        self._step = G.controller_step.clone().fast  # own buffers: controllers may run in parallel threads
        self._cfg_dt = None
        self._cfg = None
        self.lam = np.zeros(4)

    def reset(self) -> None:
        self.lam = np.zeros(4)

    def internal_state(self) -> np.ndarray:
        return self.lam.copy()

    def configure(self, dt: float) -> np.ndarray:
        """cfg for the hold period ``dt`` (s); ValueError if dt is outside the accepted domain (the C API's rules)."""
        if dt != self._cfg_dt:
            cfg = G.validate_cfg(self.limits.cfg(dt))
            G.check_hold(self.k, dt)  # the generated auxiliary update is exact only for max(zeta) dt <= 16
            self._cfg, self._cfg_dt = cfg, dt
        return self._cfg

    def step(self, t: float, x_hat: np.ndarray, ref: np.ndarray, dt: float) -> ControlOutput:
        """Generated controller_step at t_k; lambda advances to t_k + dt."""
        self.configure(dt)
        tail, u, v, lam_next, flags = self._step(x_hat, self.lam, ref, self.p, self.k, self._cfg)
        self.lam = lam_next.copy()  # copies: .fast returns its internal buffers
        return ControlOutput(
            tail=tail.copy(),
            u=u.copy(),
            v=v.copy(),
            saturated=bool(flags[0] > 0.5),
            info={"ref_slow": float(flags[1]), "eta_singular": float(flags[2])},
        )
