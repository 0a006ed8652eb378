"""Sampled-data gain check: the spectral radius of the one-hold map of the closed loop about its steady motion.

The continuous-time conditions (``robofish.generated.check_gains``, derived from eqs. 45/60) assume the law
acts continuously on the averaged model. The loop that runs holds the tail parameters for t_s (one beat),
sees a beat-mean estimate and drives the tail-beat-resolved plant. Its one-hold map

    z_k = (x_k, x_hat_k, lambda_k[, xi_k])  ->  z_{k+1}

(plant state at the update, the estimate the controller sees, the controller state) is built here from the
generated functions only: the controller step (``controller_step[_integral]``, with the reference governor if
the controller has one) and the plant over one hold (``resolved_beat_sensitivity``: exact variational RK4, or
``averaged_rk4``). On the line and the circle the reference at t + T is a rigid motion of the reference at t,
so in the frame that follows the reference (``PathSymmetry``) the map is autonomous; its steady motion is a
fixed point z*. The loop is locally asymptotically stable about that motion iff the spectral radius of the
map's Jacobian M (from ``controller_step[_integral]_jacobian`` and the beat sensitivities, chain rule) is < 1;
an eigenvalue near -1 is the beat-to-beat alternation of alpha_0 ("chattering").

Units: SI, angles in rad. ``spectral_radius(...)`` is the entry point; ``gain_map(...)`` scans two gains.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robofish import generated as G

from . import trajectories as trj
from .backstepping import BacksteppingController
from .estimator import StateEstimator
from .loop import simulate
from .plants import AveragedPlant, ResolvedPlant, make_plant

PLANTS = ("resolved", "averaged")


@dataclass(frozen=True)
class PathSymmetry:
    """The rigid motion that carries the reference at t onto the reference at t + tau.

    A rotation by ``rate * tau`` (rad, counter-clockwise positive) about ``center`` (m); ``rate = 0`` means a
    translation by ``velocity * tau`` (m/s).
    """

    rate: float
    center: tuple[float, float] = (0.0, 0.0)
    velocity: tuple[float, float] = (0.0, 0.0)

    def shift(self, x: np.ndarray, tau: float) -> np.ndarray:
        """The pose part of the state (X, Y, psi; velocities are body-frame) moved by the motion over ``tau``."""
        out = np.array(x, dtype=float)
        if self.rate == 0.0:
            out[0] += self.velocity[0] * tau
            out[1] += self.velocity[1] * tau
            return out
        th = self.rate * tau
        c, s = math.cos(th), math.sin(th)
        dx, dy = x[0] - self.center[0], x[1] - self.center[1]
        out[0] = self.center[0] + c * dx - s * dy
        out[1] = self.center[1] + s * dx + c * dy
        out[2] = x[2] + th
        return out

    def shift_jacobian(self, tau: float) -> np.ndarray:
        """d shift(x, tau) / d x (6 x 6)."""
        j = np.eye(6)
        if self.rate != 0.0:
            th = self.rate * tau
            j[:2, :2] = [[math.cos(th), -math.sin(th)], [math.sin(th), math.cos(th)]]
        return j


def path_symmetry(traj: trj.Trajectory) -> PathSymmetry:
    """The symmetry of the built-in ``line`` and ``circle`` (ValueError for other paths)."""
    prm = traj.params
    if traj.name == "line":
        s, h = prm["speed"], prm["heading"]
        return PathSymmetry(0.0, velocity=(s * math.cos(h), s * math.sin(h)))
    if traj.name == "circle":
        return PathSymmetry(-prm["rate"] if prm["clockwise"] else prm["rate"], center=tuple(prm["center"]))
    raise ValueError("the sampled-data check needs a path with a rigid-motion symmetry (line, circle), got "
                     f"{traj.name!r}")


@dataclass(frozen=True)
class SampledDataMargin:
    """Result of the sampled-data check about the steady motion of one path.

    ``spectral_radius`` < 1: locally asymptotically stable. ``eigenvalues`` of the one-hold Jacobian M.
    ``fixed_point`` z* in the reference frame at t = 0 (x, x_hat, controller state), ``residual`` |Phi(z*) - z*|,
    ``saturated``/``governed`` at z* (the linearisation is only meaningful when neither is set), ``tail``: the
    steady tail command (rad), ``alternation``: the largest |alpha_0(k+1) - alpha_0(k)| (rad) over the last 20
    holds of the simulation that found z* (a beat-to-beat oscillation shows there).
    """

    spectral_radius: float
    eigenvalues: np.ndarray
    fixed_point: np.ndarray
    residual: float
    converged: bool
    saturated: bool
    governed: bool
    tail: np.ndarray
    alternation: float


class OneHoldMap:
    """The closed loop over one hold, z -> Phi(z), in the frame that follows the reference (t = 0 at each call)."""

    def __init__(self, controller: BacksteppingController, plant: str, p: np.ndarray, traj: trj.Trajectory,
                 t_s: float) -> None:
        if plant not in PLANTS:
            raise ValueError(f"sampled-data plant must be one of {PLANTS}, got {plant!r}")
        self.ctrl = controller
        self.plant = make_plant(plant, p)
        self.p = np.ascontiguousarray(p, float)
        self.traj = traj
        self.sym = path_symmetry(traj)
        self.hold = self.plant.hold_period(t_s)
        self.resolved = isinstance(self.plant, ResolvedPlant)
        self.n_x_hat = 6 if self.resolved else 0
        self.n_c = self.ctrl.internal_state().size
        self.n = 6 + self.n_x_hat + self.n_c
        # the controller's reference at update t = 0: at the estimate's time if it asks for that
        t_ref = -self.plant.t_beat / 2 if (self.resolved and controller.ref_at_estimate_time) else 0.0
        self.ref = traj.jet(t_ref)
        self.cfg = G.validate_cfg(controller.limits.cfg(self.hold))
        integral = controller.ki is not None
        self._jac = (G.controller_step_integral_jacobian if integral else G.controller_step_jacobian).clone().fast
        self._beat = G.resolved_beat_sensitivity.clone().fast
        self._rk4 = G.averaged_rk4.clone().fast
        self._rk4_jac = G.averaged_rk4_jacobian.clone().fast
        self._governor = G.reference_governor.clone().fast

    def split(self, z: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(x, x_hat, controller state) of z."""
        x = z[:6]
        x_hat = z[6:12] if self.resolved else x
        return x, x_hat, z[6 + self.n_x_hat :]

    def _controller(self, x_hat: np.ndarray, cs: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, bool, bool]:
        """tail, u, next controller state, saturated, governed (through the controller's own step)."""
        c = self.ctrl
        c.lam, c.xi = cs[:4].copy(), (cs[4:6].copy() if cs.size > 4 else np.zeros(2))
        out = c.step(0.0, x_hat, self.ref, self.hold)
        return out.tail, out.u, c.internal_state(), out.saturated, bool(out.info.get("governed", 0.0))

    def _plant(self, x: np.ndarray, tail: np.ndarray, u: np.ndarray, jacobian: bool):
        """x_end, x_mean (resolved) and, if asked, d(x_end, x_mean)/d(x, tail or u)."""
        if self.resolved:
            nb = self.plant.beats_per_hold(self.hold)
            xk, j_end = np.ascontiguousarray(x, float), np.hstack([np.eye(6), np.zeros((6, 2))])
            for b in range(nb):
                beat = self._beat(xk, np.float64(b * self.plant.t_beat), tail, self.p)
                x_end, x_mean, je, jm = (a.copy() for a in beat)
                # chain: d(end of beat b)/d(x0, tail) = je_x d(start)/d(x0, tail) + [0 | je_tail]
                j_mean = jm[:, :6] @ j_end + np.hstack([np.zeros((6, 6)), jm[:, 6:]])
                j_end = je[:, :6] @ j_end + np.hstack([np.zeros((6, 6)), je[:, 6:]])
                xk = x_end
            return x_end, x_mean, (j_end, j_mean)
        plant: AveragedPlant = self.plant
        h = self.hold / plant.n_sub
        xk, j = np.ascontiguousarray(x, float), np.hstack([np.eye(6), np.zeros((6, 2))])
        for _ in range(plant.n_sub):
            if jacobian:
                jk = self._rk4_jac(xk, u, self.p, np.float64(h))[0].copy()
                j = jk[:, :6] @ j + np.hstack([np.zeros((6, 6)), jk[:, 6:]])
            xk = self._rk4(xk, u, self.p, np.float64(h))[0].copy()
        return xk, xk, (j, j)

    def __call__(self, z: np.ndarray) -> np.ndarray:
        """Phi(z): one hold from t = 0, mapped back into the frame at t = 0."""
        return self.step(z, jacobian=False)[0]

    def step(self, z: np.ndarray, jacobian: bool = True) -> tuple[np.ndarray, np.ndarray | None, dict]:
        """Phi(z), its Jacobian M (n x n) if asked, and what the controller did (saturated, governed, tail)."""
        x, x_hat, cs = self.split(np.asarray(z, float))
        tail, u, cs_next, sat, gov = self._controller(x_hat, cs)
        x_end, x_mean, (j_end, j_mean) = self._plant(x, tail, u, jacobian)
        back = -self.hold
        parts = [self.sym.shift(x_end, back)]
        if self.resolved:
            parts.append(self.sym.shift(x_mean, back))
        z_next = np.concatenate([*parts, cs_next])
        info = {"saturated": sat, "governed": gov, "tail": tail.copy()}
        if not jacobian:
            return z_next, None, info
        ref = (self._governor(x_hat, self.ref, self.ctrl.p, self.ctrl.k, self.ctrl.governor)[0].copy()
               if self.ctrl.governor is not None else self.ref)
        args = ((x_hat, cs[:4], cs[4:6], ref, self.ctrl.p, self.ctrl.k, self.ctrl.ki, self.cfg)
                if self.ctrl.ki is not None else (x_hat, cs[:4], ref, self.ctrl.p, self.ctrl.k, self.cfg))
        jc = self._jac(*args)[0].copy()  # rows: tail (2), u (2), controller state; columns: x_hat, controller state
        d_in = jc[:2, :] if self.resolved else jc[2:4, :]  # the plant's input: tail (resolved) or u (averaged)
        d_cs = jc[4:, :]
        S = self.sym.shift_jacobian(back)
        n6, nh, nc = 6, self.n_x_hat, self.n_c
        M = np.zeros((self.n, self.n))
        # plant state rows
        M[:6, :6] = S @ j_end[:, :6]
        ctrl_cols = slice(6, 6 + nh + nc) if self.resolved else slice(6, 6 + nc)
        if self.resolved:  # the controller sees x_hat (columns 6..11) and its own state
            M[:6, 6:] = S @ j_end[:, 6:] @ d_in
            M[6:12, :6] = S @ j_mean[:, :6]
            M[6:12, 6:] = S @ j_mean[:, 6:] @ d_in
            M[12:, 6:] = d_cs
        else:  # x_hat = x: the controller's x columns act on the plant state columns
            M[:6, :6] += S @ j_end[:, 6:] @ d_in[:, :n6]
            M[:6, ctrl_cols] = S @ j_end[:, 6:] @ d_in[:, n6:]
            M[6:, :6] = d_cs[:, :n6]
            M[6:, ctrl_cols] = d_cs[:, n6:]
        return z_next, M, info


def _initial_state(m: OneHoldMap, duration: float) -> tuple[np.ndarray, float]:
    """z after ``duration`` s of the closed loop from rest on the path start, in the frame at t = 0, and the
    largest beat-to-beat change of alpha_0 over the last 20 holds."""
    traj = m.traj
    ref0 = traj.jet(0.0)
    x0 = np.array([ref0[0], ref0[4], math.atan2(ref0[5], ref0[1]), 0.0, 0.0, 0.0])
    est = StateEstimator("beat_mean" if m.resolved else "latest")
    m.ctrl.reset()
    res = simulate(m.plant, m.ctrl, traj, x0, duration, m.hold, est)
    if not res.ok:
        raise ValueError(f"the closed loop failed before reaching its steady motion: {res.fail_cause}")
    k = res.tail.shape[1] - 1
    tk = float(res.t[k])
    parts = [m.sym.shift(res.x[:, k], -tk)]
    if m.resolved:
        parts.append(m.sym.shift(res.x_hat[:, k], -tk))
    z = np.concatenate([*parts, res.ctrl_state[:, k]])
    alt = float(np.max(np.abs(np.diff(res.tail[0, -21:])))) if res.tail.shape[1] > 21 else float("nan")
    return z, alt


def spectral_radius(
    controller: BacksteppingController,
    trajectory: str | trj.Trajectory = "line",
    plant: str = "resolved",
    p: np.ndarray | None = None,
    t_s: float = 0.66,
    settle: float = 300.0,
    newton_steps: int = 12,
) -> SampledDataMargin:
    """Sampled-data margin of ``controller`` about the steady motion on ``trajectory`` (line or circle).

    The fixed point is found from the state after ``settle`` s of the closed loop (from rest on the path
    start), refined by Newton's method on Phi(z) - z with the exact Jacobian M; its spectral radius is returned.
    """
    traj = trj.make(trajectory) if isinstance(trajectory, str) else trajectory
    p = G.DEFAULT_PARAMS if p is None else np.asarray(p, float)
    m = OneHoldMap(controller, plant, p, traj, t_s)
    z, alternation = _initial_state(m, settle)
    residual, converged = float("inf"), False
    for _ in range(newton_steps):
        z_next, M, info = m.step(z)
        assert M is not None  # jacobian=True
        r = z_next - z
        residual = float(np.max(np.abs(r)))
        if residual < 1e-11:
            converged = True
            break
        dz = np.linalg.lstsq(M - np.eye(m.n), -r, rcond=None)[0]
        z = z + dz
    _, M, info = m.step(z)
    assert M is not None  # jacobian=True
    ev = np.linalg.eigvals(M)
    return SampledDataMargin(
        spectral_radius=float(np.max(np.abs(ev))),
        eigenvalues=ev[np.argsort(-np.abs(ev))],
        fixed_point=z,
        residual=residual,
        converged=converged,
        saturated=bool(info["saturated"]),
        governed=bool(info["governed"]),
        tail=info["tail"],
        alternation=alternation,
    )


@dataclass(frozen=True)
class GainReport:
    """Continuous-time conditions (violated ones, ``robofish.generated.check_gains``) beside the sampled-data
    margin (spectral radius of the one-hold map per path) of one controller."""

    controller: str
    continuous_violations: tuple[str, ...]
    sampled: dict[str, SampledDataMargin]

    @property
    def sampled_stable(self) -> bool:
        """Every path's fixed point found, unsaturated, and its spectral radius < 1."""
        return all(m.converged and not m.saturated and m.spectral_radius < 1 for m in self.sampled.values())

    def __str__(self) -> str:
        lines = [f"gain check of {self.controller}:"]
        if self.continuous_violations:
            lines += ["  continuous-time conditions (Lyapunov, eqs. 45/60) violated:"]
            lines += [f"    {v}" for v in self.continuous_violations]
        else:
            lines += ["  continuous-time conditions (Lyapunov, eqs. 45/60): all hold"]
        lines += ["  sampled-data margin (spectral radius of the one-hold map; < 1: locally stable):"]
        for path, m in self.sampled.items():
            notes = [w for w, on in (("fixed point not converged", not m.converged),
                                     ("saturated at the steady state", m.saturated),
                                     ("governed at the steady state", m.governed)) if on]
            verdict = ("stable" if m.spectral_radius < 1 and not notes
                       else "NOT stable" if m.spectral_radius >= 1 else "unclear")
            lines.append(f"    {path}: {m.spectral_radius:.4f} ({verdict}; steady alpha_0 = "
                         f"{math.degrees(m.tail[0]):.1f} deg, "
                         f"alpha_a = {math.degrees(m.tail[1]):.1f} deg)" + (f" [{', '.join(notes)}]" if notes else ""))
        return "\n".join(lines)


def gain_report(
    name: str, options: dict | None = None, paths: tuple[str, ...] = ("line", "circle"), plant: str = "resolved",
    p: np.ndarray | None = None, t_s: float = 0.66,
) -> GainReport:
    """The gain check of the backstepping controller ``name`` with ``options`` (as in the Scenario API)."""
    import warnings

    from .backstepping import build_backstepping

    p = G.DEFAULT_PARAMS if p is None else np.asarray(p, float)
    with warnings.catch_warnings():  # the continuous conditions are reported below, not warned about
        warnings.simplefilter("ignore", G.GainConditionWarning)
        ctrl, _ = build_backstepping(name, p, dict(options or {}))
    sampled = {path: spectral_radius(ctrl, path, plant, p, t_s) for path in paths}
    return GainReport(name, tuple(G.check_gains(ctrl.k, ctrl.ki)), sampled)


def gain_map(
    name: str, x_gain: str, x_values: np.ndarray, y_gain: str, y_values: np.ndarray, options: dict | None = None,
    paths: tuple[str, ...] = ("line", "circle"), plant: str = "resolved", settle: float = 200.0,
) -> np.ndarray:
    """Largest spectral radius over ``paths`` on the grid (len(y_values), len(x_values)); NaN where the closed
    loop fails or its steady state is saturated (no meaningful linearisation)."""
    import warnings

    from .backstepping import build_backstepping

    out = np.full((len(y_values), len(x_values)), np.nan)
    for i, yv in enumerate(y_values):
        for j, xv in enumerate(x_values):
            opts = {**(options or {}), x_gain: float(xv), y_gain: float(yv)}
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", G.GainConditionWarning)
                ctrl, _ = build_backstepping(name, G.DEFAULT_PARAMS, opts)
            try:
                ms = [spectral_radius(ctrl, path, plant, settle=settle) for path in paths]
            except ValueError:
                continue
            if all(m.converged and not m.saturated for m in ms):
                out[i, j] = max(m.spectral_radius for m in ms)
    return out


def plot_gain_map(
    rho: np.ndarray, x_gain: str, x_values: np.ndarray, y_gain: str, y_values: np.ndarray, title: str,
    markers: dict[str, tuple[float, float]] | None = None, condition: float | None = 0.25,
):
    """Figure of a ``gain_map``: spectral radius (colour), its level 1 (solid), the continuous-time condition
    ``x * y = condition`` (dashed; None: not drawn), and labelled points ``markers`` {label: (x, y)}."""
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 5.5))
    mesh = ax.pcolormesh(x_values, y_values, np.ma.masked_invalid(rho), shading="nearest", cmap="coolwarm", vmin=0.85,
                         vmax=1.15)
    fig.colorbar(mesh, ax=ax, label="spectral radius of the one-hold map (max over paths)")
    if np.isfinite(rho).sum() > 3:
        ax.contour(x_values, y_values, np.ma.masked_invalid(rho), levels=[1.0], colors="k", linewidths=1.5)
    ax.plot([], [], "k-", label="spectral radius = 1 (sampled-data stability boundary)")
    if condition is not None:
        xs = np.linspace(min(x_values), max(x_values), 200)
        ax.plot(xs, condition / xs, "k--", lw=1, label=f"{x_gain} {y_gain} = {condition:g} (continuous-time condition)")
    for (label, (xv, yv)), mk in zip((markers or {}).items(), ("*", "X", "o", "s", "^")):
        ax.plot(xv, yv, mk, ms=12, mec="k", mfc="w", label=label)
    ax.set_xlim(min(x_values), max(x_values))
    ax.set_ylim(min(y_values), max(y_values))
    ax.set_xlabel(f"{x_gain} (1/s)")
    ax.set_ylabel(f"{y_gain} (1/s)")
    ax.set_title(title + "\n(white: the steady state is saturated or the loop fails: no linearisation)", fontsize=9)
    ax.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    return fig
