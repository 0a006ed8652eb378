"""The eta governor: the desired-surge governor (generated ``reference_governor``, kept) against a reference-time
governor (tried first, implemented here), from starts ahead of the reference (docs/derivation.md).

Reference-time governor: the controller follows P(s) with s' = g held per hold, the jet's derivatives scaled by
g, g^2, g^3 (u_r's by g..g^3), g the largest value in [g_min, g_nom] with rho >= rho_min (the same criterion and
bisection as the generated governor) and g_nom = min(1.5, 1 + 0.1 (t - s)) to win the lost time back. Both on the
integral law with its defaults otherwise, 20 starts 0-0.4 m ahead (and any heading), resolved plant, 150 s.
Runtime API only: ``python studies/compare_governors.py``.
"""

from __future__ import annotations

import sys
import warnings

import numpy as np

from robofish import generated as G
from robofish.runtime import trajectories as trj
from robofish.runtime.backstepping import BacksteppingController, build_backstepping
from robofish.runtime.control import Controller
from robofish.runtime.estimator import StateEstimator
from robofish.runtime.experiments import transient_metrics
from robofish.runtime.loop import DivergenceLimits, simulate
from robofish.runtime.plants import make_plant
from robofish.runtime.scenario import InitialConditionSpec, random_initial_condition

# The transients are measured to the end: without the loop's eta and error-growth bounds (more than 2 sign
# changes of eta, or the error 1 m above its start, count as divergence there: docs/runtime.md), which would stop
# some of the runs from starts ahead.
TO_THE_END = DivergenceLimits(max_error_growth=float("inf"), max_eta_sign_changes=10**9)

P = G.DEFAULT_PARAMS


class TimeGoverned:
    """A controller wrapper that follows P(s) instead of P(t) (the loop's reference is ignored)."""

    def __init__(self, inner: BacksteppingController, traj: trj.Trajectory, g_max: float = 1.5,
                 k_rec: float = 0.1) -> None:
        self.inner, self.traj, self.g_max, self.k_rec = inner, traj, g_max, k_rec
        self.name, self.ref_at_estimate_time = inner.name + "+time_governor", False
        self._gov = G.reference_governor.clone().fast
        self.s = 0.0

    def reset(self) -> None:
        self.inner.reset()
        self.s = 0.0

    def internal_state(self) -> np.ndarray:
        return self.inner.internal_state()

    def _jet(self, s: float, g: float, lag: float) -> np.ndarray:
        r = self.traj.jet(s - lag * g)
        for b in (0, 4):
            r[b + 1 : b + 4] *= [g, g**2, g**3]
        r[8:11] *= [g, g**2, g**3]
        return r

    def _rho(self, x: np.ndarray, g: float, lag: float) -> float:
        return float(self._gov(x, self._jet(self.s, g, lag), self.inner.p, self.inner.k, G.DEFAULT_GOVERNOR)[3][0])

    def step(self, t: float, x_hat: np.ndarray, ref: np.ndarray, dt: float):
        lag = dt / 2 if t > 0 else 0.0
        rho_min, g_min = G.DEFAULT_GOVERNOR
        g_nom = min(self.g_max, max(0.0, 1 + self.k_rec * (t - self.s)))
        g = g_nom
        if self._rho(x_hat, g, lag) < rho_min:
            lo, hi = g_min, g_nom
            if self._rho(x_hat, lo, lag) >= rho_min:
                for _ in range(10):
                    mid = (lo + hi) / 2
                    lo, hi = (mid, hi) if self._rho(x_hat, mid, lag) >= rho_min else (lo, mid)
            g = lo
        r = self._jet(self.s, g, lag)
        self.s += g * dt
        return self.inner.step(t, x_hat, r, dt)


def main() -> int:
    warnings.simplefilter("ignore")
    print("| path | starts | governor | last > 5 cm, mean / max (s) | last saturated, max (s) | "
          "final error, max (cm) |\n|---|---|---|---|---|---|")
    for tname in ("line", "circle"):
        tr = trj.make(tname)
        for label, spec in (("0-0.4 m ahead, ±60°", InitialConditionSpec(along_min=0.0, along_max=0.4)),
                            ("-0.15-0.4 m, any heading",
                             InitialConditionSpec(along_min=-0.15, along_max=0.4, heading_deg=180))):
            for gov in ("none", "desired surge", "reference time"):
                rows = []
                for i in range(20):
                    inner, _ = build_backstepping("backstepping_integral", P, {"governor": gov == "desired surge"})
                    ctrl: Controller = TimeGoverned(inner, tr) if gov == "reference time" else inner
                    r = simulate(make_plant("resolved", P), ctrl, tr, random_initial_condition(tr, 100 + i, spec),
                                 150.0, 0.66,
                                 StateEstimator("beat_mean"), limits=TO_THE_END)
                    tm = transient_metrics(r, 0.05, float(G.DEFAULT_GOVERNOR[0]))
                    rows.append((tm["last_away"], tm["last_saturated"], r.metrics()["final_error"]))
                a = np.array(rows)
                print(f"| {tname} | {label} | {gov} | {a[:, 0].mean():.0f} / {a[:, 0].max():.0f} | {a[:, 1].max():.0f} "
                      f"| {100 * a[:, 2].max():.2f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
