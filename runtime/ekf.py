"""Extended Kalman filter on the averaged model: the state the controller sees, from pose measurements only.

Prediction and update are the generated ``ekf_predict`` (one RK4 step of the averaged model, eqs. 2-13, with the
exact Jacobian of that step from the derivation: P' = F P F^T + diag(q) h) and ``ekf_update`` (pose measurement
z = [X, Y, psi], heading innovation wrapped, Joseph form). Between two measurements the filter predicts with
the command u the controller sent (the loop passes it through ``command``; the filter does not know about an
actuator delay or tighter limits), in steps of at most ``max_step``.

The averaged model describes the beat-mean motion; the resolved plant's pose sways about it within each beat
(the tail's recoil). That sway is not white, but with the measurements spread evenly over each beat it averages
out; it enters the filter as measurement noise: R = sigma_sensor^2 + sigma_sway^2. The defaults (``EKFSettings``)
are documented with their measurement in docs/robustness.md. The estimate describes the time of the last
measurement, the end of the hold (no half-beat lag: ``lag`` is 0).
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np

from robofish import generated as G

from .plants import Segment


@dataclass(frozen=True)
class EKFSettings:
    """Noise model of the filter (SI units, rad)."""

    # process noise densities (x^2 per s): chosen among six candidates on the circle (docs/robustness.md)
    q: tuple[float, ...] = (1e-6, 1e-6, 1e-5, 1e-4, 1e-4, 1e-2)
    # sigma of the intra-beat pose sway about the beat-mean motion (m, m, rad), measured on the resolved circle
    sway: tuple[float, float, float] = (3e-4, 3e-4, 0.02)
    p0: tuple[float, ...] = (1e-6, 1e-6, 1e-4, 1e-6, 1e-6, 1e-4)  # initial variances (x0 is known)
    max_step: float = 0.1  # s, longest prediction step


class EKFEstimator:
    """EKF (averaged model) fed by a ``sensing.PoseSensor``; ``delay`` holds of measurement delay."""

    mode = "ekf"
    DEFAULT_SAMPLES = 8  # pose measurements per hold when the sensor says "every sub-step"

    def __init__(self, p_model: np.ndarray, sensor, settings: EKFSettings = EKFSettings(), delay: int = 0) -> None:
        self.p = np.ascontiguousarray(p_model, dtype=float)
        self.sensor = sensor
        self.settings = settings
        self.delay = int(delay)
        self.q = np.array(settings.q, dtype=float)
        self.r = sensor.sigma**2 + np.array(settings.sway, dtype=float) ** 2
        self._predict = G.ekf_predict.clone().fast
        self._update = G.ekf_update.clone().fast
        self.u = np.zeros(2)
        self.nis: list[float] = []

    def reset(self, x0: np.ndarray, t0: float = 0.0) -> None:
        self.x = np.array(x0, dtype=float)
        self.P = np.diag(np.array(self.settings.p0, dtype=float))
        self.t = float(t0)
        self.u = np.zeros(2)
        self.nis = []
        self._queue = deque([(self.x.copy(), self.t)] * self.delay)
        self._x_hat, self._t_hat = self.x.copy(), self.t

    def command(self, u: np.ndarray) -> None:
        """The input (u1, u2) held over the coming hold."""
        self.u = np.array(u, dtype=float)

    def _predict_to(self, t: float) -> None:
        span = t - self.t
        if span <= 0:
            return
        n = max(1, int(np.ceil(span / self.settings.max_step - 1e-12)))
        h = np.float64(span / n)
        for _ in range(n):
            x, P, _F = self._predict(self.x, self.P.reshape(-1, order="F"), self.u, self.p, h, self.q)
            self.x, self.P = x.copy(), P.copy()
        self.t = t

    def update(self, seg: Segment) -> None:
        t_m, z_m = self.sensor.measure(seg)
        for j in range(t_m.size):
            self._predict_to(float(t_m[j]))
            x, P, _y, nis = self._update(self.x, self.P.reshape(-1, order="F"), z_m[:, j], self.r)
            self.x, self.P = x.copy(), P.copy()
            self.nis.append(float(nis[0]))
        self._queue.append((self.x.copy(), self.t))
        self._x_hat, self._t_hat = self._queue.popleft()

    def lag(self, plant, period: float) -> float:
        return 0.0

    def estimate_time(self) -> float:
        return self._t_hat

    def estimate(self) -> np.ndarray:
        return self._x_hat.copy()
