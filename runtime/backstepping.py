"""Backstepping controllers with input constraints: the paper's law and the integral variant.

One update is one generated function call (the same code the embedded C runs):

* ``law="paper"``: ``controller_step(x, lam, ref, p, k, cfg)``, paper Sec. III-A.3 (eqs. 38 aux., 48-59): law
  -> inversion of eqs. 22-23 -> saturation -> exact zero-order-hold update of lambda_1..4 over cfg[0] = dt.
* ``law="integral"``: ``controller_step_integral(x, lam, xi, ref, p, k, ki, cfg)``, the same design on the
  augmented errors E_x = X_e + k_ix xi_x and Z_e = psi_bar_e + phi + k_iy xi_y (docs/derivation.md), which
  also advances the integral states xi (frozen while saturated, clamped).

Optionally (``governor``) the reference jet first passes the generated ``reference_governor``, which scales
the desired surge u_r while eta (eq. 43) is near its zero (fish ahead of its reference; docs/derivation.md).
This class only carries the controller state (lambda, and xi for the integral law).
"""

from __future__ import annotations

import functools
from collections.abc import Callable

import numpy as np

from robofish import generated as G

from .actuation import TailLimits
from .control import ControlOutput

LAWS = ("paper", "integral")


class BacksteppingController:
    """Constrained backstepping law; internal state lambda (4) [and xi (2)], both start at 0.

    ``ref_at_estimate_time``: the loop evaluates the reference at the time the state estimate describes
    (half a hold period back for the beat-mean estimate) instead of the update time (docs/runtime.md).
    ``governor``: None (off) or the governor settings [rho_min, g_min] (``robofish.generated.DEFAULT_GOVERNOR``).
    ``step``'s info: ``eta`` (eq. 43), ``rho`` = eta / eta(u_r = 0) for the jet used (the eta margin; eta = 0 at
    rho = 0), ``g`` and ``governed`` (the governor's scale of u_r), ``ref_slow``, ``eta_singular``, and for the
    integral law ``xi_x``, ``xi_y``.
    """

    def __init__(
        self,
        p: np.ndarray,
        k: np.ndarray,
        limits: TailLimits = TailLimits(),
        law: str = "paper",
        ki: np.ndarray | None = None,
        ref_at_estimate_time: bool = False,
        governor: np.ndarray | None = None,
    ) -> None:
        if law not in LAWS:
            raise ValueError(f"unknown backstepping law {law!r}; expected one of {LAWS}")
        self.law = law
        self.name = "backstepping" if law == "paper" else f"backstepping_{law}"
        self.p = np.ascontiguousarray(p, dtype=float)
        self.k = np.ascontiguousarray(k, dtype=float)
        self.limits = limits
        self.ref_at_estimate_time = bool(ref_at_estimate_time)
        self.ki: np.ndarray | None
        if law == "integral":
            self.ki = np.ascontiguousarray(G.DEFAULT_INTEGRAL_GAINS if ki is None else ki, dtype=float)
            G.validate_integral_gains(self.ki)
        else:
            self.ki = None
        self.governor = None if governor is None else G.validate_governor(np.array(governor, dtype=float))
        self._gov_settings = G.DEFAULT_GOVERNOR if self.governor is None else self.governor
        self._cfg_dt: float | None = None
        self._cfg: np.ndarray | None = None
        self.lam = np.zeros(4)
        self.xi = np.zeros(2)

    # Own clones of the generated functions (threads may run controllers in parallel), made on first use: a run
    # of the C loop (runtime/c_loop.py) never calls them.
    @functools.cached_property
    def _step(self) -> Callable[..., tuple[np.ndarray, ...]]:
        return (G.controller_step_integral if self.law == "integral" else G.controller_step).clone().fast

    @functools.cached_property
    def _govern(self) -> Callable[..., tuple[np.ndarray, ...]]:
        """The governor, evaluated at every update, also without the governor on: its rho is the eta margin."""
        return G.reference_governor.clone().fast

    def reset(self) -> None:
        self.lam = np.zeros(4)
        self.xi = np.zeros(2)

    def internal_state(self) -> np.ndarray:
        """lambda (4), followed by xi (2) for the integral law."""
        return self.lam.copy() if self.ki is None else np.concatenate([self.lam, self.xi])

    def configure(self, dt: float) -> np.ndarray:
        """cfg for the hold period ``dt`` (s); ValueError if dt is outside the accepted domain (the C API's rules)."""
        cfg = self._cfg
        if cfg is None or dt != self._cfg_dt:
            cfg = G.validate_cfg(self.limits.cfg(dt))
            G.check_hold(self.k, dt)  # the generated auxiliary update is exact only for max(zeta) dt <= 16
            self._cfg, self._cfg_dt = cfg, dt
        return cfg

    def step(self, t: float, x_hat: np.ndarray, ref: np.ndarray, dt: float) -> ControlOutput:
        """Generated controller step at t_k; lambda (and xi) advance to t_k + dt."""
        cfg = self.configure(dt)
        ref_gov, g, rho, rho_nominal, governed = self._govern(x_hat, ref, self.p, self.k, self._gov_settings)
        if self.governor is not None:
            ref = ref_gov.copy()
            info: dict[str, float] = {"g": float(g[0]), "governed": float(governed[0]), "rho": float(rho[0])}
        else:
            info = {"g": 1.0, "governed": 0.0, "rho": float(rho_nominal[0])}
        if self.ki is None:
            tail, u, v, lam_next, flags, eta = self._step(x_hat, self.lam, ref, self.p, self.k, cfg)
        else:
            tail, u, v, lam_next, xi_next, flags, eta = self._step(
                x_hat, self.lam, self.xi, ref, self.p, self.k, self.ki, cfg
            )
            self.xi = xi_next.copy()
            info.update(xi_x=float(xi_next[0]), xi_y=float(xi_next[1]))
        self.lam = lam_next.copy()  # copies: .fast returns its internal buffers
        info.update(ref_slow=float(flags[1]), eta_singular=float(flags[2]), eta=float(eta[0]))
        return ControlOutput(tail=tail.copy(), u=u.copy(), v=v.copy(), saturated=bool(flags[0] > 0.5), info=info)


# Controller names of the Scenario API / CLI / study and their defaults (docs/runtime.md):
# the paper's law as published, and the integral variant with its sampled-data gain preset, the desired-surge
# governor and the reference at the estimate's time.
BACKSTEPPING_DEFAULTS: dict[str, dict[str, object]] = {
    "backstepping": {"law": "paper", "preset": "paper", "governor": False, "ref_at_estimate_time": False},
    "backstepping_integral": {"law": "integral", "preset": "sampled_data", "governor": True,
                              "ref_at_estimate_time": True},
}
_SWITCHES = ("governor", "ref_at_estimate_time")


def build_backstepping(
    name: str, p: np.ndarray, options: dict[str, object], limits: TailLimits = TailLimits()
) -> tuple[BacksteppingController, dict[str, object]]:
    """The controller ``name`` (BACKSTEPPING_DEFAULTS) with ``options`` and the record of what it uses.

    ``options`` may hold gains (``robofish.generated.GAIN_NAMES``; for the integral law also
    ``INTEGRAL_GAIN_NAMES``), governor settings (``GOVERNOR_NAMES``), ``preset`` (a ``GAIN_PRESETS`` name) and the
    switches ``governor`` and ``ref_at_estimate_time`` (bools). Unknown names raise ValueError listing the valid ones.
    """
    if name not in BACKSTEPPING_DEFAULTS:
        raise ValueError(f"unknown backstepping controller {name!r}; expected one of {sorted(BACKSTEPPING_DEFAULTS)}")
    d = BACKSTEPPING_DEFAULTS[name]
    law = str(d["law"])
    numeric = set(G.GAIN_NAMES) | set(G.GOVERNOR_NAMES) | (set(G.INTEGRAL_GAIN_NAMES) if law == "integral" else set())
    valid = numeric | {"preset", *_SWITCHES}
    unknown = sorted(set(options) - valid)
    if unknown:
        raise ValueError(f"unknown {name} option(s) {unknown}; valid names: {sorted(valid)}")
    for sw in _SWITCHES:
        if sw in options and not isinstance(options[sw], bool):
            raise ValueError(f"{name} option {sw!r} must be true or false, got {options[sw]!r}")
    preset = options.get("preset", d["preset"])
    if not isinstance(preset, str) or preset not in G.GAIN_PRESETS:
        raise ValueError(f"{name} option 'preset' must be one of {sorted(G.GAIN_PRESETS)}, got {preset!r}")

    def pick(names: tuple[str, ...]) -> dict[str, float]:
        out = {}
        for n in names:
            if n in options:
                v = options[n]
                if isinstance(v, bool) or not isinstance(v, (int, float)):
                    raise ValueError(f"{name} option {n!r} must be a number, got {v!r}")
                out[n] = float(v)
        return out

    k = G.make_gains(preset=preset, **pick(G.GAIN_NAMES))  # type: ignore[arg-type]  # keys: gain names only
    ki = G.make_integral_gains(**pick(G.INTEGRAL_GAIN_NAMES)) if law == "integral" else None
    use_gov = bool(options.get("governor", d["governor"]))
    gov = G.make_governor(**pick(G.GOVERNOR_NAMES)) if use_gov else None
    rate = bool(options.get("ref_at_estimate_time", d["ref_at_estimate_time"]))
    ctrl = BacksteppingController(p, k, limits, law=law, ki=ki, ref_at_estimate_time=rate, governor=gov)
    record: dict[str, object] = {"law": law, "preset": preset, **dict(zip(G.GAIN_NAMES, k.tolist()))}
    if ki is not None:
        record.update(zip(G.INTEGRAL_GAIN_NAMES, ki.tolist()))
    record.update(governor=use_gov, ref_at_estimate_time=rate)
    if gov is not None:
        record.update(zip(G.GOVERNOR_NAMES, gov.tolist()))
    return ctrl, record
