"""Params: dimensionless groups, unit conversion and validation."""

import math

import pytest

from pendulum import Params


def test_groups_from_physical_quantities():
    p = Params(l=0.8, m=0.5, k=300.0, M_star=0.04, g=9.8)
    assert p.kappa == pytest.approx(0.5 * 9.8 / (300.0 * 0.8), rel=1e-15)
    assert p.gamma == pytest.approx(0.04 / 0.5, rel=1e-15)
    assert p.omega_y == pytest.approx(math.sqrt(9.8 / 0.8), rel=1e-15)
    assert p.omega_X == pytest.approx(math.sqrt(300.0 / 0.5), rel=1e-15)
    # omega_X^2 / omega_y^2 = k l / (m g) = 1 / kappa
    assert (p.omega_X / p.omega_y) ** 2 == pytest.approx(1 / p.kappa, rel=1e-12)


def test_conversions_round_trip():
    p = Params(l=1.0, m=0.2, k=196.2, M_star=0.02, g=9.81)
    # One dimensionless radial period 2 pi is the pendulum period 2 pi sqrt(l/g).
    assert p.seconds(2 * math.pi) == pytest.approx(2 * math.pi * math.sqrt(1.0 / 9.81))
    assert p.dimensionless_time(p.seconds(123.4)) == pytest.approx(123.4)
    # sigma = 1 is omega_y, i.e. omega_y / (2 pi) Hz.
    assert p.hertz(1.0) == pytest.approx(math.sqrt(9.81) / (2 * math.pi))
    assert p.metres(0.1) == pytest.approx(0.1)


def test_from_dimensionless_inverts_the_groups():
    p = Params.from_dimensionless(kappa=0.03, gamma=0.2, l=1.5, m=0.3)
    assert p.kappa == pytest.approx(0.03, rel=1e-13)
    assert p.gamma == pytest.approx(0.2, rel=1e-13)
    assert p.l == 1.5


@pytest.mark.parametrize("name", ["l", "m", "k", "M_star", "g"])
@pytest.mark.parametrize("bad", [0.0, -1.0, math.inf, math.nan])
def test_every_quantity_must_be_positive_and_finite(name, bad):
    kw = dict(l=1.0, m=0.2, k=196.2, M_star=0.02, g=9.81)
    kw[name] = bad
    with pytest.raises(ValueError, match=name):
        Params(**kw)


def test_kappa_must_be_below_one():
    with pytest.raises(ValueError, match="kappa"):
        Params(l=1.0, m=1.0, k=9.81, M_star=0.1)  # kappa = 1 exactly


def test_submodules_reachable_under_their_own_names():
    import pendulum

    assert callable(pendulum.simulate) and callable(pendulum.spectrum)
    assert issubclass(pendulum.simulation.IntegrationError, RuntimeError)
    assert pendulum.simulation.simulate is pendulum.simulate
    assert pendulum.spectral.spectrum is pendulum.spectrum
    assert issubclass(pendulum.ModulationWarning, UserWarning)
    assert pendulum.ModulationWarning is pendulum.spectral.ModulationWarning
    assert issubclass(pendulum.NoPhysicalRoot, ValueError)
    for name in pendulum._LAZY:
        try:
            mod = getattr(pendulum, name)
        except AttributeError:  # a planned module that does not exist yet
            continue
        assert mod.__name__.rsplit(".", 1)[-1] == name  # may live in a subpackage
