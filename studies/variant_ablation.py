"""What each part of the integral variant buys (docs/derivation.md, "Law variant"): the study's paths and trials
(resolved plant, 10 seeded trials, 150 s) for the paper's law and the variant with one part switched at a time.

Parts: the integral law itself, the reference at the estimate's time (``ref_at_estimate_time``: the beat-mean
estimate describes the middle of the last beat), the gain preset (paper vs sampled_data) and the desired-surge
governor, plus the same from starts ahead of the reference at any heading. Uses the public Scenario API only:
``python studies/variant_ablation.py``.
"""

from __future__ import annotations

import sys
import warnings
from typing import Any

import numpy as np

from robofish.runtime.experiments import transient_metrics
from robofish.runtime.loop import DivergenceLimits
from robofish.runtime.scenario import Scenario

# The transients are measured to the end: without the loop's eta and error-growth bounds (more than 2 sign
# changes of eta, or the error 1 m above its start, count as divergence there: docs/runtime.md), which would stop
# some of the runs from starts ahead.
TO_THE_END = DivergenceLimits(max_error_growth=float("inf"), max_eta_sign_changes=10**9)

AHEAD = {"along_min": 0.0, "along_max": 0.4, "lateral": 0.15, "heading_deg": 180.0}
ROWS: tuple[tuple[str, str, dict[str, Any]], ...] = (
    ("paper's law (as published)", "backstepping", {}),
    ("paper's law + ref at estimate time", "backstepping", {"ref_at_estimate_time": True}),
    ("integral law, paper's gains, ref at update time, no governor", "backstepping_integral",
     {"preset": "paper", "ref_at_estimate_time": False, "governor": False}),
    ("integral law, paper's gains, ref at estimate time, no governor", "backstepping_integral",
     {"preset": "paper", "governor": False}),
    ("integral law, sampled_data gains, no governor", "backstepping_integral", {"governor": False}),
    ("integral law (default: sampled_data gains, governor, ref at estimate time)", "backstepping_integral", {}),
)


def run(controller: str, options: dict, traj: str, initial: dict | None, n: int = 10) -> dict[str, float]:
    fe, tc, away, sat = [], [], [], []
    for i in range(n):
        r = Scenario(trajectory=traj, controller=controller, gains=dict(options), duration=150.0, seed=2019 + i,
                     initial=dict(initial or {})).run(divergence=TO_THE_END)
        if not r.ok:
            return {"ok": False}
        m = r.metrics()
        tm = transient_metrics(r, 0.05, 0.4)
        fe.append(m["final_error"])
        tc.append(m["t_converge"])
        away.append(tm["last_away"])
        sat.append(tm["last_saturated"])
    return {"ok": True, "final_cm": 100 * np.mean(fe), "t5": np.mean(tc), "away_max": np.max(away),
            "sat_max": np.max(sat)}


def main() -> int:
    warnings.simplefilter("ignore")
    print("| variant | line: final (cm), t to 5 cm (s) | circle: final (cm), t to 5 cm (s) | ahead, line: last away / "
          "last saturated, max (s) | ahead, circle: the same |\n|---|---|---|---|---|")
    for label, ctrl, opt in ROWS:
        cells = []
        for traj in ("line", "circle"):
            r = run(ctrl, opt, traj, None)
            cells.append("failed" if not r["ok"] else f"{r['final_cm']:.3f}, {r['t5']:.1f}")
        for traj in ("line", "circle"):
            r = run(ctrl, opt, traj, AHEAD)
            cells.append("failed" if not r["ok"] else f"{r['away_max']:.0f} / {r['sat_max']:.0f}")
        print(f"| {label} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
