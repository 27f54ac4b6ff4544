"""The resonant slow flow: 1:1 internal resonance with detuning κ/2.

The paper's multiple-scales solution treats the x and y oscillations as
*non-resonant*. Its denominators ``2b² − a² − 4κ`` and ``2a² − b² + 4κ``
betray that the two frequencies, ``1 − κ/2`` and ``1``, are close: for
small κ they are in 1:1 resonance, and the right theory averages over the
fast phase with both oscillators at the same carrier frequency.

Write ``x = Re(A e^{it})``, ``y = Re(B e^{it})`` with slowly varying complex
amplitudes. Averaging ``eq:simplified equations`` at cubic order gives

    dA/dt = −(i/4) [2κ A + |A|² A + Ā B²]
    dB/dt = −(i/4) [|B|² B + B̄ A²]

(the cross terms ``|B|² A`` cancel, which is why the paper's σ_x has no b²).
Here ``κ/2`` is the first-order value of the linear detuning
``δ = 1 − sqrt(1 − κ)`` between the radial and azimuthal frequencies. The
code uses the exact ``δ`` (that is, ``κ`` below is replaced by ``2δ``): it
costs nothing and removes an ``O(κ²)`` error of about ``κ/4`` relative in T.
With ``p = |A|²``, ``q = |B|²``, ``ψ = 2(arg B − arg A)`` this is a
one-degree-of-freedom Hamiltonian system,

    H = κ p − ½ p q (1 − cos ψ),   dψ/dt = ∂H/∂p,   dp/dt = −∂H/∂ψ,

with ``N = p + q`` conserved. Released from rest, ``A(0) = x0``,
``B(0) = y0``, ``ψ(0) = 0`` and ``H = κ p0``. Then
``dp/dt = sqrt(κ (p − p0)(p1 − p)(p − p2))`` with ``p1, p2`` the roots of
``p² − (N − κ) p − κ p0 = 0``, and the modulation period is the complete
elliptic integral

    T = 4 K(m) / sqrt(κ (p1 − p2)),   m = (p1 − p0) / (p1 − p2).

For ``N ≪ κ`` this reduces to the paper's ``T = 4π/(a² − b² + 2κ)``
(``eq:T``); as ``κ → 0`` it grows without bound, as the numerics do, where
the paper's formula stays finite.
"""

from __future__ import annotations

import math

import numpy as np

from ..params import check_finite, check_kappa
from ..records import Modulation, Trajectory

__all__ = [
    "detuning",
    "rhs",
    "hamiltonian",
    "period",
    "solve",
    "trajectory",
    "predict",
    "validity",
    "theory_trajectory",
    "N_SAMPLES",
]

#: Samples per modulation period for the Fourier coefficients of A(t), B(t).
N_SAMPLES = 2048


def _check(kappa, x0, y0):
    kappa = check_kappa(kappa)
    x0, y0 = check_finite("x0", x0), check_finite("y0", y0)
    if x0 * x0 + y0 * y0 >= 0.25:
        raise ValueError(
            "the slow flow is a weakly nonlinear (small-amplitude) theory: it needs "
            f"x0**2 + y0**2 < 0.25; got x0={x0!r}, y0={y0!r}"
        )
    return kappa, x0, y0


def detuning(kappa: float) -> float:
    """Linear detuning ``δ = 1 − sqrt(1 − κ) = κ/2 + κ²/8 + …``."""
    kappa = check_kappa(kappa)
    return 1 - math.sqrt(1 - kappa)


def rhs(A: complex, B: complex, delta: float) -> tuple[complex, complex]:
    """Right-hand side ``(dA/dt, dB/dt)`` of the averaged equations.

    ``delta`` is the detuning :func:`detuning` (``κ/2`` to first order).
    """
    dA = -0.25j * (4 * delta * A + abs(A) ** 2 * A + np.conj(A) * B * B)
    dB = -0.25j * (abs(B) ** 2 * B + np.conj(B) * A * A)
    return dA, dB


def hamiltonian(A, B, delta):
    """``H = 2δ p − ½ p q (1 − cos ψ)``, written without the phase ψ.

    ``p q cos ψ = Re(Ā² B²)``, so ``H = 2δ|A|² − ½(|A|²|B|² − Re(Ā² B²))``.
    """
    A, B = np.asarray(A), np.asarray(B)
    p, q = np.abs(A) ** 2, np.abs(B) ** 2
    return 2 * delta * p - 0.5 * (p * q - np.real(np.conj(A) ** 2 * B**2))


def _roots(kappa, p0, N):
    disc = math.sqrt((N - kappa) ** 2 + 4 * kappa * p0)
    return ((N - kappa) + disc) / 2, ((N - kappa) - disc) / 2


def period(kappa: float, x0: float, y0: float) -> float | None:
    """Modulation period ``T`` of the slow flow (complete elliptic integral).

    Returns ``None`` when there is no modulation: ``kappa = 0`` (the motion
    stays planar) or a release on an axis (``x0 = 0`` or ``y0 = 0``).
    """
    from scipy.special import ellipk

    kappa, x0, y0 = _check(kappa, x0, y0)
    if kappa == 0 or x0 == 0 or y0 == 0:
        return None
    k2 = 2 * detuning(kappa)
    p0, N = x0 * x0, x0 * x0 + y0 * y0
    p1, p2 = _roots(k2, p0, N)
    m = (p1 - p0) / (p1 - p2)
    return float(4 * ellipk(m) / math.sqrt(k2 * (p1 - p2)))


def solve(kappa: float, x0: float, y0: float, t) -> tuple[np.ndarray, np.ndarray]:
    """Integrate the slow flow from release at rest; return ``A(t), B(t)``.

    Uses ``solve_ivp`` (DOP853, rtol 1e-12) on the four real components.
    """
    from scipy.integrate import solve_ivp

    kappa, x0, y0 = _check(kappa, x0, y0)
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or len(t) < 1 or t[0] < 0 or np.any(np.diff(t) <= 0):
        raise ValueError("t must be a non-empty increasing 1-D array of times >= 0")

    delta = detuning(kappa)

    def f(_, s):
        dA, dB = rhs(s[0] + 1j * s[1], s[2] + 1j * s[3], delta)
        return [dA.real, dA.imag, dB.real, dB.imag]

    t_span = (0.0, float(t[-1]) if t[-1] > 0 else 1.0)
    sol = solve_ivp(f, t_span, [x0, 0.0, y0, 0.0], "DOP853", t_eval=t, rtol=1e-12, atol=1e-15)
    if sol.status != 0:  # pragma: no cover - smooth, bounded flow
        raise RuntimeError(f"slow-flow integration failed: {sol.message}")
    return sol.y[0] + 1j * sol.y[1], sol.y[2] + 1j * sol.y[3]


def trajectory(kappa: float, x0: float, y0: float, t) -> tuple[np.ndarray, np.ndarray]:
    """The slow-flow approximation ``x = Re(A e^{it})``, ``y = Re(B e^{it})``."""
    t = np.asarray(t, dtype=float)
    A, B = solve(kappa, x0, y0, t)
    phase = np.exp(1j * t)
    return np.real(A * phase), np.real(B * phase)


def predict(kappa: float, x0: float, y0: float) -> Modulation:
    """The slow flow's prediction of every :class:`Modulation` field.

    ``T`` is the elliptic-integral period. Over one period the amplitudes are
    ``A(t) = e^{iΩ_A t} Σ_k c_k e^{2πikt/T}`` (likewise ``B``), so the x
    spectrum has lines at ``1 + Ω_A + 2πk/T``. The strongest is σ_x, the
    next at ``2σ_y − σ_x`` is σ_x′, and ζ_x is their signed amplitude ratio,
    exactly as :func:`pendulum.modulation` reads them off a simulation.
    ``Δσ = π/T`` holds exactly in the slow flow.

    Parameters
    ----------
    kappa : float
        ``0 <= kappa < 1``.
    x0, y0 : float
        Release point, ``x0**2 + y0**2 < 0.25``.

    Returns
    -------
    Modulation
        ``source="slowflow"``. With ``kappa = 0`` there is no modulation:
        ``period`` is ``None``, ``delta_sigma`` 0 and ζ 0, as in the numerics.
    """
    kappa, x0, y0 = _check(kappa, x0, y0)
    meta = {"kappa": kappa, "x0": x0, "y0": y0}
    if x0 == 0 and y0 == 0:
        raise ValueError("x0 and y0 are both zero: the bob never moves")
    if x0 == 0 or y0 == 0:  # a swing along one axis: no modulation
        s = 1 - (kappa / 2 if y0 == 0 else 0) - (x0 * x0 + y0 * y0) / 4
        return Modulation(
            sigma_x=s if x0 else None, sigma_x_side=None, sigma_y=s if y0 else None,
            sigma_y_side=None, delta_sigma=None, zeta_x=0.0 if x0 else None,
            zeta_y=0.0 if y0 else None, period=None, source="slowflow", meta=meta,
        )  # fmt: skip
    p0, q0 = x0 * x0, y0 * y0
    if kappa == 0:  # H = 0 keeps psi = 0: planar, p and q constant
        s = 1 - (p0 + q0) / 4  # alpha' = beta' = -(p + q)/4
        return Modulation(s, None, s, None, 0.0, 0.0, 0.0, None, source="slowflow", meta=meta)
    T = period(kappa, x0, y0)
    t = np.arange(N_SAMPLES) * (T / N_SAMPLES)
    A, B = solve(kappa, x0, y0, t)
    p = np.abs(A) ** 2
    q_cos = np.real(np.conj(A) ** 2 * B**2) / p  # q cos(psi); p >= p0 > 0
    omega_a = -0.25 * (4 * detuning(kappa) + np.mean(p) + np.mean(q_cos))
    omega_m = 2 * math.pi / T
    omega_b = omega_a + omega_m / 2  # <psi'>/2 = pi/T
    ca = np.fft.fft(A * np.exp(-1j * omega_a * t)) / N_SAMPLES
    cb = np.fft.fft(B * np.exp(-1j * omega_b * t)) / N_SAMPLES
    k = np.fft.fftfreq(N_SAMPLES, d=1.0 / N_SAMPLES).astype(int)
    ka, kb = k[np.argmax(np.abs(ca))], k[np.argmax(np.abs(cb))]
    sx = 1 + omega_a + ka * omega_m
    sy = 1 + omega_b + kb * omega_m
    ds = sy - sx

    def coef(c, kk):
        return c[kk % N_SAMPLES]

    def signed(c, side, main):
        r = coef(c, side) / coef(c, main)
        return float(np.sign(r.real) * abs(r)) if r.real != 0 else float(abs(r))

    # Side lines at 2 sigma_y - sigma_x = sigma_x + 2 ds and 2 sigma_x - sigma_y.
    kx_side = ka + int(round(2 * ds / omega_m))
    ky_side = kb - int(round(2 * ds / omega_m))
    meta.update(
        omega_a=float(omega_a), omega_b=float(omega_b), coefficients_a=ca, coefficients_b=cb
    )
    return Modulation(
        sigma_x=float(sx),
        sigma_x_side=float(1 + omega_a + kx_side * omega_m),
        sigma_y=float(sy),
        sigma_y_side=float(1 + omega_b + ky_side * omega_m),
        delta_sigma=float(ds),
        zeta_x=signed(ca, kx_side, ka),
        zeta_y=signed(cb, ky_side, kb),
        period=float(math.pi / abs(ds)),
        source="slowflow",
        meta=meta,
    )


def validity(kappa, x0, y0) -> str | None:
    """``None`` when :func:`predict` has an answer at this release, else the short reason."""
    try:
        kappa, x0, y0 = _check(kappa, x0, y0)
    except ValueError as exc:
        return f"invalid input: {exc}"
    if x0 == 0 and y0 == 0:
        return "the bob is released at rest at the origin: nothing to predict"
    return None


def theory_trajectory(kappa, x0, y0, t) -> Trajectory:
    """:func:`trajectory` as a :class:`~pendulum.records.Trajectory` (``model="slowflow"``).

    The velocities are the time derivatives of ``x = Re(A e^{it})``,
    ``y = Re(B e^{it})``: ``vx = Re((i A + dA/dt) e^{it})``, likewise ``vy``.
    This is what ``pendulum.theory.get("slowflow").trajectory`` returns.
    """
    kappa, x0, y0 = _check(kappa, x0, y0)
    t = np.asarray(t, dtype=float)
    A, B = solve(kappa, x0, y0, t)
    dA, dB = rhs(A, B, detuning(kappa))
    phase = np.exp(1j * t)
    return Trajectory(
        t=t,
        x=np.real(A * phase),
        y=np.real(B * phase),
        vx=np.real((1j * A + dA) * phase),
        vy=np.real((1j * B + dB) * phase),
        X=None,
        vX=None,
        model="slowflow",
        kappa=kappa,
        gamma=math.nan,
        x0=x0,
        y0=y0,
        vx0=0.0,
        vy0=0.0,
        backend="theory",
        tol=0.0,
    )
