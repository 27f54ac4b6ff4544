"""The resonant slow flow: 1:1 internal resonance with detuning κ/2, in closed form.

The paper's multiple-scales solution treats the x and y oscillations as
*non-resonant*. Its denominators ``2b² − a² − 4κ`` and ``2a² − b² + 4κ``
betray that the two frequencies, ``1 − κ/2`` and ``1``, are close: for
small κ they are in 1:1 resonance, and the right theory averages over the
fast phase with both oscillators at the same carrier frequency.

Write ``x = Re(A e^{it})``, ``y = Re(B e^{it})`` with slowly varying complex
amplitudes. Averaging a model's equations at cubic order
(:mod:`pendulum.theory.slowflow.derivation`) gives

    dA/dt = −i [δ A + s |A|² A + c |B|² A + g Ā B²]
    dB/dt = −i [s |B|² B + c |A|² B + g B̄ A²]

with, for the reduced model (the paraboloid of the paper's Eq. (18),
``eq:simplified equations``), ``(s, c, g) = (1/4, 0, 1/4)`` (the cross terms
``|B|² A`` cancel, which is why the paper's σ_x has no b²), and for the
``sphere`` model ``(1/16, −1/8, 3/16)``. Averaging gives ``δ = κ/2``; the
code uses the exact linear detuning ``δ = 1 − sqrt(1 − κ)`` between the two
linear frequencies: it costs nothing and removes an ``O(κ²)`` error of about
``κ/4`` relative in T.

With ``p = |A|²``, ``q = |B|²``, ``ψ = 2(arg B − arg A)`` and ``N = p + q``
conserved, this is a one-degree-of-freedom Hamiltonian system; since
``s − c = g`` for both models,

    K = δ p − g p q (1 − cos ψ).

Released from rest, ``A(0) = x0``, ``B(0) = y0``, ``ψ(0) = 0`` and
``K = δ p0``. Then ``(dp/dt)² = 8 g δ (p − p0)(p1 − p)(p − p2)`` with
``p1 > p0 > 0 > p2`` the roots of ``p² − (N − k) p − k p0 = 0``,
``k = δ/(2g)``, and

    p(t) = p1 − (p1 − p0) sn²(w | m),   w = ν (t − T/2),   ν = sqrt(2 g δ (p1 − p2)),
    T = 2 K(m) / ν,   m = (p1 − p0) / (p1 − p2)

(``sn`` a Jacobi elliptic function, ``K`` the complete elliptic integral of
the first kind). The phases follow in closed form too:
``d(arg A)/dt = −(s N + δ p0 / p)``, whose integral is an elliptic integral
of the third kind, and ``B e^{−i arg A} = ±sqrt((p1 − p)(p − p2)/p) +
i sqrt(k (p − p0)/p)`` (sign ``+`` in the first half of each period). So
every quantity is evaluated at a fixed cost, whatever κ: nothing is
integrated over the period, which grows like ``κ^(−1/2)`` as κ → 0.

For ``N ≪ κ`` the reduced model's ``T`` reduces to the paper's
``T = 4π/(a² − b² + 2κ)`` (Eq. (40), ``eq:T``); as ``κ → 0`` it grows without
bound, as the numerics do, where the paper's formula stays finite. The
sphere's reduced Hamiltonian is ``3/4`` of the paraboloid's with the detuning
scaled by ``4/3``, so its period is ``(4/3)`` times the paraboloid's at
detuning ``4δ/3``.

This module holds numbers only (no SymPy). :data:`COEFFICIENTS` is the
result of :func:`pendulum.theory.slowflow.derivation.coefficients`; the tests
re-derive it from the models' Lagrangians.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..._checks import plain
from ...records import Modulation, Trajectory
from .common import COEFFICIENTS, MODELS, SOURCE, Coefficients, check_release, detuning
from .common import coefficients as _coefficients

__all__ = [
    "MODELS",
    "COEFFICIENTS",
    "Coefficients",
    "Orbit",
    "detuning",
    "rhs",
    "hamiltonian",
    "period",
    "orbit",
    "solve",
    "trajectory",
    "predict",
    "validity",
    "period_tolerance",
    "theory_trajectory",
    "N_SAMPLES",
]

#: Samples per modulation period for the Fourier coefficients of A(t), B(t).
N_SAMPLES = 2048

#: Smallest ``1 − m`` (elliptic parameter) evaluated: closer to the separatrix
#: (a release within about 1e-7 of the y axis, relative) double precision
#: cannot resolve the orbit.
_M1_MIN = 1e-14


def rhs(A: complex, B: complex, delta: float, *, model: str = "reduced"):
    """Right-hand side ``(dA/dt, dB/dt)`` of the averaged equations.

    ``delta`` is the detuning :func:`detuning` (``κ/2`` to first order).
    """
    c = _coefficients(model)
    pa, pb = np.abs(A) ** 2, np.abs(B) ** 2
    dA = -1j * (
        (delta + c.self_phase * pa + c.cross_phase * pb) * A + c.coupling * np.conj(A) * B * B
    )
    dB = -1j * ((c.self_phase * pb + c.cross_phase * pa) * B + c.coupling * np.conj(B) * A * A)
    return dA, dB


def hamiltonian(A, B, delta, *, model: str = "reduced"):
    """``H = 2K = 2δ p − 2g p q (1 − cos ψ)``, written without the phase ψ.

    ``p q cos ψ = Re(Ā² B²)``, so ``H = 2δ|A|² − 2g(|A|²|B|² − Re(Ā² B²))``
    (for the reduced model ``2g = 1/2``). Conserved by :func:`rhs`.
    """
    g = _coefficients(model).coupling
    A, B = np.asarray(A), np.asarray(B)
    p, q = np.abs(A) ** 2, np.abs(B) ** 2
    return 2 * delta * p - 2 * g * (p * q - np.real(np.conj(A) ** 2 * B**2))


@dataclass(frozen=True)
class Orbit:
    """The slow flow's orbit for a release from rest, in closed form.

    The orbit is computed in units of the conserved action ``N = x0² + y0²``:
    ``p = |A|²/N``, time ``N t`` and detuning ``δ/N``, so that neither tiny
    amplitudes nor tiny κ under- or overflow.

    Attributes
    ----------
    kappa, x0, y0 : float
        The release.
    model : str
        ``"reduced"`` or ``"sphere"``.
    delta : float
        Linear detuning (:func:`detuning`).
    N : float
        ``|A|² + |B|²``, conserved.
    p0, p1, p2 : float
        In units of ``N``: ``x0²/N`` and the other two roots of the cubic
        ``(dp/dt)² = 8 g δ (p − p0)(p1 − p)(p − p2)``.
    dp : float
        ``p1 − p0`` (units of ``N``), the exchange of ``|A|²``, kept apart: it
        can be far below the round-off of ``p1``.
    m, m1 : float
        Elliptic parameter ``m = (p1 − p0)/(p1 − p2)`` and ``1 − m``.
    nu : float
        ``dw/dt = N sqrt(2 g (δ/N) (p1 − p2))`` (physical time).
    K : float
        ``K(m)``.
    period : float
        Modulation period ``T = 2K/ν``.
    omega_a, omega_b : float
        Mean rotation rates of ``arg A`` and ``arg B`` (``ω_b = ω_a + π/T``).
    """

    kappa: float
    x0: float
    y0: float
    model: str
    delta: float
    N: float
    p0: float
    p1: float
    p2: float
    dp: float
    m: float
    m1: float
    nu: float
    K: float
    period: float
    omega_a: float
    omega_b: float
    _nu_n: float
    _period_n: float
    _pi_complete: float
    _coef: Coefficients

    def _half(self, w):
        """``p, sn, cn, dn`` and ``∫ dw/(1 − n sn²)`` from ``w = −K`` for ``|w| <= K``."""
        from scipy.special import ellipj, elliprf, elliprj

        sn, cn, dn, _ = ellipj(w, self.m)
        cn = np.abs(cn)  # cn >= 0 on [-K, K]; guards round-off at the ends
        dp = self.dp
        p = self.p0 + dp * cn * cn  # = p1 - dp sn^2, written so it stays >= p0
        n = dp / self.p1
        s2, c2, d2 = sn * sn, cn * cn, dn * dn
        # Carlson: Pi(n; phi | m) = s RF(c^2, d^2, 1) + (n/3) s^3 RJ(c^2, d^2, 1, 1 - n s^2)
        pi = sn * elliprf(c2, d2, 1.0) + n / 3 * sn * s2 * elliprj(c2, d2, 1.0, p / self.p1)
        return p, sn, cn, dn, pi + self._pi_complete

    def rotating_amplitudes(self, t) -> tuple[np.ndarray, np.ndarray]:
        """``A(t) e^{−iω_a t}`` and ``B(t) e^{−iω_b t}``: periodic with period ``T``.

        Computed without the mean rotation, which at tiny κ amounts to a huge
        phase (``ω_a T`` grows like ``κ^(−1/2)``); the periodic parts stay exact.
        """
        t = np.asarray(t, dtype=float)
        Tn, nu = self._period_n, self._nu_n
        j = np.floor(t / self.period)
        tau = np.clip(self.N * t - j * Tn, 0.0, Tn)  # time since the last release, units 1/N
        w = np.clip(nu * (tau - Tn / 2), -self.K, self.K)
        p, sn, cn, dn, pi = self._half(w)
        c = self._coef
        dn_ = self.delta / self.N  # detuning in units of N
        # arg A - omega_a t = -delta p0 (int_0^t dt/p - t <1/p>), with
        # int_0^tau dt/p = pi / (nu p1) and <1/p> = 2 Pi(n|m) / (nu p1 T).
        periodic = (pi - 2 * self._pi_complete * tau / Tn) / (nu * self.p1)
        ea = np.exp(-1j * dn_ * self.p0 * periodic)
        k = dn_ / (2 * c.coupling)
        dp = self.dp
        # B e^{-i arg A} = sqrt(q) e^{i psi/2}: real part sqrt((p1 - p)(p - p2)/p), positive
        # in the first half period, imaginary part sqrt(k (p - p0)/p) >= 0; it changes
        # sign from one period to the next, which e^{-i pi t/T} undoes.
        re = -sn * dn * np.sqrt(dp * (self.p1 - self.p2) / p)
        im = cn * np.sqrt(k * dp / p)
        eb = ea * np.exp(-1j * math.pi * tau / Tn)
        # A -> -A and B -> -B are symmetries of the flow: the signs of the release.
        r = math.sqrt(self.N)
        sa, sb = math.copysign(r, self.x0), math.copysign(r, self.y0)
        return sa * np.sqrt(p) * ea, sb * (re + 1j * im) * eb

    def amplitudes(self, t) -> tuple[np.ndarray, np.ndarray]:
        """``A(t)`` and ``B(t)`` at the times ``t`` (any real times), in closed form."""
        t = np.asarray(t, dtype=float)
        ra, rb = self.rotating_amplitudes(t)
        return ra * np.exp(1j * self.omega_a * t), rb * np.exp(1j * self.omega_b * t)


def orbit(kappa: float, x0: float, y0: float, *, model: str = "reduced") -> Orbit:
    """The closed-form :class:`Orbit` of the slow flow released from rest at ``(x0, y0)``.

    Needs ``kappa > 0`` and ``x0 y0 != 0`` (otherwise there is no modulation;
    :func:`predict` handles those cases).

    Raises
    ------
    ValueError
        For invalid input, for ``kappa = 0`` or a release on an axis, and for a
        release so close to the y axis that double precision cannot resolve
        its orbit (the message gives the smallest usable ``|x0|``).
    """
    from scipy.special import ellipkm1, elliprf, elliprj

    coef = _coefficients(model)
    kappa, x0, y0 = check_release(kappa, x0, y0)
    if kappa == 0 or x0 == 0 or y0 == 0:
        raise ValueError(
            "the slow flow has no modulation orbit at kappa = 0 or for a release on an axis; "
            f"got kappa={plain(kappa, exact=True)}, x0={plain(x0, exact=True)}, "
            f"y0={plain(y0, exact=True)}"
        )
    delta = detuning(kappa)
    g = coef.coupling
    r = math.hypot(x0, y0)
    N = r * r
    # Units of N: p0 + q0 = 1 (to round-off), detuning delta/N, time N t.
    p0, q0 = (x0 / r) ** 2, (y0 / r) ** 2
    for name, v, w in (("x0", x0, p0), ("y0", y0, q0)):
        if w < 2.3e-308:
            raise ValueError(
                f"{name} = {plain(v, exact=True)} is too small against the other amplitude "
                "for double "
                f"precision: ({name}/sqrt(x0**2 + y0**2))**2 underflows. Use {name} = 0 for a "
                "release on an axis"
            )
    Nn = p0 + q0
    k = delta / N / (2 * g)
    # Roots of p^2 - (N - k) p - k p0 = 0 without cancellation (p1 p2 = -k p0).
    disc = math.hypot(Nn - k, 2 * math.sqrt(k * p0))
    if Nn >= k:
        p1 = ((Nn - k) + disc) / 2
        p2 = -k * p0 / p1
    else:
        p2 = ((Nn - k) - disc) / 2
        p1 = -k * p0 / p2
    dp = q0 * p1 / (p1 + k)  # p1 - p0, from (p0 - p1)(p0 - p2) = -p0 q0
    p1 = p0 + dp
    spread = dp + (p0 - p2)  # p1 - p2
    m1 = (p0 - p2) / spread
    m = dp / spread
    if m1 < _M1_MIN:
        x0_min = r * math.sqrt(_M1_MIN * q0 * q0 / (q0 + k))
        raise ValueError(
            f"the release x0={plain(x0, exact=True)}, y0={plain(y0, exact=True)} is too close "
            "to the y axis for the "
            "slow flow in double precision (its period grows like log(1/|x0|) and the "
            f"elliptic parameter 1 - m = {m1:.3g} is below {_M1_MIN:g}); use "
            f"|x0| >= {x0_min:.2g}, or x0 = 0 for a release on the axis (no modulation)"
        )
    nu_n = math.sqrt(2 * g * spread) * math.sqrt(delta / N)
    K = float(ellipkm1(m1))
    Tn = 2 * K / nu_n
    n = dp / p1
    pi_c = float(elliprf(0.0, m1, 1.0) + n / 3 * elliprj(0.0, m1, 1.0, p0 / p1))
    omega_a_n = -coef.self_phase * Nn - (delta / N) * p0 * (2 * pi_c / (nu_n * p1)) / Tn
    T = Tn / N
    return Orbit(
        kappa=kappa,
        x0=x0,
        y0=y0,
        model=model,
        delta=delta,
        N=N,
        p0=p0,
        p1=p1,
        p2=p2,
        dp=dp,
        m=m,
        m1=m1,
        nu=nu_n * N,
        K=K,
        period=T,
        omega_a=omega_a_n * N,
        omega_b=omega_a_n * N + math.pi / T,
        _nu_n=nu_n,
        _period_n=Tn,
        _pi_complete=pi_c,
        _coef=coef,
    )


def period(kappa: float, x0: float, y0: float, *, model: str = "reduced") -> float | None:
    """Modulation period ``T = 2K(m)/ν`` of the slow flow (complete elliptic integral).

    Returns ``None`` when there is no modulation: ``kappa = 0`` (the motion
    stays planar) or a release on an axis (``x0 = 0`` or ``y0 = 0``).
    Fixed cost for every κ.
    """
    _coefficients(model)
    kappa, x0, y0 = check_release(kappa, x0, y0)
    if kappa == 0 or x0 == 0 or y0 == 0:
        return None
    return orbit(kappa, x0, y0, model=model).period


def solve(kappa: float, x0: float, y0: float, t, *, model: str = "reduced"):
    """The slow flow from release at rest: ``A(t), B(t)`` at the times ``t``.

    Closed form (:meth:`Orbit.amplitudes`); at ``kappa = 0`` or on an axis the
    amplitudes only rotate. ``t`` is a non-empty increasing 1-D array of
    times ``>= 0``.
    """
    coef = _coefficients(model)
    kappa, x0, y0 = check_release(kappa, x0, y0)
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or len(t) < 1 or not np.all(np.isfinite(t)) or t[0] < 0:
        raise ValueError("t must be a non-empty increasing 1-D array of finite times >= 0")
    if np.any(np.diff(t) <= 0):
        raise ValueError("t must be a non-empty increasing 1-D array of finite times >= 0")
    if kappa == 0 or x0 == 0 or y0 == 0:
        delta = detuning(kappa)
        p0, q0 = x0 * x0, y0 * y0
        # No exchange: |A|, |B| constant, psi stays 0 (or one amplitude is zero).
        wa = -(delta + coef.self_phase * p0 + (coef.cross_phase + coef.coupling) * q0)
        wb = -(coef.self_phase * q0 + (coef.cross_phase + coef.coupling) * p0)
        if x0 == 0 or y0 == 0:
            wa = -(delta + coef.self_phase * p0 + coef.cross_phase * q0)
            wb = -(coef.self_phase * q0 + coef.cross_phase * p0)
        return x0 * np.exp(1j * wa * t), y0 * np.exp(1j * wb * t)
    return orbit(kappa, x0, y0, model=model).amplitudes(t)


def trajectory(kappa: float, x0: float, y0: float, t, *, model: str = "reduced"):
    """The slow-flow approximation ``x = Re(A e^{it})``, ``y = Re(B e^{it})``."""
    t = np.asarray(t, dtype=float)
    A, B = solve(kappa, x0, y0, t, model=model)
    phase = np.exp(1j * t)
    return np.real(A * phase), np.real(B * phase)


def predict(kappa: float, x0: float, y0: float, *, model: str = "reduced") -> Modulation:
    """The first-order slow flow's prediction of every :class:`Modulation` field.

    ``T`` is the elliptic-integral period. Over one period the amplitudes are
    ``A(t) = e^{iω_a t} Σ_k c_k e^{2πikt/T}`` (likewise ``B``), so the x
    spectrum has lines at ``1 + ω_a + 2πk/T``. The strongest is σ_x, the
    next at ``2σ_y − σ_x`` is σ_x′, and ζ_x is their signed amplitude ratio,
    exactly as :func:`pendulum.modulation` reads them off a simulation.
    ``Δσ = π/T`` holds exactly in the slow flow. The coefficients come from
    :data:`N_SAMPLES` samples of the closed-form orbit: fixed cost for every κ.

    Parameters
    ----------
    kappa : float
        ``0 <= kappa < 1``.
    x0, y0 : float
        Release point, ``x0**2 + y0**2 < 0.25``.
    model : {"reduced", "sphere"}
        The model averaged: the paraboloid of the paper's Eq. (18) or the bob
        on a sphere (the ``sphere`` model of :func:`pendulum.simulate`).

    Returns
    -------
    Modulation
        ``source="slowflow"`` (``"slowflow-sphere"`` for the sphere). With
        ``kappa = 0`` there is no modulation: ``period`` is ``None``,
        ``delta_sigma`` 0 and ζ 0, as in the numerics.
    """
    coef = _coefficients(model)
    kappa, x0, y0 = check_release(kappa, x0, y0)
    source = SOURCE[model]
    meta = {"kappa": kappa, "x0": x0, "y0": y0, "model": model}
    if x0 == 0 and y0 == 0:
        raise ValueError("x0 and y0 are both zero: the bob never moves")
    delta = detuning(kappa)
    if x0 == 0 or y0 == 0:  # a swing along one axis: no modulation
        p0, q0 = x0 * x0, y0 * y0
        sx = 1 - delta - coef.self_phase * p0
        sy = 1 - coef.self_phase * q0
        return Modulation(
            sigma_x=sx if x0 else None, sigma_x_side=None, sigma_y=sy if y0 else None,
            sigma_y_side=None, delta_sigma=None, zeta_x=0.0 if x0 else None,
            zeta_y=0.0 if y0 else None, period=None, source=source, meta=meta,
        )  # fmt: skip
    if kappa == 0:  # K = 0 keeps psi = 0: planar, p and q constant
        s = 1 - coef.self_phase * (x0 * x0 + y0 * y0)
        return Modulation(
            sigma_x=s, sigma_x_side=None, sigma_y=s, sigma_y_side=None, delta_sigma=0.0,
            zeta_x=0.0, zeta_y=0.0, period=None, source=source, meta=meta,
        )  # fmt: skip
    orb = orbit(kappa, x0, y0, model=model)
    T = orb.period
    t = np.arange(N_SAMPLES) * (T / N_SAMPLES)
    ra, rb = orb.rotating_amplitudes(t)
    omega_a, omega_b = orb.omega_a, orb.omega_b
    omega_m = 2 * math.pi / T
    ca = np.fft.fft(ra) / N_SAMPLES
    cb = np.fft.fft(rb) / N_SAMPLES
    k = np.fft.fftfreq(N_SAMPLES, d=1.0 / N_SAMPLES).astype(int)
    ka, kb = int(k[np.argmax(np.abs(ca))]), int(k[np.argmax(np.abs(cb))])
    sx = 1 + omega_a + ka * omega_m
    sy = 1 + omega_b + kb * omega_m
    # Side lines at 2 sigma_y - sigma_x = sigma_x + 2 ds and 2 sigma_x - sigma_y;
    # 2 ds / omega_m = 1 + 2 (kb - ka) exactly.
    shift = 1 + 2 * (kb - ka)

    def signed(c, side, main):
        r = c[side % N_SAMPLES] / c[main % N_SAMPLES]
        return float(np.sign(r.real) * abs(r)) if r.real != 0 else float(abs(r))

    meta.update(
        omega_a=float(omega_a), omega_b=float(omega_b), coefficients_a=ca, coefficients_b=cb
    )
    ds = math.pi / T + (kb - ka) * omega_m  # omega_b - omega_a = pi/T exactly
    return Modulation(
        sigma_x=float(sx),
        sigma_x_side=float(sx + shift * omega_m),
        sigma_y=float(sy),
        sigma_y_side=float(sy - shift * omega_m),
        delta_sigma=float(ds),
        zeta_x=signed(ca, ka + shift, ka),
        zeta_y=signed(cb, kb - shift, kb),
        period=float(math.pi / abs(ds)),
        source=source,
        meta=meta,
    )


def period_tolerance(kappa, x0, y0) -> float:
    """Relative tolerance of the slow flow's ``T`` against a simulation: ``1e-3 + x0**2 + y0**2``.

    The cubic averaging drops terms of relative order ``N = x0**2 + y0**2``
    (the second order, :mod:`pendulum.theory.slowflow.order2`, changes T by
    about ``0.38 N`` on the paraboloid); ``1e-3`` covers a measured period.
    Where :func:`validity` says nothing, ``T`` is within this of the numerics
    of the model (``tests/test_theory_edges.py`` checks it on random releases).
    """
    return 1e-3 + float(x0) ** 2 + float(y0) ** 2


def validity(kappa, x0, y0, *, model: str = "reduced", strict: bool = False) -> str | None:
    """``None`` when :func:`predict` has an answer at this release, else the short reason.

    ``strict=True`` asks also whether the theory's own assumptions hold; the
    slow flow's (a weakly nonlinear motion, ``x0**2 + y0**2 < 0.25``, and a
    release resolved in double precision) are already input checks, so the
    answer is the same: where it is ``None``, ``T`` is within
    :func:`period_tolerance` of the numerics, for every ``0 <= kappa < 1``.
    """
    try:
        _coefficients(model)
        kappa, x0, y0 = check_release(kappa, x0, y0)
        if kappa > 0 and x0 != 0 and y0 != 0:
            orbit(kappa, x0, y0, model=model)
    except ValueError as exc:
        return f"invalid input: {exc}"
    if x0 == 0 and y0 == 0:
        return "the bob is released at rest at the origin: nothing to predict"
    return None


def theory_trajectory(kappa, x0, y0, t, *, model: str = "reduced") -> Trajectory:
    """:func:`trajectory` as a :class:`~pendulum.records.Trajectory`.

    ``model`` of the record is the theory's registry name (``"slowflow"`` or
    ``"slowflow-sphere"``). The velocities are the time derivatives of
    ``x = Re(A e^{it})``, ``y = Re(B e^{it})``: ``vx = Re((i A + dA/dt) e^{it})``,
    likewise ``vy``. This is what ``pendulum.theory.get("slowflow").trajectory``
    returns.
    """
    kappa, x0, y0 = check_release(kappa, x0, y0)
    t = np.asarray(t, dtype=float)
    A, B = solve(kappa, x0, y0, t, model=model)
    dA, dB = rhs(A, B, detuning(kappa), model=model)
    phase = np.exp(1j * t)
    return Trajectory(
        t=t,
        x=np.real(A * phase),
        y=np.real(B * phase),
        vx=np.real((1j * A + dA) * phase),
        vy=np.real((1j * B + dB) * phase),
        X=None,
        vX=None,
        model=SOURCE[model],
        kappa=kappa,
        gamma=math.nan,
        x0=x0,
        y0=y0,
        vx0=0.0,
        vy0=0.0,
        backend="theory",
        tol=0.0,
    )
