"""Result of one closed-loop run: numpy time series, the parameters used, outcome, and plots."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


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
        """Path vs reference, position error, tail parameters. Returns the matplotlib figure."""
        if axes is None:
            import matplotlib.pyplot as plt

            fig, axes = plt.subplots(1, 3, figsize=(15, 4.5))
        else:
            fig = axes[0].figure
        ax = axes[0]
        ax.plot(self.ref_fine[0], self.ref_fine[1], "k--", lw=1, label="reference")
        ax.plot(self.x_fine[0], self.x_fine[1], lw=1.2, label="fish")
        ax.plot(self.x[0, 0], self.x[1, 0], "D", ms=6, label="start")
        ax.plot(self.ref[0, 0], self.ref[4, 0], "o", color="g", ms=6, label="path start")
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("X (m)")
        ax.set_ylabel("Y (m)")
        ax.legend(fontsize=8)
        axes[1].plot(self.t_fine, self.position_error())
        axes[1].set_xlabel("t (s)")
        axes[1].set_ylabel("|position error| (m)")
        axes[2].step(self.t[: self.tail.shape[1]], np.degrees(self.tail[0]), where="post", label="alpha_0")
        axes[2].step(self.t[: self.tail.shape[1]], np.degrees(self.tail[1]), where="post", label="alpha_a")
        axes[2].set_xlabel("t (s)")
        axes[2].set_ylabel("deg")
        axes[2].legend(fontsize=8)
        status = "" if self.ok else f"  [FAILED at {self.fail_time:.1f} s: {self.fail_cause}]"
        fig.suptitle((title or self.config.get("title", "")) + status)
        fig.tight_layout()
        return fig
