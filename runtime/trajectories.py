"""Reference trajectories as numpy jets (X_r, Y_r up to the 3rd derivative, u_r up to the 2nd).

``Trajectory.jet(t)`` returns the 11-vector ``ref`` of docs/interfaces.md::

    [X_r, X_r', X_r'', X_r''', Y_r, Y_r', Y_r'', Y_r''', u_r, u_r', u_r'']   (m, m/s, m/s^2, m/s^3, ...)

The law needs the path heading psi_bar_r = atan2(Y_r', X_r') (text below eq. 20), so every trajectory must
have a non-zero path speed V_r = |P_r'| at all times; ``check`` rejects it otherwise. u_r (the desired surge
of eq. 19, used in eqs. 25, 30-31, 40-43) defaults to the path speed V_r and its derivatives.

Provided: the paper's ``line`` and ``circle`` (eq. 61; the circle as printed is clockwise, kept as the default),
a ``lemniscate`` (of Gerono), ``waypoints`` (a C^3 piecewise degree-7 Hermite path through points) and
``from_callable`` for any user function of time.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from robofish import generated as G

ArrayFn = Callable[[np.ndarray], np.ndarray]

REF_LEN = 11


def _path_speed(xy: np.ndarray) -> np.ndarray:
    """[V_r, V_r', V_r''] (m/s, m/s^2, m/s^3), shape (3, n), from the planar jet ``xy`` (2, 4, n).

    The generated ``path_speed_jet`` (derivation/reference.py) is the single implementation, called on all samples
    at once (its batch loop in C; the same values as one call per sample).
    """
    n = xy.shape[2]
    ref = np.zeros((n, REF_LEN))
    ref[:, 0:4] = xy[0].T
    ref[:, 4:8] = xy[1].T
    (out,) = G.path_speed_jet.for_thread().batch(ref)
    return out.T


@dataclass(frozen=True)
class Trajectory:
    """A reference: ``xy_jet(t)`` maps times (n,) to (2, 4, n) = X, Y and their 1st-3rd derivatives.

    ``speed_jet(t)`` (optional) maps times to (3, n) = u_r, u_r', u_r''; ``None`` means u_r = V_r.
    """

    name: str
    xy_jet: ArrayFn
    speed_jet: ArrayFn | None = None
    params: dict = field(default_factory=dict)

    def _xy(self, t: np.ndarray) -> np.ndarray:
        xy = np.asarray(self.xy_jet(t), dtype=float)
        if xy.shape != (2, 4, t.size):
            raise ValueError(f"trajectory {self.name!r}: xy_jet must return shape (2, 4, {t.size}), got {xy.shape}")
        return xy

    def jets(self, t) -> np.ndarray:
        """Reference vectors ``ref`` for the times ``t``: shape (11, n)."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        xy = self._xy(t)
        if self.speed_jet is None:
            ur = _path_speed(xy)
        else:
            ur = np.asarray(self.speed_jet(t), dtype=float)
            if ur.shape != (3, t.size):
                raise ValueError(f"trajectory {self.name!r}: speed_jet must return shape (3, {t.size}), got {ur.shape}")
        return np.concatenate([xy[0], xy[1], ur], axis=0)

    def jet(self, t: float) -> np.ndarray:
        """The 11-vector ``ref`` at time ``t`` (s)."""
        return self.jets(np.array([t]))[:, 0]

    def positions(self, t) -> np.ndarray:
        """(X_r, Y_r) at the times ``t``: shape (2, n), m."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        return self._xy(t)[:, 0]

    def check(self, t_end: float, n: int = 401) -> None:
        """Raise ValueError naming the problem if the jet is non-finite or V_r = 0 somewhere on [0, t_end]."""
        t = np.linspace(0.0, float(t_end), n)
        ref = self.jets(t)
        bad = ~np.all(np.isfinite(ref), axis=0)
        if bad.any():
            raise ValueError(f"trajectory {self.name!r}: non-finite reference at t = {t[bad][0]:.3f} s")
        speed = np.hypot(ref[1], ref[5])
        if np.any(speed < 1e-9):
            raise ValueError(
                f"trajectory {self.name!r}: path speed V_r = 0 at t = {t[np.argmax(speed < 1e-9)]:.3f} s; "
                "the path heading atan2(Y_r', X_r') is undefined there"
            )


def _positive(name: str, value: float) -> float:
    try:
        value = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a positive finite number, got {value!r}") from None
    if not math.isfinite(value) or value <= 0:
        raise ValueError(f"{name} must be a positive finite number, got {value!r}")
    return value


def line(speed: float = 0.02, heading: float = 0.0, start: tuple[float, float] = (0.0, 0.0)) -> Trajectory:
    """Straight line of eq. 61: X_r' = u_r cos(heading), Y_r' = u_r sin(heading) (speed m/s, heading rad)."""
    speed = _positive("line speed", speed)
    c, s = math.cos(heading), math.sin(heading)

    def xy(t):
        z = np.zeros_like(t)
        return np.array(
            [[start[0] + speed * c * t, speed * c + z, z, z], [start[1] + speed * s * t, speed * s + z, z, z]]
        )

    return Trajectory("line", xy, params={"speed": speed, "heading": heading, "start": list(start)})


def circle(
    radius: float = 0.2, rate: float = 0.09, center: tuple[float, float] = (0.0, 0.0), clockwise: bool = True
) -> Trajectory:
    """Circle of eq. 61: X_r' = R w cos(w t), Y_r' = -R w sin(w t) (radius m, rate rad/s).

    As printed it is clockwise (path heading -w t, omega_bar_r = -w): X_r = cx + R sin(w t),
    Y_r = cy + R cos(w t), starting at (cx, cy + R). ``clockwise=False`` mirrors it (Y_r = cy - R cos(w t)).
    """
    R = _positive("circle radius", radius)
    w = _positive("circle rate", rate)
    sy = 1.0 if clockwise else -1.0

    def xy(t):
        s, c = np.sin(w * t), np.cos(w * t)
        return np.array(
            [
                [center[0] + R * s, R * w * c, -R * w**2 * s, -R * w**3 * c],
                [center[1] + sy * R * c, -sy * R * w * s, -sy * R * w**2 * c, sy * R * w**3 * s],
            ]
        )

    return Trajectory(
        "circle", xy, params={"radius": R, "rate": w, "center": list(center), "clockwise": bool(clockwise)}
    )


def lemniscate(size: float = 0.25, period: float = 100.0, center: tuple[float, float] = (0.0, 0.0)) -> Trajectory:
    """Lemniscate of Gerono: X_r = cx + a sin(w t), Y_r = cy + (a/2) sin(2 w t), w = 2 pi / period.

    Its speed never vanishes (X_r' = 0 needs cos(w t) = 0, where Y_r' = -a w != 0).
    """
    a = _positive("lemniscate size", size)
    w = 2 * math.pi / _positive("lemniscate period", period)

    def xy(t):
        s1, c1, s2, c2 = np.sin(w * t), np.cos(w * t), np.sin(2 * w * t), np.cos(2 * w * t)
        return np.array(
            [
                [center[0] + a * s1, a * w * c1, -a * w**2 * s1, -a * w**3 * c1],
                [center[1] + a / 2 * s2, a * w * c2, -2 * a * w**2 * s2, -4 * a * w**3 * c2],
            ]
        )

    return Trajectory("lemniscate", xy, params={"size": a, "period": 2 * math.pi / w, "center": list(center)})


def _hermite7(p0, p1, T):
    """Coefficients (8, dims) of the degree-7 polynomial on [0, T] matching value and 1st-3rd derivatives."""
    A = np.zeros((8, 8))
    for row, tau in ((0, 0.0), (4, T)):
        for d in range(4):
            for k in range(d, 8):
                A[row + d, k] = math.factorial(k) / math.factorial(k - d) * tau ** (k - d)
    return np.linalg.solve(A, np.vstack([p0, p1]))


def waypoints(points, speed: float = 0.02) -> Trajectory:
    """C^3 path through ``points`` (N x 2, m) at nominal ``speed`` (m/s).

    Knot times are cumulative chord length / speed. Each segment is the degree-7 Hermite polynomial with the
    knot values, Catmull-Rom velocities (end velocities: ``speed`` along the end chords), zero acceleration and
    zero jerk at the knots, so position and its first three derivatives are continuous. Outside
    [0, t_end] the path continues in a straight line at the end velocity.
    """
    pts = np.asarray(points, dtype=float)
    if pts.ndim != 2 or pts.shape[1] != 2 or pts.shape[0] < 2:
        raise ValueError(f"waypoints must be an (N >= 2) x 2 array of (X, Y) in m, got shape {pts.shape}")
    if not np.all(np.isfinite(pts)):
        raise ValueError("waypoints must be finite")
    speed = _positive("waypoint speed", speed)
    chords = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    if np.any(chords < 1e-9):
        raise ValueError("consecutive waypoints must differ (a repeated point gives zero path speed)")
    knots = np.concatenate([[0.0], np.cumsum(chords / speed)])
    n = len(pts)
    vel = np.zeros_like(pts)
    vel[0] = speed * (pts[1] - pts[0]) / chords[0]
    vel[-1] = speed * (pts[-1] - pts[-2]) / chords[-1]
    for i in range(1, n - 1):
        vel[i] = (pts[i + 1] - pts[i - 1]) / (knots[i + 1] - knots[i - 1])
        if np.linalg.norm(vel[i]) < 1e-9:
            raise ValueError(f"waypoint {i}: the path doubles back on itself (zero Catmull-Rom velocity)")
    zero = np.zeros(2)
    coef = np.array([
        _hermite7(np.array([pts[i], vel[i], zero, zero]), np.array([pts[i + 1], vel[i + 1], zero, zero]),
                  knots[i + 1] - knots[i])
        for i in range(n - 1)
    ])  # (segments, 8, 2)
    powers = np.arange(8)

    def xy(t):
        out = np.zeros((2, 4, t.size))
        seg = np.clip(np.searchsorted(knots, t, side="right") - 1, 0, n - 2)
        tau = t - knots[seg]
        for d in range(4):
            fac = np.array([math.factorial(k) / math.factorial(k - d) if k >= d else 0.0 for k in powers])
            tp = np.where(powers[None, :] >= d, tau[:, None] ** np.maximum(powers[None, :] - d, 0), 0.0)
            val = np.einsum("nk,k,nkj->jn", tp, fac, coef[seg])
            out[:, d] = val
        # Straight-line extension outside the knots.
        for mask, i, t0 in ((t < 0, 0, 0.0), (t > knots[-1], n - 1, knots[-1])):
            if mask.any():
                out[:, 0, mask] = pts[i][:, None] + vel[i][:, None] * (t[mask] - t0)
                out[:, 1, mask] = vel[i][:, None]
                out[:, 2:, mask] = 0.0
        return out

    return Trajectory("waypoints", xy, params={"points": pts.tolist(), "speed": speed, "t_end": float(knots[-1])})


def from_callable(fn: Callable[[float], object], name: str = "custom", speed_fn: Callable | None = None) -> Trajectory:
    """Wrap a user function ``fn(t) -> (X jet, Y jet)``, each [value, 1st, 2nd, 3rd derivative].

    ``speed_fn(t) -> [u_r, u_r', u_r'']`` optionally sets u_r; default u_r = V_r. Outputs are shape- and
    finiteness-checked; a bad return raises ValueError naming the trajectory and the time.
    """
    if not callable(fn):
        raise ValueError(f"trajectory {name!r}: expected a callable fn(t) -> (X jet, Y jet)")

    def xy(t):
        out = np.empty((2, 4, t.size))
        for i, ti in enumerate(t):
            try:
                val = np.asarray(fn(float(ti)), dtype=float)
            except (TypeError, ValueError) as exc:
                raise ValueError(f"trajectory {name!r} at t = {ti:.3f} s: {exc}") from exc
            if val.shape != (2, 4):
                raise ValueError(
                    f"trajectory {name!r} at t = {ti:.3f} s: must return 2 jets of 4 numbers "
                    f"(X, X', X'', X''' and Y, ...), got shape {val.shape}"
                )
            if not np.all(np.isfinite(val)):
                raise ValueError(f"trajectory {name!r} at t = {ti:.3f} s: non-finite value {val.tolist()}")
            out[:, :, i] = val
        return out

    sj = None
    if speed_fn is not None:

        def sj(t):
            out = np.array([np.asarray(speed_fn(float(ti)), dtype=float).reshape(3) for ti in t]).T
            if not np.all(np.isfinite(out)):
                raise ValueError(f"trajectory {name!r}: non-finite u_r jet")
            return out

    return Trajectory(name, xy, speed_jet=sj, params={"callable": getattr(fn, "__name__", repr(fn))})


BUILTIN: dict[str, Callable[..., Trajectory]] = {
    "line": line,
    "circle": circle,
    "lemniscate": lemniscate,
    "waypoints": waypoints,
}


def make(name: str, **options) -> Trajectory:
    """Build a built-in trajectory by name (``line``, ``circle``, ``lemniscate``, ``waypoints``)."""
    if name not in BUILTIN:
        raise ValueError(f"unknown trajectory {name!r}; expected one of {sorted(BUILTIN)}")
    try:
        return BUILTIN[name](**options)
    except TypeError as exc:
        raise ValueError(f"trajectory {name!r}: bad option ({exc})") from exc
