"""The slow flow's phase portrait against the slow flow integrated in time.

The portrait (:mod:`pendulum.theory.slowflow.portrait`) draws the release
orbit as a level curve of the reduced Hamiltonian ``H(p, psi)``. Here the
averaged equations (:func:`pendulum.theory.slowflow.rhs`, in ``A, B``) are
integrated with SciPy, independently of the portrait's formulas, and mapped to
``(psi, p)``: the integrated orbit must lie on the drawn curve, on the drawn
level, and the level must be the package's conserved Hamiltonian.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from pendulum.theory import slowflow as sf
from pendulum.theory.slowflow import portrait as sp_


def integrate(kappa, x0, y0, t_end, model="reduced", n=4000):
    delta = sf.detuning(kappa)

    def f(_t, u):
        A, B = u[0] + 1j * u[1], u[2] + 1j * u[3]
        dA, dB = sf.rhs(A, B, delta, model=model)
        return [dA.real, dA.imag, dB.real, dB.imag]

    t = np.linspace(0.0, t_end, n)
    sol = solve_ivp(
        f, (0.0, t_end), [x0, 0.0, y0, 0.0], t_eval=t, rtol=1e-12, atol=1e-15, method="DOP853"
    )
    assert sol.success
    A, B = sol.y[0] + 1j * sol.y[1], sol.y[2] + 1j * sol.y[3]
    return t, A, B


def to_portrait(A, B):
    N = np.abs(A) ** 2 + np.abs(B) ** 2
    P = np.abs(A) ** 2 / N
    psi = np.angle((B / A) ** 2)  # 2 (arg B - arg A), wrapped to (-pi, pi]
    return N, P, psi


@pytest.mark.parametrize("model", ["reduced", "sphere"])
@pytest.mark.parametrize("release", [(0.01, 0.1, 0.2), (0.01, 0.04, 0.08), (0.003, 0.05, 0.02)])
def test_release_orbit_is_the_integrated_slow_flow(release, model):
    kappa, x0, y0 = release
    por = sp_.portrait(kappa, x0, y0, model=model)
    T = sf.period(kappa, x0, y0, model=model)
    t, A, B = integrate(kappa, x0, y0, 1.3 * T, model=model)
    N, P, psi = to_portrait(A, B)
    g = sf.COEFFICIENTS[model].coupling
    # the conserved quantities of the time integration, in portrait units
    h_int = sf.hamiltonian(A, B, sf.detuning(kappa), model=model) / (2 * g * N**2)
    assert np.max(np.abs(N / por.N - 1)) < 1e-9
    assert np.max(np.abs(h_int - por.release_h)) < 1e-6
    # the drawn level: the portrait's Hamiltonian on the drawn curve equals the integration's
    assert np.max(np.abs(sp_.level(por.release_P, por.release_psi, por.mu) - h_int[0])) < 1e-6
    # the integrated points lie on the drawn curve (P as a function of psi)
    drawn = sp_.release_curve(por.mu, por.release_P[por.release_psi.size // 2], psi)
    assert np.max(np.abs(drawn - P)) < 1e-6
    # the whole curve is swept: psi turns through all angles, P from P0 to P1 (closed form)
    assert psi.min() < -3.1 and psi.max() > 3.1
    orb = sf.orbit(kappa, x0, y0, model=model)
    assert abs(P.min() - orb.p0) < 1e-6 and abs(P.max() - orb.p1) < 1e-5
    assert abs(por.release_P.max() - orb.p1) < 1e-9


def test_release_level_is_outside_the_separatrix():
    por = sp_.portrait(0.01, 0.1, 0.2)
    assert por.release_h > 0  # the separatrix is the level h = 0
    assert np.all(np.abs(sp_.level(por.separatrix_P, por.separatrix_psi, por.mu)) < 1e-12)
    # it passes through P = 0 where cos psi = 1 - mu, and ends there
    assert abs(np.min(np.abs(por.separatrix_psi)) - math.acos(1 - por.mu)) < 0.01


@pytest.mark.parametrize("model", ["reduced", "sphere"])
def test_kappa_zero_release_is_a_fixed_point(model):
    por = sp_.portrait(0.0, 0.1, 0.2, model=model)
    assert por.fixed and por.mu == 0
    assert por.release_psi.tolist() == [0.0] and abs(por.release_P[0] - 0.2) < 1e-15
    t, A, B = integrate(0.0, 0.1, 0.2, 2000.0, model=model, n=200)
    N, P, psi = to_portrait(A, B)
    assert np.max(np.abs(P - 0.2)) < 1e-10 and np.max(np.abs(psi)) < 1e-10


def test_release_orbit_closes_on_the_zero_level_as_kappa_goes_to_zero():
    """kappa -> 0: the release level -> 0 (the separatrix's), the period -> infinity."""
    gaps, periods = [], []
    for kappa in (0.01, 0.001, 1e-4, 1e-5):
        por = sp_.portrait(kappa, 0.1, 0.2)
        assert por.mu == pytest.approx(sf.detuning(kappa) / (0.25 * 0.05), rel=1e-12)
        assert por.release_h == pytest.approx(por.mu * 0.2, rel=1e-12)
        # at psi = pi the separatrix is at 1 - mu/2 and the release orbit just beyond it
        top = sp_.release_curve(por.mu, 0.2, math.pi)
        gaps.append(float(top - (1 - por.mu / 2)))
        periods.append(sf.period(kappa, 0.1, 0.2))
    assert all(g > 0 for g in gaps)
    # the gap is mu P0 / 2 to first order in mu, so it goes to zero with kappa
    assert gaps[-1] == pytest.approx(sp_.portrait(1e-5, 0.1, 0.2).mu * 0.2 / 2, rel=1e-3)
    assert np.all(np.diff(periods) > 0)


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"kappa": -0.1}, "kappa"),
        ({"kappa": 1.0}, "kappa"),
        ({"n_psi": 3}, "n_psi"),
        ({"x0": 0.0, "y0": 0.0}, "x0"),
    ],
)
def test_bad_input(kwargs, name):
    args = {"kappa": 0.01, "x0": 0.1, "y0": 0.2, **kwargs}
    with pytest.raises(ValueError, match=name):
        sp_.portrait(args.pop("kappa"), args.pop("x0"), args.pop("y0"), **args)


def test_figure_draws_the_portrait():
    import matplotlib.pyplot as plt

    from pendulum import plots

    fig, axes = plots.phase_portrait([sp_.portrait(k, 0.1, 0.2) for k in (0.01, 0.0)])
    try:
        assert len(axes) == 2
        por = sp_.portrait(0.01, 0.1, 0.2)
        orbit = [ln for ln in axes[0].lines if ln.get_label() == "release orbit"][0]
        assert np.allclose(orbit.get_ydata(), por.release_P)
        assert not [ln for ln in axes[1].lines if ln.get_label() == "release orbit"]
        assert [ln for ln in axes[1].lines if ln.get_label() == "fixed points"]
    finally:
        plt.close(fig)
    with pytest.raises(ValueError, match="portraits"):
        plots.phase_portrait(())
