"""Imperfect sensing: noisy pose measurements, velocities from them, measurement delay, and the estimators that
turn them into the state the controller sees (the beat mean of ``estimator.py`` and the EKF of ``ekf.py``).

``PoseSensor`` measures the pose (X, Y, psi) ``samples_per_hold`` times per hold, evenly spaced with the last at
the hold's end (0: at every plant sub-step), with independent Gaussian noise (sigma ``position_noise`` m per
coordinate, ``heading_noise`` rad). ``SensedEstimator`` is the beat-mean estimator on those measurements:

* pose: the trapezoid mean over the window the plant's beat mean covers (the last beat; the hold on the
  averaged plant) of the measured poses, the window's left end being the last measurement before it;
* velocities: ``"true"``, the plant's own beat mean (V_cx, V_cy, omega_z relative to the water, as in the
  paper's loop), or ``"differentiated"``, from two consecutive pose means: the displacement over their time
  apart, rotated into the body frame at the mean heading of the two (a camera sees the motion over ground, so a
  current shows up in these velocities), and the heading change over the same time;
* ``delay``: the controller sees the estimate of ``delay`` holds ago (x0 before that); the controller is not told
  (``lag`` is the undelayed one).

With no noise, samples at every sub-step and true velocities it equals ``StateEstimator("beat_mean")`` up to
rounding (tests/test_robustness_perturbations.py).
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np

from .estimator import StateEstimator
from .perturbations import Perturbation
from .plants import Segment


class PoseSensor:
    """Noisy pose samples of a plant segment."""

    def __init__(self, position_noise: float, heading_noise: float, samples_per_hold: int,
                 rng: np.random.Generator) -> None:
        self.sigma = np.array([position_noise, position_noise, heading_noise], dtype=float)
        self.samples = int(samples_per_hold)
        self.rng = rng

    def noisy(self, pose: np.ndarray) -> np.ndarray:
        """``pose`` (3, m) plus the measurement noise."""
        if not self.sigma.any():
            return np.array(pose, dtype=float)
        return pose + self.sigma[:, None] * self.rng.standard_normal(pose.shape)

    def indices(self, n: int) -> np.ndarray:
        """Sub-step indices measured in a segment of ``n`` sub-steps (evenly spaced, the last one included)."""
        m = n if self.samples <= 0 else min(self.samples, n)
        return (np.arange(1, m + 1) * n) // m - 1

    def measure(self, seg: Segment) -> tuple[np.ndarray, np.ndarray]:
        """(times (m,), poses (3, m)) measured in ``seg``."""
        idx = self.indices(seg.x_sub.shape[1])
        return seg.t_sub[idx], self.noisy(seg.x_sub[:3, idx])


def _trapezoid_mean(t: np.ndarray, z: np.ndarray) -> np.ndarray:
    """Time mean of the samples z (k, m) at times t (m,) by the trapezoid rule over [t[0], t[-1]]."""
    dt = np.diff(t)
    return ((z[:, 1:] + z[:, :-1]) * dt).sum(axis=1) / (2 * (t[-1] - t[0]))


class SensedEstimator:
    """Beat-mean (or latest-sample) estimate from a ``PoseSensor``, velocities true or differentiated, delayed."""

    def __init__(self, mode: str, sensor: PoseSensor, velocity: str = "true", delay: int = 0) -> None:
        if mode not in ("beat_mean", "latest"):
            raise ValueError(f"sensed estimator mode must be 'beat_mean' or 'latest', got {mode!r}")
        self.mode = mode
        self.sensor = sensor
        self.velocity = velocity
        self.delay = int(delay)
        self._truth = StateEstimator(mode)  # the plant's own beat mean / sample: the "true" velocities
        self._queue: deque = deque()

    def reset(self, x0: np.ndarray, t0: float = 0.0) -> None:
        x0 = np.array(x0, dtype=float)
        self._truth.reset(x0, t0)
        self._x_hat, self._t_hat = x0, float(t0)
        self._last = (float(t0), self.sensor.noisy(x0[:3, None])[:, 0])  # last measurement (time, pose)
        self._prev_mean = (float(t0), x0[:3].copy())  # the previous pose estimate (for differentiation)
        self._queue = deque([(x0.copy(), float(t0))] * self.delay)

    def update(self, seg: Segment) -> None:
        self._truth.update(seg)
        t_m, z_m = self.sensor.measure(seg)
        if self.mode == "beat_mean":
            t_all = np.concatenate([[self._last[0]], t_m])
            z_all = np.concatenate([self._last[1][:, None], z_m], axis=1)
            start = seg.t_sub[-1] - 2 * (seg.t_sub[-1] - seg.mean_time())  # the window of the plant's beat mean
            eps = 1e-9 * max(1.0, abs(start))
            first = min(max(0, int(np.searchsorted(t_all, start + eps, side="right")) - 1), t_all.size - 2)
            pose, t_pose = _trapezoid_mean(t_all[first:], z_all[:, first:]), seg.mean_time()
        else:
            pose, t_pose = z_m[:, -1].copy(), float(t_m[-1])
        self._last = (float(t_m[-1]), z_m[:, -1].copy())
        x = self._truth.estimate()
        x[:3] = pose
        if self.velocity == "differentiated":
            t_prev, pose_prev = self._prev_mean
            dt = t_pose - t_prev
            if dt > 0:
                h = 0.5 * (pose[2] + pose_prev[2])
                dx, dy = (pose[0] - pose_prev[0]) / dt, (pose[1] - pose_prev[1]) / dt
                x[3] = math.cos(h) * dx + math.sin(h) * dy
                x[4] = -math.sin(h) * dx + math.cos(h) * dy
                x[5] = (pose[2] - pose_prev[2]) / dt
        self._prev_mean = (t_pose, pose.copy())
        self._queue.append((x, t_pose))
        self._x_hat, self._t_hat = self._queue.popleft()

    def lag(self, plant, period: float) -> float:
        return self._truth.lag(plant, period)

    def estimate_time(self) -> float:
        return self._t_hat

    def estimate(self) -> np.ndarray:
        return self._x_hat.copy()


def noise_rng(pert: Perturbation, seed: int) -> np.random.Generator:
    """The measurement-noise stream of a run: ``noise_seed``, or the scenario's seed (a stream independent of the
    initial-condition draw, which uses default_rng(seed))."""
    return np.random.default_rng([pert.noise_seed if pert.noise_seed >= 0 else seed, 0x5E75])


def make_estimator(mode: str, pert: Perturbation, seed: int, p_model: np.ndarray):
    """The estimator of a run: ``mode`` ("beat_mean", "latest" or "ekf") behind the sensing of ``pert``.

    Without sensing perturbations the paper's ``StateEstimator``; the EKF always works from pose measurements
    (8 per hold when ``samples_per_hold`` is 0) and estimates the velocities itself."""
    sensor = PoseSensor(pert.position_noise, math.radians(pert.heading_noise_deg), pert.samples_per_hold,
                        noise_rng(pert, seed))
    if mode == "ekf":
        from .ekf import EKFEstimator

        if sensor.samples <= 0:
            sensor.samples = EKFEstimator.DEFAULT_SAMPLES
        return EKFEstimator(p_model, sensor, delay=pert.sensor_delay)
    if not pert.senses:
        return StateEstimator(mode)
    return SensedEstimator(mode, sensor, pert.velocity, pert.sensor_delay)
