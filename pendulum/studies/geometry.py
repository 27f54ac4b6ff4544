"""Short-time ellipse geometry of one record (the paper's Fig. of the pattern's evolution).

At each instant the bob's position and velocity define the short-term
(osculating) ellipse of the motion. :func:`evolution_snapshots` finds, at
chosen instants, that ellipse, its sense of rotation and its points of
tangency with the envelope of the pattern (the paper's ``fig:evolution``);
:func:`envelope` traces the envelope and :func:`axis_orientation` the
turning of the ellipse's major axis.

"Envelope" here is the geometric envelope of the pattern in the ``(x, y)``
plane, the curve every short-term ellipse touches; the widgets' envelope of
``x(t)`` (the extremes of a signal over each swing) is a drawing aid of its own.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..records import Trajectory
from ..spectral import peaks

__all__ = ["PLANAR", "Snapshot", "evolution_snapshots", "axis_orientation", "envelope"]

#: A short-term ellipse whose minor-to-major axis ratio is below this is "planar".
PLANAR = 0.01


@dataclass(frozen=True)
class Snapshot:
    """The short-term motion around one instant (``fig:evolution``).

    Attributes
    ----------
    t : float
        The instant.
    position : ndarray, shape (2,)
        The bob's position ``(x, y)`` at ``t``.
    ellipse : ndarray, shape (2, M)
        The osculating ellipse through the bob: the path the bob would
        trace in one oscillation if the slow evolution stopped at ``t``.
    rotation : int
        ``+1`` counter-clockwise, ``-1`` clockwise (sign of the angular
        momentum ``x v_y − y v_x``), ``0`` planar (axis ratio below
        :data:`PLANAR`).
    tangency : ndarray, shape (2, K)
        Points where the ellipse touches the envelope of the pattern.
    drift : ndarray, shape (2, K)
        Where each tangency point moves to over ``dt_drift``.
    """

    t: float
    position: np.ndarray
    ellipse: np.ndarray
    rotation: int
    tangency: np.ndarray
    drift: np.ndarray


def _interpolants(traj: Trajectory):
    from scipy.interpolate import CubicSpline

    return {k: CubicSpline(traj.t, getattr(traj, k)) for k in ("x", "y", "vx", "vy")}


def _complex_amplitudes(f, t: float, omega: float) -> np.ndarray:
    """``Z = (x − i v_x/ω, y − i v_y/ω)``: ``Re(Z e^{is})`` is the ellipse."""
    return np.array([f["x"](t) - 1j * f["vx"](t) / omega, f["y"](t) - 1j * f["vy"](t) / omega])


def _ellipse(Z: np.ndarray, s: np.ndarray) -> np.ndarray:
    return np.real(Z[:, None] * np.exp(1j * s)[None, :])


def _tangency(f, t: float, omega: float, span: tuple[float, float], n_s: int = 721):
    """Points of the osculating ellipse at ``t`` that lie on the envelope.

    The family of ellipses ``E(s, τ) = Re(Z(τ) e^{is})`` has its envelope
    where ``∂E/∂s`` and ``∂E/∂τ`` are parallel. ``∂E/∂τ`` comes from the
    change of ``Z`` over one period ``P`` (centred where the record allows,
    one-sided at its ends); the fast rotation drops out as ``e^{iωP} = 1``.
    """
    P = 2 * math.pi / omega
    lo, hi = max(t - P, span[0]), min(t + P, span[1])
    if hi - lo < P * (1 - 1e-9):
        raise ValueError("the record must be at least one oscillation long")
    if hi - lo < 2 * P - 1e-9:  # near an end: one period, one side
        lo, hi = (lo, lo + P) if lo == span[0] else (hi - P, hi)
    Z = _complex_amplitudes(f, t, omega)
    dZ = (_complex_amplitudes(f, hi, omega) - _complex_amplitudes(f, lo, omega)) / (hi - lo)
    s = np.linspace(0.0, 2 * math.pi, n_s)
    e = np.exp(1j * s)
    Es = np.real(1j * Z[:, None] * e)
    Et = np.real(dZ[:, None] * e)
    g = Es[0] * Et[1] - Es[1] * Et[0]
    g[np.abs(g) < 1e-14 * np.max(np.abs(g))] = 0.0
    idx = np.flatnonzero(np.sign(g[:-1]) * np.sign(g[1:]) < 0)
    roots = list(s[idx] - g[idx] * (s[idx + 1] - s[idx]) / (g[idx + 1] - g[idx]))
    roots += list(s[:-1][g[:-1] == 0])  # exact zeros (a planar swing at release)
    return _ellipse(Z, np.unique(np.round(np.array(roots, dtype=float), 9)))


def _ellipticity(f, t: float, omega: float) -> float:
    """Signed ``L / (ω |Z|²) = ab/(a² + b²)`` for semi-axes ``a``, ``b`` (0 when planar)."""
    Z = _complex_amplitudes(f, t, omega)
    lz = float(f["x"](t) * f["vy"](t) - f["y"](t) * f["vx"](t))
    return lz / (omega * float(np.sum(np.abs(Z) ** 2)))


def _rotation(f, t: float, omega: float) -> int:
    e = _ellipticity(f, t, omega)
    return 0 if abs(e) < PLANAR else int(np.sign(e))


def _swing_ends(Z: np.ndarray) -> np.ndarray:
    """The two ends of a (nearly) planar swing: the ellipse's farthest points.

    A planar swing is a degenerate ellipse, a segment; it meets the pattern at
    the pattern's corners, which are the ends of the swing.
    """
    s = np.linspace(0.0, 2 * math.pi, 1441)[:-1]
    e = _ellipse(Z, s)
    k = int(np.argmax(np.hypot(*e)))
    return _ellipse(Z, np.array([s[k], s[k] + math.pi]))


def _main_frequency(traj: Trajectory) -> float:
    p = peaks(traj.y if np.ptp(traj.y) >= np.ptp(traj.x) else traj.x, traj.dt, n=1)
    return float(p.frequency[0])


def evolution_snapshots(
    traj: Trajectory,
    times: Sequence[float],
    *,
    dt_drift: float | None = None,
    n_points: int = 241,
) -> list[Snapshot]:
    """Short-term ellipses and their points of tangency at given instants.

    At each instant the bob's position and velocity define the ellipse
    ``(x, y) = Re(Z e^{is})`` with ``Z = (x − i v_x/ω, y − i v_y/ω)`` and
    ``ω`` the main frequency: the path of one oscillation if the slow
    evolution were frozen. The points of tangency with the envelope are
    where this ellipse moves along itself as it evolves (see ``_tangency``).

    Parameters
    ----------
    traj : Trajectory
        A record covering every instant, and ``dt_drift`` beyond the last.
    times : sequence of float
        The instants, e.g. nine instants spread over ``2T``.
    dt_drift : float, optional
        Time over which the drift of each tangency point is shown; default
        one twentieth of the span of ``times``.
    n_points : int
        Points on each ellipse.

    Returns
    -------
    list of Snapshot
    """
    times = np.asarray(times, dtype=float).ravel()
    if len(times) == 0:
        raise ValueError("times must hold at least one instant")
    omega = _main_frequency(traj)
    P = 2 * math.pi / omega
    if dt_drift is None:
        dt_drift = max(np.ptp(times) / 20, 2 * P)
    lo, hi = traj.t[0], traj.t[-1] - dt_drift
    if times.min() < lo - 1e-9 or times.max() > hi + 1e-9 or hi - lo < P:
        raise ValueError(
            f"times must lie in [{lo:.4g}, {hi:.4g}] (the record, less dt_drift = "
            f"{dt_drift:.4g} at its end); got [{times.min():.4g}, {times.max():.4g}]"
        )
    span = (float(traj.t[0]), float(traj.t[-1]))
    f = _interpolants(traj)
    s = np.linspace(0.0, 2 * math.pi, n_points)
    out = []
    for t in times:
        Z = _complex_amplitudes(f, t, omega)
        rot = _rotation(f, t, omega)
        tan = _tangency(f, t, omega, span) if rot != 0 else _swing_ends(Z)
        later = _tangency(f, t + dt_drift, omega, span)
        if later.shape[1] and tan.shape[1]:
            d = np.linalg.norm(tan[:, :, None] - later[:, None, :], axis=0)
            drift = later[:, np.argmin(d, axis=1)]
        else:
            drift = tan.copy()
        out.append(
            Snapshot(
                t=float(t),
                position=np.array([float(f["x"](t)), float(f["y"](t))]),
                ellipse=_ellipse(Z, s),
                rotation=rot,
                tangency=tan,
                drift=drift,
            )
        )
    return out


def axis_orientation(traj: Trajectory, times) -> tuple[np.ndarray, np.ndarray]:
    """Angle of the short-term ellipse's major axis, and its rate of turning.

    The ellipse ``Re(Z e^{is})`` is farthest from its centre at
    ``s = −arg(Z_x² + Z_y²)/2``; the angle of that point is the axis angle,
    made continuous across the axis' half-turn ambiguity (period ``π``).

    Parameters
    ----------
    traj : Trajectory
    times : array_like
        Increasing instants inside the record, closely spaced (the rate is
        their finite difference).

    Returns
    -------
    angle, rate : ndarray
        Axis angle in radians (counter-clockwise from ``+x``) and
        ``d angle / dt`` in units of ``omega_y``.
    """
    times = np.asarray(times, dtype=float).ravel()
    if len(times) < 3 or np.any(np.diff(times) <= 0):
        raise ValueError("times must be at least three increasing instants")
    if times[0] < traj.t[0] or times[-1] > traj.t[-1]:
        raise ValueError(f"times must lie in [{traj.t[0]:g}, {traj.t[-1]:g}]")
    omega = _main_frequency(traj)
    f = _interpolants(traj)
    ang = []
    for t in times:
        Z = _complex_amplitudes(f, t, omega)
        s_star = -0.5 * np.angle(Z[0] ** 2 + Z[1] ** 2)
        px, py = _ellipse(Z, np.array([s_star]))[:, 0]
        ang.append(math.atan2(py, px))
    angle = np.unwrap(2 * np.array(ang)) / 2  # an axis is defined modulo π
    return angle, np.gradient(angle, times)


#: :func:`envelope` skips instants whose signed ellipticity ``ab/(a² + b²)`` is below this:
#: there the ellipse is nearly a segment and its tangency points are ill-conditioned. At
#: 0.02 (axis ratio about 1:50) the points still cover the inner flanks up to the corners;
#: the former 0.08 left about half of each inner flank bare.
ENVELOPE_MIN_ELLIPTICITY = 0.02


def envelope(traj: Trajectory, *, n: int = 800) -> np.ndarray:
    """Points of the envelope of the pattern, shape ``(2, K)``.

    The envelope is the locus of the points of tangency of the short-term
    ellipses, sampled at ``n`` instants across the record. Instants of
    nearly planar swing (ellipticity below :data:`ENVELOPE_MIN_ELLIPTICITY`,
    an axis ratio below about 1:50) are skipped: their degenerate ellipse
    touches the envelope only at its corners.
    """
    omega = _main_frequency(traj)
    f = _interpolants(traj)
    span = (float(traj.t[0]), float(traj.t[-1]))
    ts = np.linspace(traj.t[0], traj.t[-1], n)
    # near-planar instants touch the envelope only at its corners; skip them
    pts = [
        _tangency(f, t, omega, span)
        for t in ts
        if abs(_ellipticity(f, t, omega)) > ENVELOPE_MIN_ELLIPTICITY
    ]
    return np.concatenate(pts, axis=1) if pts else np.zeros((2, 0))
