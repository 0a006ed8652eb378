"""The search behind the integral law's default gains (preset ``sampled_data``, docs/derivation.md).

Random gain sets around a start point (log-uniform factors) are kept when the sampled-data check passes with
margin (spectral radius of the one-hold map < 0.99, unsaturated steady state) on the line at 0.015, 0.02 and
0.03 m/s and on the paper's circle (resolved plant, beat-mean estimate, hold = one beat); the kept ones are scored
on the resolved plant: time to 5 cm (line, circle) + 10 x final error in cm (line, circle) + 5 x RMS error in cm
over the second half of 200 s (a sine path and the lemniscate). Prints the best sets. Runtime API only:
``python studies/tune_integral_gains.py [--n 300] [--seed 7] [--spread 0.9]`` (about 1 s per kept set).
"""

from __future__ import annotations

import argparse
import math
import sys
import warnings

import numpy as np

from robofish import generated as G
from robofish.runtime import trajectories as trj
from robofish.runtime.backstepping import BacksteppingController
from robofish.runtime.estimator import StateEstimator
from robofish.runtime.loop import simulate
from robofish.runtime.plants import make_plant
from robofish.runtime.sampled_data import spectral_radius
from robofish.runtime.scenario import InitialConditionSpec, random_initial_condition

P = G.DEFAULT_PARAMS
CHECK_PATHS = [trj.line(speed=s) for s in (0.015, 0.02, 0.03)] + [trj.circle()]
START = ({"K_Xe": 0.6, "K_1": 0.46, "K_Ze": 0.7, "K_2": 0.2, "k_ze1": 5.0, "k_ze2": 63.3}, {"k_ix": 0.05, "k_iy": 0.4})


def sine(amp: float = 0.1, wavelength: float = 1.0, speed: float = 0.02) -> trj.Trajectory:
    w = 2 * math.pi / wavelength * speed

    def xy(t: np.ndarray) -> np.ndarray:
        z = np.zeros_like(t)
        return np.array([[speed * t, speed + z, z, z],
                         [amp * np.sin(w * t), amp * w * np.cos(w * t), -amp * w**2 * np.sin(w * t),
                          -amp * w**3 * np.cos(w * t)]])

    return trj.Trajectory("sine", xy)


def controller(kg: dict, ki: dict) -> BacksteppingController:
    return BacksteppingController(P, G.make_gains(warn=False, **kg), law="integral", ki=G.make_integral_gains(**ki),
                                  ref_at_estimate_time=True, governor=G.DEFAULT_GOVERNOR)


def sampled_margins(kg: dict, ki: dict) -> list[float] | None:
    """Spectral radii on CHECK_PATHS, or None if a steady state is saturated / not found / the loop fails."""
    out = []
    for tr in CHECK_PATHS:
        try:
            m = spectral_radius(controller(kg, ki), tr, "resolved", settle=200.0)
        except ValueError:
            return None
        if m.saturated or not m.converged:
            return None
        out.append(m.spectral_radius)
    return out


def performance(kg: dict, ki: dict) -> dict[str, tuple[float, ...]] | None:
    """(final error cm, time to 5 cm s, RMS cm of the second half) per path, or None if a trial fails."""
    out = {}
    for name, tr, n in (("line", trj.line(), 4), ("circle", trj.circle(), 4), ("sine", sine(), 2),
                        ("lemniscate", trj.lemniscate(), 2)):
        rows = []
        for i in range(n):
            x0 = random_initial_condition(tr, 2019 + i, InitialConditionSpec())
            r = simulate(make_plant("resolved", P), controller(kg, ki), tr, x0, 200.0, 0.66,
                         StateEstimator("beat_mean"))
            if not r.ok:
                return None
            m, e = r.metrics(), r.position_error()
            rows.append((100 * m["final_error"], m["t_converge"],
                         100 * float(np.sqrt(np.mean(e[r.t_fine > 100] ** 2)))))
        out[name] = tuple(float(v) for v in np.mean(rows, axis=0))
    return out


def score(pf: dict) -> float:
    return (pf["line"][1] + pf["circle"][1] + 10 * (pf["line"][0] + pf["circle"][0])
            + 5 * (pf["sine"][2] + pf["lemniscate"][2]))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--n", type=int, default=300, help="random sets")
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--spread", type=float, default=0.9, help="log-uniform factor range exp(+-spread)")
    args = ap.parse_args(argv)
    warnings.simplefilter("ignore")
    rng = np.random.default_rng(args.seed)
    cands = [START, ({k: float(v) for k, v in zip(G.GAIN_NAMES, G.GAIN_PRESETS["sampled_data"]) if k in START[0]},
                     {"k_ix": float(G.DEFAULT_INTEGRAL_GAINS[0]), "k_iy": float(G.DEFAULT_INTEGRAL_GAINS[1])})]
    for _ in range(args.n):
        cands.append(({k: v * float(np.exp(rng.uniform(-args.spread, args.spread))) for k, v in START[0].items()},
                      {k: v * float(np.exp(rng.uniform(-args.spread, args.spread))) for k, v in START[1].items()}))
    rows = []
    for kg, ki in cands:
        rr = sampled_margins(kg, ki)
        if rr is None or max(rr) >= 0.99:
            continue
        pf = performance(kg, ki)
        if pf is not None:
            rows.append((score(pf), rr, kg, ki, pf))
    rows.sort(key=lambda r: r[0])
    print(f"{len(rows)} of {len(cands)} sets pass the sampled-data check with margin (first two: the paper's start "
          f"and the current preset)")
    for sc, rr, kg, ki, pf in rows[:10]:
        print(f"score {sc:.1f}  radii {np.round(rr, 3).tolist()}  K {({k: round(v, 3) for k, v in kg.items()})}  "
              f"ki {({k: round(v, 3) for k, v in ki.items()})}  "
              f"{({k: tuple(round(x, 2) for x in v) for k, v in pf.items()})}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
