"""Built-in reports of a sweep folder (``robofish sweep --report FOLDER.parquet``).

* Basin of attraction (when two ``start.*`` axes vary): each start coloured converged (``t_converge``, the time
  after which the error stays within 5 cm, at most half the duration), slow (ran to the end but converged later
  or never) or diverged (failed); a panel per value of the other categorical axes (controller, trajectory);
  with several seeds per start the worst outcome is drawn.
* Gain map (when two ``gains.*`` axes vary): the mean final error over the seeds (log colour; failed: black x),
  with the continuous-time gain conditions of the derivation (``robofish.generated.GAIN_CONDITIONS``, the
  zero level of each that changes sign over the plane, dashed) and, for the backstepping controllers on the
  line or the circle, the sampled-data stability boundary (spectral radius 1 of the one-hold map,
  ``sampled_data.gain_map`` on a coarse grid, solid): the binding one (docs/derivation.md).
* Best gains: the gain points with every trial successful, sorted by mean final error (to 0.1 mm), then RMS
  error (top ``top``).

Written into ``out`` (default: ``<folder>_report`` beside the sweep): ``report.md`` and the figures.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np

from robofish import generated as G

from . import atomic
from .scenario import resolve_controller
from .sweep_design import SweepDesign
from .sweep_engine import read_manifest, read_rows

CLASSES = ("converged", "slow", "diverged")
CLASS_COLORS = {"converged": "tab:green", "slow": "tab:orange", "diverged": "tab:red"}


def _columns(table) -> dict[str, np.ndarray]:
    return {name: np.array(table.column(name).to_pylist(), dtype=object) for name in table.column_names}


def _facets(cols: dict, design: SweepDesign, skip: set[str]) -> list[tuple[dict, np.ndarray]]:
    """(facet values, row mask) for every combination of the varying non-plotted categorical axes."""
    keys = [k for k in design.axes() if k not in skip and k != "seed" and len(set(cols[k].tolist())) > 1
            and not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in cols[k])]
    if not keys:
        return [({}, np.ones(len(cols["trial"]), dtype=bool))]
    combos = dict.fromkeys(zip(*(cols[k].tolist() for k in keys)))
    return [(dict(zip(keys, c)), np.all([cols[k] == v for k, v in zip(keys, c)], axis=0)) for c in combos]


def _base_value(design: SweepDesign, key: str, facet: dict, default=None):
    if key in facet:
        return facet[key]
    return design.base.get(key, default)


def outcome(cols: dict, duration: float) -> np.ndarray:
    """converged / slow / diverged per row."""
    ok = cols["ok"].astype(bool)
    tc = cols["t_converge"].astype(float)
    return np.where(~ok, "diverged", np.where(np.isfinite(tc) & (tc <= duration / 2), "converged", "slow"))


def basin_figure(cols: dict, design: SweepDesign, axes: tuple[str, str], duration: float):
    from matplotlib.figure import Figure

    cls = outcome(cols, duration)
    facets = _facets(cols, design, set(axes))
    fig = Figure(figsize=(5.5 * len(facets), 4.8))
    panels = fig.subplots(1, len(facets), squeeze=False)[0]
    worst = {c: i for i, c in enumerate(CLASSES)}
    for ax, (facet, mask) in zip(panels, facets):
        pts: dict = {}
        for x, y, c in zip(cols[axes[0]][mask], cols[axes[1]][mask], cls[mask]):
            key = (float(x), float(y))
            pts[key] = max(pts.get(key, c), c, key=lambda s: worst[s])
        for c in CLASSES:
            xy = np.array([k for k, v in pts.items() if v == c]).reshape(-1, 2)
            ax.scatter(xy[:, 0], xy[:, 1], s=30, marker="s", color=CLASS_COLORS[c], label=f"{c} ({len(xy)})")
        ax.set_xlabel(axes[0])
        ax.set_ylabel(axes[1])
        ax.set_title(", ".join(f"{k} = {v}" for k, v in facet.items()) or "all trials", fontsize=9)
        ax.legend(fontsize=7, loc="best")
    fig.suptitle(f"basin of attraction: converged within 5 cm by t = {duration / 2:g} s / slow / diverged")
    fig.tight_layout()
    return fig


def _gain_vector(design: SweepDesign, facet: dict) -> tuple[str, dict]:
    label = _base_value(design, "controller", facet, "backstepping")
    kind, preset = resolve_controller(label)
    opts = {**preset, **design.base.get("gains", {})}
    return label, opts


def _conditions(label: str, opts: dict, gx: str, gy: str, xs: np.ndarray,
                ys: np.ndarray) -> list[tuple[str, np.ndarray]]:
    """(text, value on the mesh) of the continuous-time conditions that change sign over the plane."""
    kind, _ = resolve_controller(label)
    if not kind.startswith("backstepping"):
        return []
    preset = opts.get("preset", "sampled_data" if kind == "backstepping_integral" else "paper")
    base = {n: float(v) for n, v in opts.items() if n in G.GAIN_NAMES}
    k0 = G.make_gains(warn=False, preset=preset, **base)
    X, Y = np.meshgrid(xs, ys)
    ix, iy = G.GAIN_NAMES.index(gx), G.GAIN_NAMES.index(gy)
    out = []
    for text, _why, fn in G.GAIN_CONDITIONS:
        val = np.empty_like(X)
        for i in np.ndindex(X.shape):
            k = k0.copy()
            k[ix], k[iy] = X[i], Y[i]
            val[i] = fn(k)
        if val.min() < 0 < val.max():
            out.append((text, val))
    return out


def gain_map_figure(cols: dict, design: SweepDesign, gains: tuple[str, str], sampled_grid: int = 7):
    """Final error over two gains per facet, with the continuous conditions and the sampled-data boundary."""
    from matplotlib.colors import LogNorm
    from matplotlib.figure import Figure

    from .sampled_data import gain_map

    gx, gy = (g.removeprefix("gains.") for g in gains)
    facets = _facets(cols, design, set(gains))
    fig = Figure(figsize=(6.5 * len(facets), 5.2))
    panels = fig.subplots(1, len(facets), squeeze=False)[0]
    notes = []
    for ax, (facet, mask) in zip(panels, facets):
        x = cols[gains[0]][mask].astype(float)
        y = cols[gains[1]][mask].astype(float)
        ok = cols["ok"][mask].astype(bool)
        fe = cols["final_error"][mask].astype(float)
        pts: dict = {}
        for xi, yi, oi, fi in zip(x, y, ok, fe):
            pts.setdefault((xi, yi), []).append(fi if oi else np.nan)
        keys = np.array(list(pts))
        mean = np.array([np.mean(v) for v in pts.values()])  # NaN if any trial of the point failed
        good = np.isfinite(mean)
        norm = LogNorm(vmin=max(1e-3, 100 * mean[good].min()) if good.any() else 1e-3,
                       vmax=max(1e-2, 100 * mean[good].max()) if good.any() else 1.0)
        ux, uy = np.unique(keys[:, 0]), np.unique(keys[:, 1])
        if len(keys) == ux.size * uy.size and ux.size > 1 and uy.size > 1:  # a full grid: cells
            cells = np.full((uy.size, ux.size), np.nan)
            for (xi, yi), m in zip(keys, mean):
                cells[np.searchsorted(uy, yi), np.searchsorted(ux, xi)] = 100 * m
            sc = ax.pcolormesh(ux, uy, np.ma.masked_invalid(cells), shading="nearest", cmap="viridis", norm=norm)
        else:
            sc = ax.scatter(keys[good, 0], keys[good, 1], c=100 * mean[good], cmap="viridis", marker="s", s=60,
                            norm=norm)
        if (~good).any():
            ax.scatter(keys[~good, 0], keys[~good, 1], marker="x", color="k", s=40, label="a trial failed")
        fig.colorbar(sc, ax=ax, label="mean final error (cm)")
        xs = np.linspace(x.min(), x.max(), 60)
        ys = np.linspace(y.min(), y.max(), 60)
        label, opts = _gain_vector(design, facet)
        for text, val in _conditions(label, opts, gx, gy, xs, ys):
            ax.contour(xs, ys, val, levels=[0.0], colors="k", linestyles="--", linewidths=1)
            ax.plot([], [], "k--", label=f"{text} (continuous-time)")
        traj = _base_value(design, "trajectory", facet, "line")
        kind, _ = resolve_controller(label)
        if sampled_grid and kind.startswith("backstepping") and traj in ("line", "circle"):
            sx = np.linspace(x.min(), x.max(), sampled_grid)
            sy = np.linspace(y.min(), y.max(), sampled_grid)
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                rho = gain_map(kind, gx, sx, gy, sy, options={k: v for k, v in opts.items()}, paths=(traj,))
            if np.isfinite(rho).sum() > 3 and np.nanmin(rho) < 1 < np.nanmax(rho):
                ax.contour(sx, sy, np.ma.masked_invalid(rho), levels=[1.0], colors="tab:red", linewidths=1.5)
            ax.plot([], [], "-", color="tab:red", label="spectral radius 1 (sampled-data boundary)")
            notes.append(f"{label}/{traj}: sampled-data spectral radius on a {sampled_grid}x{sampled_grid} grid: "
                         f"min {np.nanmin(rho) if np.isfinite(rho).any() else float('nan'):.3f}, "
                         f"max {np.nanmax(rho) if np.isfinite(rho).any() else float('nan'):.3f}, stable (< 1) at "
                         f"{int(np.sum(rho < 1))} of {rho.size} points")
        ax.set_xlabel(gx)
        ax.set_ylabel(gy)
        ax.set_title(", ".join(f"{k} = {v}" for k, v in facet.items()) or f"{label} / {traj}", fontsize=9)
        ax.legend(fontsize=7, loc="upper right")
    fig.suptitle("gain map: mean final error over the seeds; stability conditions")
    fig.tight_layout()
    return fig, notes


def best_gains(cols: dict, design: SweepDesign, top: int = 10) -> list[dict]:
    """Gain points (with the categorical axes) whose trials all succeeded, by mean final error."""
    gain_axes = [k for k in design.axes() if k.startswith("gains.")]
    if not gain_axes:
        return []
    cat = [k for k in design.axes() if k not in gain_axes and k != "seed"
           and not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in cols[k])]
    keys = list(zip(*(cols[k].tolist() for k in cat + gain_axes)))
    groups: dict = {}
    for i, k in enumerate(keys):
        groups.setdefault(k, []).append(i)
    out = []
    for k, idx in groups.items():
        ok = cols["ok"][idx].astype(bool)
        if not ok.all():
            continue
        tc = cols["t_converge"][idx].astype(float)
        out.append({**dict(zip(cat + gain_axes, k)), "trials": len(idx),
                    "final_error": float(np.mean(cols["final_error"][idx].astype(float))),
                    "rms_error": float(np.mean(cols["rms_error"][idx].astype(float))),
                    "t_converge": float(np.mean(tc)) if np.all(np.isfinite(tc)) else float("inf")})
    out.sort(key=lambda r: (round(r["final_error"], 4), r["rms_error"]))  # final error to 0.1 mm, then RMS
    return out[:top]


def _table_md(rows: list[dict]) -> list[str]:
    if not rows:
        return ["(no gain point with every trial successful)"]
    keys = list(rows[0])
    lines = ["| " + " | ".join(keys) + " |", "|" + "---|" * len(keys)]
    for r in rows:
        cells = []
        for k in keys:
            v = r[k]
            if k in ("final_error", "rms_error"):
                cells.append(f"{100 * v:.3g} cm")
            elif isinstance(v, float):
                cells.append(f"{v:.4g}")
            else:
                cells.append(str(v))
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def write_report(folder: str | Path, out: str | Path | None = None, sampled_grid: int = 7, top: int = 10) -> list[Path]:
    """Write report.md and the figures the sweep's axes allow; returns the paths written."""
    folder = Path(folder)
    table = read_rows(folder)
    man = read_manifest(folder)
    design = SweepDesign.from_dict(man["design"])
    out = Path(out) if out is not None else folder.with_name(folder.name.removesuffix(".parquet") + "_report")
    out.mkdir(parents=True, exist_ok=True)
    cols = _columns(table)
    n, n_ok = len(cols["trial"]), int(cols["ok"].astype(bool).sum())
    duration = float(design.base.get("duration", 120.0))
    lines = [f"# Sweep report: {folder.name}", "", f"{n} of {man['n_trials']} trials written, {n_ok} ran to the end "
             f"({n - n_ok} failed). Axes: {', '.join(design.axes()) or '(none)'}.", ""]
    written = []
    varying = [k for k in design.axes() if k in cols and len(set(cols[k].tolist())) > 1]
    starts = [k for k in ("start.lateral", "start.heading_deg", "start.along") if k in varying]
    if len(starts) >= 2:
        pair = (starts[0], starts[1])
        fig = basin_figure(cols, design, pair, duration)
        written.append(atomic.save_figure(out / "basin.png", fig, dpi=110))
        cls = outcome(cols, duration)
        counts = {c: int(np.sum(cls == c)) for c in CLASSES}
        lines += ["## Basin of attraction", "", "![basin](basin.png)", "",
                  f"Over {pair[0]} x {pair[1]}: " + ", ".join(f"{v} {k}" for k, v in counts.items()) + ".", ""]
    gains = [k for k in varying if k.startswith("gains.") and k.removeprefix("gains.") in G.GAIN_NAMES]
    if len(gains) >= 2:
        fig, notes = gain_map_figure(cols, design, (gains[0], gains[1]), sampled_grid)
        written.append(atomic.save_figure(out / "gain_map.png", fig, dpi=110))
        lines += ["## Gain map", "", "![gain map](gain_map.png)", "", *[f"- {s}" for s in notes], ""]
    best = best_gains(cols, design, top)
    if best or any(k.startswith("gains.") for k in design.axes()):
        lines += ["## Best gains", "", *_table_md(best), ""]
    fails = [c for c, ok in zip(cols["fail_cause"], cols["ok"]) if not ok]
    if fails:
        causes: dict = {}
        for c in fails:
            head = str(c).split(":")[0] + (":" + str(c).split(":")[1] if str(c).count(":") else "")
            causes[head] = causes.get(head, 0) + 1
        lines += ["## Failures by cause", "",
                  *[f"- {v} x {k}" for k, v in sorted(causes.items(), key=lambda kv: -kv[1])], ""]
    written.insert(0, atomic.write_text(out / "report.md", "\n".join(lines) + "\n"))
    return written

