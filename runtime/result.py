"""Result of one closed-loop run: numpy time series, the parameters used, outcome, and plots."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

# One unit convention for what a person reads (printouts, summary tables, CSV headers, figures): position
# errors in cm, times in s, tail angles in deg, each header naming its unit. Result's arrays and metrics()
# are SI (m, s, rad); the NPZ files say so per series (SERIES).
METRIC_DISPLAY: dict[str, tuple[str, str, float]] = {  # metrics() key -> (label, unit, factor from SI)
    "final_error": ("final error", "cm", 100.0),
    "rms_error": ("RMS error", "cm", 100.0),
    "max_error": ("max error", "cm", 100.0),
    "t_converge": ("t to converge", "s", 1.0),
}

_X = (["X", "Y", "psi", "V_cx", "V_cy", "omega_z"], ["m", "m", "rad", "m/s", "m/s", "rad/s"])
_REF = (["X_r", "X_r'", "X_r''", "X_r'''", "Y_r", "Y_r'", "Y_r''", "Y_r'''", "u_r", "u_r'", "u_r''"],
        ["m", "m/s", "m/s^2", "m/s^3", "m", "m/s", "m/s^2", "m/s^3", "1/s", "1/s^2", "1/s^3"])
# Time series of a Result: name -> (row labels, units per row, description); the NPZ files carry them as
# ``rows/<name>``, ``units/<name>`` and ``about/<name>`` (string arrays).
SERIES: dict[str, tuple[list[str], list[str], str]] = {
    "t": (["t"], ["s"], "controller update times"),
    "x": (*_X, "plant state at the update times"),
    "x_hat": (*_X, "state seen by the controller, per update"),
    "ref": (*_REF, "reference jet at the update times (u_r: path speed, d/dt of the path parameter)"),
    "tail": (["alpha_0", "alpha_a"], ["rad", "rad"], "tail bias and amplitude applied over each hold"),
    "u": (["u1", "u2"], ["-", "-"], "implementable inputs (eqs. 22-23)"),
    "v": (["v1", "v2"], ["-", "-"], "nominal inputs of the law (PI with outputs=tail: alpha_a, alpha_0 in rad)"),
    "saturated": (["saturated"], ["bool"], "the update was saturated (u != v)"),
    "ctrl_state": (["state"], ["-"], "controller state (lambda_1..4 [, xi_x, xi_y] or PI integrals), n + 1 columns"),
    "t_fine": (["t"], ["s"], "fine time grid (plant steps inside the holds)"),
    "x_fine": (*_X, "plant state on the fine grid"),
    "ref_fine": (["X_r", "Y_r"], ["m", "m"], "reference position on the fine grid"),
}


def series_labels() -> dict[str, np.ndarray]:
    """``rows/<name>``, ``units/<name>`` and ``about/<name>`` string arrays for the NPZ files (once per file)."""
    out = {}
    for name, (rows, units, about) in SERIES.items():
        out[f"rows/{name}"], out[f"units/{name}"], out[f"about/{name}"] = (np.array(rows), np.array(units),
                                                                           np.array(about))
    return out


def format_metrics(m: dict[str, float], band: float) -> str:
    """``metrics()`` in the display units, e.g. "final error 0.33 cm, RMS error 2.1 cm, max error 11 cm, t to
    converge (5 cm band) 14.2 s"."""
    out = []
    for key, (label, unit, factor) in METRIC_DISPLAY.items():
        v = m.get(key, float("nan"))
        if key == "t_converge":
            label = f"{label} ({band * 100:g} cm band)"
            text = "never (not settled within the band)" if v == float("inf") else f"{v:.4g} {unit}"
        else:
            text = f"{v * factor:.4g} {unit}"
        out.append(f"{label} {text}")
    return ", ".join(out)


@dataclass
class Result:
    """Time series of one run (SI units, angles in rad).

    Update times ``t`` (m): ``x`` plant state (6, m) and ``ref`` reference jet (11, m) at those times. Per
    controller update k (n = m - 1 for a complete run): ``x_hat`` state seen by the controller (6, n),
    ``tail`` (alpha_0, alpha_a) (2, n), ``u``/``v`` implementable/nominal inputs (2, n) (for the PI with
    ``outputs="tail"``, ``v`` is its nominal channel outputs (alpha_a, alpha_0) in rad), ``saturated`` (n,),
    ``ctrl_state`` lambda or PI integrals before the first and after each update (q, n + 1), ``diagnostics``
    the controller's scalar diagnostics per update (name -> (n,), e.g. ``eta``, ``rho``, ``g`` of backstepping), and
    ``step_s``, the wall time of each controller step measured by the loop (s).
    Fine grid (``t_fine``, ``x_fine`` (6, N), ``ref_fine`` (2, N)): plant states inside the hold periods.
    ``status`` is ``"ok"`` or ``"failed"`` (then ``fail_time`` s, None if unknown, and ``fail_cause``). A
    failed run holds only valid samples (loop.py): its last ``t``/``x`` column may be the last valid
    sub-step inside the failing hold, and its fine series end before ``fail_time``. ``config`` records the
    scenario, parameters and gains.
    """

    t: np.ndarray
    x: np.ndarray
    x_hat: np.ndarray
    ref: np.ndarray
    tail: np.ndarray
    u: np.ndarray
    v: np.ndarray
    saturated: np.ndarray
    ctrl_state: np.ndarray
    t_fine: np.ndarray
    x_fine: np.ndarray
    ref_fine: np.ndarray
    diagnostics: dict = field(default_factory=dict)
    status: str = "ok"
    fail_time: float | None = None
    fail_cause: str | None = None
    config: dict = field(default_factory=dict)
    wall_time: float = 0.0

    @property
    def ok(self) -> bool:
        return self.status == "ok"

    def position_error(self, fine: bool = True) -> np.ndarray:
        """|C - P_r| (m) on the fine grid (default) or at the controller updates."""
        if fine:
            return np.hypot(self.x_fine[0] - self.ref_fine[0], self.x_fine[1] - self.ref_fine[1])
        return np.hypot(self.x[0] - self.ref[0], self.x[1] - self.ref[4])

    def metrics(self, band: float = 0.05, t_final_window: float = 10.0) -> dict[str, float]:
        """final error (mean over the last ``t_final_window`` s), RMS error, time to converge within ``band``.

        Convergence time: first time after which the error stays below ``band`` m until the end, counted only
        if that leaves at least ``t_final_window`` s of settled run (else inf: not converged); nan for a
        failed run.
        """
        e = self.position_error()
        t = self.t_fine
        if not self.ok or e.size == 0:
            return {"final_error": float("nan"), "rms_error": float("nan"), "t_converge": float("nan"),
                    "max_error": float("nan")}
        final = float(np.mean(e[t >= t[-1] - t_final_window]))
        rms = float(np.sqrt(np.mean(e**2)))
        above = np.nonzero(e >= band)[0]
        if above.size == 0:
            tc = float(t[0])
        elif above[-1] == e.size - 1:
            tc = float("inf")
        else:
            tc = float(t[above[-1] + 1])
            if tc > t[-1] - t_final_window:
                tc = float("inf")
        return {"final_error": final, "rms_error": rms, "t_converge": tc, "max_error": float(e.max())}

    def arrays(self, prefix: str = "") -> dict[str, np.ndarray]:
        """All time series as a flat dict of arrays (for NPZ)."""
        names = ("t", "x", "x_hat", "ref", "tail", "u", "v", "saturated", "ctrl_state", "t_fine", "x_fine", "ref_fine")
        out = {prefix + n: np.asarray(getattr(self, n)) for n in names}
        out.update({f"{prefix}diagnostics/{k}": np.asarray(v) for k, v in self.diagnostics.items()})
        return out

    def plot(self, axes=None, title: str | None = None):
        """Path vs reference (equal aspect), position error (cm), tail angles (deg). Returns the figure.

        Without ``axes`` the figure comes from pyplot (for notebooks; not thread-safe); pass three axes of a
        ``matplotlib.figure.Figure`` to draw without pyplot."""
        if axes is None:
            import matplotlib.pyplot as plt

            fig, axes = plt.subplots(1, 3, figsize=(15, 4.5))
        else:
            fig = axes[0].figure
        ax = axes[0]
        ax.plot(self.ref_fine[0], self.ref_fine[1], "k--", lw=1, label="reference Pᵣ")
        ax.plot(self.x_fine[0], self.x_fine[1], lw=1.2, label="fish C")
        if self.x.shape[1]:
            ax.plot(self.x[0, 0], self.x[1, 0], "D", ms=6, label="start")
        if self.ref.shape[1]:
            ax.plot(self.ref[0, 0], self.ref[4, 0], "o", color="g", ms=6, label="path start Pᵣ(0)")
        xs = [a for a in (self.x_fine[0], self.ref_fine[0]) if a.size]
        ys = [a for a in (self.x_fine[1], self.ref_fine[1]) if a.size]
        if xs and ys:
            x0, x1 = min(float(a.min()) for a in xs), max(float(a.max()) for a in xs)
            y0, y1 = min(float(a.min()) for a in ys), max(float(a.max()) for a in ys)
            m = max(0.05 * max(x1 - x0, y1 - y0), 0.03)
            ax.set_xlim(x0 - m, x1 + m)
            ax.set_ylim(y0 - m, y1 + m)
        ax.set_aspect("equal", adjustable="box")
        ax.set_xlabel("X (m)")
        ax.set_ylabel("Y (m)")
        ax.legend(fontsize=8)
        axes[1].plot(self.t_fine, 100 * self.position_error())
        axes[1].set_xlabel("time t (s)")
        axes[1].set_ylabel("position error |C − Pᵣ| (cm)")
        axes[1].set_ylim(bottom=0)
        n = self.tail.shape[1]
        axes[2].step(self.t[:n], np.degrees(self.tail[0]), where="post", label="tail bias α₀")
        axes[2].step(self.t[:n], np.degrees(self.tail[1]), where="post", label="tail amplitude αₐ")
        axes[2].set_xlabel("time t (s)")
        axes[2].set_ylabel("tail angle (deg)")
        axes[2].legend(fontsize=8)
        status = "" if self.ok else f"  [FAILED at {self.fail_time:.1f} s: {self.fail_cause}]"
        fig.suptitle((title or self.config.get("title", "")) + status)
        fig.tight_layout()
        return fig
