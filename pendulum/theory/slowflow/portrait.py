"""The phase portrait of the resonant slow flow: one degree of freedom, drawn whole.

With ``N = |A|² + |B|²`` fixed, the slow flow (:mod:`pendulum.theory.slowflow`)
has one degree of freedom, ``p = |A|²`` and ``ψ = 2 (arg B − arg A)``, and the
Hamiltonian (:func:`pendulum.theory.slowflow.derivation.hamiltonian_p_psi`)

``H(p, ψ) = 2δ p − 2g p (N − p)(1 − cos ψ)``,  ``dψ/dt = ∂H/∂p``, ``dp/dt = −∂H/∂ψ``.

In the units of the portrait, ``P = p/N`` in ``[0, 1]`` and
``h = H/(2 g N²)``, it depends on a single number ``μ = δ/(g N)``:

``h(P, ψ) = μ P − P (1 − P)(1 − cos ψ)``.

The orbits are its level curves. A release from rest at ``(x0, y0)`` starts at
``ψ = 0``, ``P0 = x0²/N``, on the level ``h = μ P0``. The level ``h = 0``
through ``P = 0`` (the pure ``y`` swing) is the separatrix,
``P = 1 − μ/(1 − cos ψ)``; it exists while ``μ < 2`` and encloses the
librating orbits around the centre ``(ψ, P) = (π, (1 − μ/2)/2)``. The release
orbit lies outside it (``h > 0``): ``ψ`` turns through a full ``2π`` in one
modulation period while ``P`` swings from ``P0`` (at ``ψ = 0``) to ``P1`` (at
``ψ = π``) and back.

As ``κ → 0`` so does ``μ``, and with it the release level ``μ P0``: the
release orbit closes in on the level ``h = 0``, the separatrix together with
the line ``ψ = 0``, which at ``κ = 0`` is a line of fixed points
(``dψ/dt = 2δ`` there). Near ``ψ = 0`` the orbit crawls ever more slowly, so the
modulation period grows without bound; at ``κ = 0`` the release point itself
is fixed. The release orbit is then a single point: no exchange between ``x``
and ``y``, no modulation.

Numbers only; no SymPy.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .common import check_release, coefficients, detuning

__all__ = ["Portrait", "portrait", "release_level", "release_curve", "separatrix", "level"]


@dataclass(frozen=True)
class Portrait:
    """What the figure draws, in the portrait's units (``P = |A|²/N``, ``h = H/(2gN²)``).

    Attributes
    ----------
    kappa, x0, y0 : float
        The release.
    model : str
        ``"reduced"`` or ``"sphere"``.
    N : float
        ``x0² + y0²``, the conserved action.
    mu : float
        ``δ/(g N)``, the one parameter of the portrait.
    psi : ndarray
        Grid of ``ψ`` in ``[−π, π]``.
    P : ndarray
        Grid of ``P`` in ``[0, 1]``.
    h : ndarray
        ``h`` on the grid, shape ``(len(P), len(psi))``.
    release_psi, release_P : ndarray
        The release orbit, ``P`` on the release level at each ``ψ``; a single
        point ``(0, P0)`` when the release is a fixed point (``κ = 0`` or a
        release on an axis).
    release_h : float
        The release level ``μ P0``.
    separatrix_psi, separatrix_P : ndarray
        The separatrix ``P = 1 − μ/(1 − cos ψ)``, its branch ``ψ > 0`` from
        ``P = 0`` to ``ψ = π`` (the other branch is its mirror ``ψ → −ψ``;
        empty when ``μ >= 2`` or ``μ = 0``: at ``κ = 0`` the level ``h = 0`` is
        the whole line ``ψ = 0`` of fixed points and the boundary ``P = 0, 1``).
    fixed : bool
        Whether the release is a fixed point of the slow flow.
    """

    kappa: float
    x0: float
    y0: float
    model: str
    N: float
    mu: float
    psi: np.ndarray
    P: np.ndarray
    h: np.ndarray
    release_psi: np.ndarray
    release_P: np.ndarray
    release_h: float
    separatrix_psi: np.ndarray
    separatrix_P: np.ndarray
    fixed: bool


def level(P, psi, mu: float):
    """``h(P, ψ) = μ P − P (1 − P)(1 − cos ψ)``, the reduced Hamiltonian in portrait units."""
    P, psi = np.asarray(P, dtype=float), np.asarray(psi, dtype=float)
    return mu * P - P * (1 - P) * (1 - np.cos(psi))


def _mu(kappa, x0, y0, model):
    kappa, x0, y0 = check_release(kappa, x0, y0)
    coef = coefficients(model)
    N = x0 * x0 + y0 * y0
    if N == 0:
        raise ValueError("x0 and y0 are both 0: there is no motion to draw; give x0**2 + y0**2 > 0")
    return kappa, x0, y0, N, detuning(kappa) / (coef.coupling * N)


def release_level(kappa: float, x0: float, y0: float, *, model: str = "reduced") -> float:
    """The release's level ``h = μ P0`` (``ψ = 0`` at a release from rest)."""
    kappa, x0, y0, N, mu = _mu(kappa, x0, y0, model)
    return mu * x0 * x0 / N


def release_curve(mu: float, P0: float, psi):
    """``P(ψ)`` on the release level ``h = μ P0``: the positive root of a quadratic.

    ``h = μ P0`` reads ``s P² + (μ − s) P − μ P0 = 0`` with ``s = 1 − cos ψ``;
    the roots have product ``−μ P0/s < 0``, so exactly one is positive. It is
    evaluated in the form free of cancellation on each side of ``s = μ``.
    """
    psi = np.asarray(psi, dtype=float)
    s = 2 * np.sin(psi / 2) ** 2  # 1 - cos psi, without cancellation near psi = 0
    b = mu - s
    root = np.sqrt(b * b + 4 * s * mu * P0)
    with np.errstate(divide="ignore", invalid="ignore"):
        plus = np.where(b > 0, 2 * mu * P0 / (b + root), (root - b) / (2 * np.where(s > 0, s, 1)))
    return np.where(s > 0, plus, P0)


def separatrix(mu: float, psi):
    """``P = 1 − μ/(1 − cos ψ)`` on the separatrix, NaN where it leaves ``[0, 1]``."""
    psi = np.asarray(psi, dtype=float)
    s = 2 * np.sin(psi / 2) ** 2
    with np.errstate(divide="ignore", invalid="ignore"):
        P = 1 - mu / s
    return np.where((P >= 0) & (P <= 1) & (mu > 0), P, np.nan)


def portrait(
    kappa: float, x0: float, y0: float, *, model: str = "reduced", n_psi: int = 241, n_P: int = 121
) -> Portrait:
    """The slow flow's phase portrait at the release ``(x0, y0)`` and coupling ``kappa``.

    Parameters
    ----------
    kappa : float
        Asymmetry, ``0 <= kappa < 1``.
    x0, y0 : float
        The release from rest; ``x0**2 + y0**2 > 0``.
    model : {"reduced", "sphere"}
        The slow flow's model (the portrait's form is the same; ``g`` differs).
    n_psi, n_P : int
        Grid sizes of the level curves (at least 16 each).

    Returns
    -------
    Portrait

    Raises
    ------
    ValueError
        For invalid parameters (named, with the valid range).
    """
    for name, v in (("n_psi", n_psi), ("n_P", n_P)):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < 16:
            raise ValueError(f"{name} = {v!r} must be an integer >= 16")
    kappa, x0, y0, N, mu = _mu(kappa, x0, y0, model)
    P0 = x0 * x0 / N
    psi = np.linspace(-math.pi, math.pi, int(n_psi))
    P = np.linspace(0.0, 1.0, int(n_P))
    h = level(P[:, None], psi[None, :], mu)
    fixed = mu == 0 or x0 == 0 or y0 == 0
    if fixed:
        rpsi, rP = np.array([0.0]), np.array([P0])
    else:
        rpsi = np.linspace(-math.pi, math.pi, 721)
        rP = release_curve(mu, P0, rpsi)
    if 0 < mu < 2:
        # the branch psi > 0, from P = 0 (cos psi = 1 - mu) to psi = pi (P = 1 - mu/2)
        sP = np.linspace(0.0, 1 - mu / 2, 400)
        spsi = np.arccos(np.clip(1 - mu / (1 - sP), -1.0, 1.0))
    else:
        sP, spsi = np.empty(0), np.empty(0)
    return Portrait(
        kappa=kappa,
        x0=x0,
        y0=y0,
        model=model,
        N=N,
        mu=mu,
        psi=psi,
        P=P,
        h=h,
        release_psi=rpsi,
        release_P=rP,
        release_h=mu * P0,
        separatrix_psi=spsi,
        separatrix_P=sP,
        fixed=bool(fixed),
    )
