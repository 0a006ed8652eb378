"""Compare the two integral-action candidates of the backstepping law (docs/derivation.md, "Law variant").

A ("integral", generated as controller_step_integral): integral states of the lateral and along-track errors
inside the errors the design stabilises, Z_e = psi_bar_e + phi + k_iy xi_y, E_x = X_e + k_ix xi_x.
B ("integral_channel", built here in memory from the derivation, not generated): integral backstepping on the
first stage, xi' = (Xbar_e, Zbar_e) with -k_i xi in the first-stage conditions.

Both run the same way on the study's plant (resolved, beat-mean estimate, hold = one beat), with the same gains
K (preset "sampled_data"), the reference at the estimate's time and the desired-surge governor; each candidate's
(k_ix, k_iy) is picked from the same grid by the same score. Printed: the grid's best per candidate, then both on
the study paths and on paths neither was tuned on, and the steady (X_e, Y_e, Z_e) that tells the offset's causes
apart. Build-time script (imports the derivation): ``python studies/compare_integral_candidates.py``.
"""

from __future__ import annotations

import itertools
import math
import sys
import warnings

import casadi as ca
import numpy as np

from robofish import generated as G
from robofish.derivation.codegen.functions import law_functions
from robofish.derivation.tracking import derive
from robofish.runtime import trajectories as trj
from robofish.runtime.backstepping import BacksteppingController
from robofish.runtime.estimator import StateEstimator
from robofish.runtime.loop import simulate
from robofish.runtime.plants import make_plant
from robofish.runtime.scenario import InitialConditionSpec, random_initial_condition

K = G.GAIN_PRESETS["sampled_data"]
P = G.DEFAULT_PARAMS


class ChannelIntegralController(BacksteppingController):
    """Candidate B: the in-memory CasADi controller_step_integral_channel, called through the CasADi VM."""

    def __init__(self, ki: np.ndarray) -> None:
        super().__init__(P, K, law="integral", ki=ki, ref_at_estimate_time=True, governor=G.DEFAULT_GOVERNOR)
        fn = law_functions(derive("consistent", "integral_channel"))["controller_step"].function
        self._vm = fn
        self.name = "integral_channel"

        def step(*args: np.ndarray | float) -> tuple[np.ndarray, ...]:
            return tuple(np.asarray(r.full()).ravel() for r in self._vm.call([ca.DM(a) for a in args]))

        self._step = step


def make(candidate: str, ki: np.ndarray) -> BacksteppingController:
    if candidate == "A":
        return BacksteppingController(P, K, law="integral", ki=ki, ref_at_estimate_time=True,
                                      governor=G.DEFAULT_GOVERNOR)
    return ChannelIntegralController(ki)


def sine(amp: float = 0.1, wavelength: float = 1.0, speed: float = 0.02) -> trj.Trajectory:
    """Y_r = amp sin(2 pi X_r / wavelength), X_r = speed t (a path with curvature of both signs)."""
    kx = 2 * math.pi / wavelength

    def xy(t: np.ndarray) -> np.ndarray:
        X, z = speed * t, np.zeros_like(t)
        w = kx * speed
        return np.array([[X, speed + z, z, z],
                         [amp * np.sin(w * t), amp * w * np.cos(w * t), -amp * w**2 * np.sin(w * t),
                          -amp * w**3 * np.cos(w * t)]])

    return trj.Trajectory("sine", xy, params={"amp": amp, "wavelength": wavelength, "speed": speed})


def trials(candidate: str, ki: np.ndarray, tr: trj.Trajectory, n: int, duration: float = 200.0) -> dict[str, float]:
    fe, t5, rms, ok = [], [], [], 0
    for i in range(n):
        x0 = random_initial_condition(tr, 2019 + i, InitialConditionSpec())
        r = simulate(make_plant("resolved", P), make(candidate, ki), tr, x0, duration, 0.66,
                     StateEstimator("beat_mean"))
        ok += r.ok
        if not r.ok:
            continue
        m = r.metrics()
        e = r.position_error()
        fe.append(m["final_error"])
        t5.append(m["t_converge"])
        rms.append(float(np.sqrt(np.mean(e[r.t_fine > duration / 2] ** 2))))
    nan = float("nan")
    return {"ok": ok, "n": n, "final_cm": 100 * float(np.mean(fe)) if fe else nan,
            "t5_s": float(np.mean(t5)) if t5 else nan,
            "rms_cm": 100 * float(np.mean(rms)) if rms else nan}


def score(res: dict[str, dict[str, float]]) -> float:
    """The tuning score of studies/tune_integral_gains.py: convergence times + 10 x final errors + 5 x RMS
    (sine, lemniscate)."""
    return (res["line"]["t5_s"] + res["circle"]["t5_s"] + 10 * (res["line"]["final_cm"] + res["circle"]["final_cm"])
            + 5 * (res["sine"]["rms_cm"] + res["lemniscate"]["rms_cm"]))


def steady_errors(candidate: str | None, ki: np.ndarray | None, tr: trj.Trajectory) -> tuple[float, float, float]:
    """Mean X_e, Y_e (cm) and Z_e of the paper's definition (rad) over the last 20 s, seen by the controller."""
    if candidate is None:
        ctrl = BacksteppingController(P, G.DEFAULT_GAINS)
    else:
        assert ki is not None, "a candidate needs its integral gains"
        ctrl = make(candidate, ki)
    x0 = random_initial_condition(tr, 2019, InitialConditionSpec())
    r = simulate(make_plant("resolved", P), ctrl, tr, x0, 300.0, 0.66, StateEstimator("beat_mean"))
    law = G.backstepping_law
    rows = []
    lag = 2 * math.pi / P[-1] / 2 if ctrl.ref_at_estimate_time else 0.0
    for j in np.nonzero(r.t[:-1] > r.t[-1] - 20)[0]:
        out = law(r.x_hat[:, j], np.zeros(4), tr.jet(r.t[j] - lag), P, G.DEFAULT_GAINS)
        rows.append((out.Xe, out.Ye, out.Ze))
    xe, ye, ze = np.mean(rows, axis=0)
    return 100 * xe, 100 * ye, ze


def main() -> int:
    warnings.simplefilter("ignore")
    tune_paths = {"line": (trj.line(), 4), "circle": (trj.circle(), 4), "sine": (sine(), 2),
                  "lemniscate": (trj.lemniscate(), 2)}
    grid = list(itertools.product((0.02, 0.05, 0.1, 0.2), (0.1, 0.23, 0.5, 1.0)))
    best = {}
    for cand in ("A", "B"):
        rows = []
        for k_ix, k_iy in grid:
            ki = G.make_integral_gains(k_ix=k_ix, k_iy=k_iy)
            res = {name: trials(cand, ki, tr, n) for name, (tr, n) in tune_paths.items()}
            if any(r["ok"] < r["n"] for r in res.values()):
                continue
            rows.append((score(res), k_ix, k_iy, res))
        rows.sort(key=lambda r: r[0])
        best[cand] = rows[0]
        print(f"candidate {cand}: best (k_ix, k_iy) = ({rows[0][1]}, {rows[0][2]}), score {rows[0][0]:.1f} "
              f"({len(rows)}/{len(grid)} grid points without a failed trial)")
    held_out = {
        "line (study)": trj.line(), "circle (study)": trj.circle(), "circle R 0.1 m": trj.circle(radius=0.1, rate=0.18),
        "circle R 0.5 m": trj.circle(radius=0.5, rate=0.04), "circle ccw": trj.circle(clockwise=False),
        "sine A 0.15 L 1.5": sine(0.15, 1.5), "lemniscate 0.4 m / 150 s": trj.lemniscate(size=0.4, period=150),
    }
    print("\n| path | candidate | ok | final error (cm) | t to 5 cm (s) | RMS, 2nd half (cm) |\n"
          "|---|---|---|---|---|---|")
    for name, tr in held_out.items():
        for cand in ("A", "B"):
            ki = G.make_integral_gains(k_ix=best[cand][1], k_iy=best[cand][2])
            r = trials(cand, ki, tr, 5)
            print(f"| {name} | {cand} | {r['ok']}/{r['n']} | {r['final_cm']:.3f} | {r['t5_s']:.1f} | "
                  f"{r['rms_cm']:.3f} |")
    print("\nSteady errors seen by the controller (circle, resolved plant, mean over the last 20 s of 300 s):\n")
    print("| controller | X_e (cm) | Y_e (cm) | Z_e, paper's definition (rad) |\n|---|---|---|---|")
    for label, which in (("paper's law, paper's gains", None), ("candidate A", "A"), ("candidate B", "B")):
        ki_which = None if which is None else G.make_integral_gains(k_ix=best[which][1], k_iy=best[which][2])
        xe, ye, ze = steady_errors(which, ki_which, trj.circle())
        print(f"| {label} | {xe:.3f} | {ye:.3f} | {ze:.4f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
