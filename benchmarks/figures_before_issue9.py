"""The study's figures as drawn before issue 9's figure work: a frozen copy of the figure code of
runtime/experiments.py at commit 4785685^ (tight_layout on every figure, legends at matplotlib's default "best"
place, one marker artist per trial start, matplotlib's default tick locators, PNG at Pillow's default
compression). ``bench_runtime.py`` draws these and the current figures from the same study in the same run, so
the figure ratio compares the same content against the code a user had before. Not used by the package.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from robofish.runtime import atomic
from robofish.runtime.experiments import COLORS, FIG_NAMES, _bounds, _error_matrix


def _save(path: Path, fig, dpi: int) -> Path:
    """atomic.save_figure as it was (savefig with matplotlib's and Pillow's defaults)."""
    return atomic._write_atomic(path, lambda fh: fig.savefig(fh, format="png", dpi=dpi))


def _error_figure(results: dict, tr: str, ctrls: list[str], bands: tuple[float, ...], n_trials: int, title: str):
    """Mean +- std of |C - P_r| (cm) over the successful trials of each controller, with every band reported."""
    from matplotlib.figure import Figure  # no pyplot: figures of studies in parallel threads do not share state

    fig = Figure(figsize=(8, 4.5))
    ax = fig.subplots()
    for ctrl in ctrls:
        rs = results[(tr, ctrl)]
        t, E = _error_matrix(rs)
        n_ok = E.shape[0]
        if n_ok == 0:
            ax.plot([], [], color=COLORS.get(ctrl), label=f"{ctrl}: all {len(rs)} trials failed")
            continue
        mu, sd = E.mean(axis=0), E.std(axis=0)
        failed = f", {len(rs) - n_ok} failed left out" if n_ok < len(rs) else ""
        ax.plot(t, mu * 100, color=COLORS.get(ctrl), label=f"{ctrl} mean ({n_ok} ok trials{failed})")
        ax.fill_between(t, (mu - sd) * 100, (mu + sd) * 100, color=COLORS.get(ctrl), alpha=0.2, label=f"{ctrl} ± std")
    for band, ls in zip(bands, (":", "-.", "--")):
        ax.axhline(band * 100, color="gray", ls=ls, lw=1, label=f"{band * 100:g} cm band")
    ax.set_xlabel("time t (s)")
    ax.set_ylabel("position error |C − Pᵣ| (cm)")
    ax.set_ylim(bottom=0)
    ax.set_title(f"{tr}: {title}, mean ± std over the successful trials (of {n_trials})")
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig



def _trajectory_figure(study, tr: str, ctrls: list[str]):
    """Paths of every trial per controller, equal aspect and the same limits in every panel; long, flat paths
    (the line) get one panel per row so that equal aspect stays readable. Symbols are Unicode, not mathtext
    (matplotlib's mathtext parser is not thread-safe; studies may be drawn in parallel threads)."""
    from matplotlib.figure import Figure

    runs = [r for k in ctrls for r in study.results[(tr, k)]]
    x0, x1, y0, y1 = _bounds(runs)
    wide = (x1 - x0) > 3 * (y1 - y0)
    ncol = 1 if wide or len(ctrls) == 1 else 2
    nrow = -(-len(ctrls) // ncol)
    w = 12.0 if ncol == 1 else 6.0
    h = max(1.2, 0.85 * w * (y1 - y0) / (x1 - x0)) + 1.0  # equal aspect (axes ~85 % of the width) + labels
    fig = Figure(figsize=(w * ncol, h * nrow))
    axes = fig.subplots(nrow, ncol, squeeze=False)
    for ax in axes.flat[len(ctrls):]:
        ax.set_visible(False)
    for ax, ctrl in zip(axes.flat, ctrls):
        rs = study.results[(tr, ctrl)]
        ref = max(rs, key=lambda r: r.t_fine.size)
        ax.plot(ref.ref_fine[0], ref.ref_fine[1], "k--", lw=1.5, label="reference Pᵣ")
        for i, r in enumerate(rs):
            ax.plot(r.x_fine[0], r.x_fine[1], lw=0.8, color=COLORS.get(ctrl), alpha=0.8 if r.ok else 0.3,
                    ls="-" if r.ok else ":", label="fish C (one line per trial)" if i == 0 else None)
            if r.x.shape[1]:
                ax.plot(r.x[0, 0], r.x[1, 0], "D", color="tab:purple", ms=5,
                        label="start of a trial" if i == 0 else None)
        if ref.ref.shape[1]:
            ax.plot(ref.ref[0, 0], ref.ref[4, 0], "o", color="g", ms=9, label="path start Pᵣ(0)")
        ok = sum(r.ok for r in rs)
        ax.set_title(f"{tr}: {ctrl} ({ok}/{len(rs)} ok" + (", failed dotted)" if ok < len(rs) else ")"))
        ax.set_xlabel("X (m)")
        ax.set_ylabel("Y (m)")
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_aspect("equal", adjustable="box")
        ax.legend(fontsize=7, loc="best", ncol=4 if wide else 1)
    fig.tight_layout()
    return fig


def _inputs_figure(study, tr: str, ctrls: list[str]):
    """The control inputs per controller (columns): alpha_0 and alpha_a (deg) of every trial against time, with
    the tail limits, and the share of trials saturated at each update (%)."""
    from matplotlib.figure import Figure

    from robofish.runtime.actuation import TailLimits

    fig = Figure(figsize=(4.2 * len(ctrls), 8))
    axes = fig.subplots(3, len(ctrls), squeeze=False, sharex=True, sharey="row")
    for j, ctrl in enumerate(ctrls):
        rs = [r for r in study.results[(tr, ctrl)] if r.tail.shape[1]]
        lim = TailLimits(**(rs[0].config.get("limits") or {})) if rs else TailLimits()
        for r in rs:
            t = r.t[: r.tail.shape[1]]
            for row in (0, 1):
                axes[row, j].step(t, np.degrees(r.tail[row]), where="post", lw=0.7, color=COLORS.get(ctrl), alpha=0.45)
        for y in (lim.alpha0_min_deg, lim.alpha0_max_deg):
            axes[0, j].axhline(y, color="gray", ls="--", lw=0.8)
        axes[1, j].axhline(lim.alpha_a_max_deg, color="gray", ls="--", lw=0.8)
        n = min((r.saturated.size for r in rs), default=0)
        share = float(np.mean([np.mean(r.saturated) for r in rs])) if rs and n else float("nan")
        if n:
            S = np.array([r.saturated[:n] for r in rs], dtype=float)
            axes[2, j].step(rs[0].t[:n], 100 * S.mean(axis=0), where="post", color=COLORS.get(ctrl), lw=1)
        axes[0, j].set_title(f"{tr}: {ctrl} ({len(rs)} trials)\nsaturated in {100 * share:.0f} % of the updates",
                             fontsize=9)
        axes[2, j].set_xlabel("time t (s)")
    axes[0, 0].set_ylabel("tail bias α₀ (deg)")
    axes[1, 0].set_ylabel("tail amplitude αₐ (deg)")
    axes[2, 0].set_ylabel("trials saturated (%)")
    axes[2, 0].set_ylim(-5, 105)
    axes[0, 0].plot([], [], color="gray", ls="--", lw=0.8, label="tail limits")
    axes[0, 0].legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    return fig


def figures(study, out: Path) -> list[Path]:
    written = []
    c = study.config
    for tr in c.trajectories:
        names = FIG_NAMES.get(tr, (f"fig_{tr}_trajectories.png", f"fig_{tr}_error.png", f"fig_{tr}_ahead_error.png",
                                   f"fig_{tr}_inputs.png"))
        ctrls = [k for k in c.controllers if (tr, k) in study.results]
        written.append(_save(out / names[0], _trajectory_figure(study, tr, ctrls), dpi=120))
        fig = _error_figure(study.results, tr, ctrls, (c.band, c.band2), c.n_trials, "position error")
        written.append(_save(out / names[1], fig, dpi=120))
        ahead = [k for k in c.ahead_controllers if (tr, k) in study.ahead]
        if ahead:
            fig = _error_figure(study.ahead, tr, ahead, (c.band, c.band2), c.ahead_trials,
                                "starts ahead, position error")
            written.append(_save(out / names[2], fig, dpi=120))
        written.append(_save(out / names[3], _inputs_figure(study, tr, ctrls), dpi=110))
    return written


