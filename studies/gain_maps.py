"""The sampled-data gain maps of docs/derivation.md (``make gain-map``): spectral radius of the one-hold map,
max over the line and the paper's circle (resolved plant, beat-mean estimate, hold = one beat), over two gains
with the others fixed. Writes docs/figures/gain_map_*.png and prints the grid minima. Runtime API only."""

from __future__ import annotations

import argparse
import sys
import time
import warnings
from pathlib import Path

import numpy as np

from robofish import generated as G
from robofish.runtime.sampled_data import gain_map, plot_gain_map

PAPER = dict(zip(G.GAIN_NAMES, G.DEFAULT_GAINS))
REC = dict(zip(G.GAIN_NAMES, G.GAIN_PRESETS["sampled_data"]))
# (file, controller, options, x gain, x range, y gain, y range, title, markers)
_Map = tuple[str, str, dict, str, tuple[float, float], str, tuple[float, float], str, dict[str, tuple[float, float]]]
MAPS: tuple[_Map, ...] = (
    ("gain_map_paper_K2_KZe.png", "backstepping", {}, "K_Ze", (0.2, 1.3), "K_2", (0.05, 0.8),
     "paper's law, other gains as in the paper",
     {"paper's gains": (PAPER["K_Ze"], PAPER["K_2"]), "K_2 = 0.37 (chatters)": (0.7, 0.37),
      "K_2 = 0.6 (chatters)": (0.7, 0.6)}),
    ("gain_map_paper_K1_KXe.png", "backstepping", {}, "K_Xe", (0.1, 1.2), "K_1", (0.05, 1.0),
     "paper's law, other gains as in the paper", {"paper's gains": (PAPER["K_Xe"], PAPER["K_1"])}),
    ("gain_map_integral_K2_KZe.png", "backstepping_integral", {}, "K_Ze", (0.2, 1.3), "K_2", (0.05, 0.8),
     "integral law, other gains: preset sampled_data", {"sampled_data preset": (REC["K_Ze"], REC["K_2"])}),
    ("gain_map_integral_K1_KXe.png", "backstepping_integral", {}, "K_Xe", (0.1, 1.2), "K_1", (0.05, 1.0),
     "integral law, other gains: preset sampled_data", {"sampled_data preset": (REC["K_Xe"], REC["K_1"])}),
)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", type=Path, default=Path("docs/figures"))
    ap.add_argument("-n", type=int, default=14, help="grid points per axis")
    args = ap.parse_args(argv)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    warnings.simplefilter("ignore")
    args.out.mkdir(parents=True, exist_ok=True)
    for fname, ctrl, opts, xg, xr, yg, yr, title, markers in MAPS:
        t0 = time.perf_counter()
        xs, ys = np.linspace(*xr, args.n), np.linspace(*yr, args.n)
        rho = gain_map(ctrl, xg, xs, yg, ys, opts)
        fig = plot_gain_map(rho, xg, xs, yg, ys, f"{title}: sampled-data map", markers)
        fig.savefig(args.out / fname, dpi=110)
        plt.close(fig)
        ok = np.isfinite(rho)
        stable_cond = ok & (rho < 1) & (np.outer(ys, xs) > 0.25)
        print(f"{fname}: {ok.sum()}/{rho.size} points with an unsaturated steady state, {int((rho[ok] < 1).sum())} "
              f"sampled-data stable, {int(stable_cond.sum())} of them also meet {xg} {yg} > 1/4 "
              f"({time.perf_counter() - t0:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
