"""Paraboloid vs sphere: the closed forms against simulated swings (kappa = 0)."""

import numpy as np
import pytest

from pendulum import studies, surfaces

pytestmark = pytest.mark.simulates


@pytest.mark.parametrize("model", ["reduced", "exact"])
def test_planar_frequency_shift_matches_simulated_swings(model):
    amps = np.array([0.02, 0.04])
    measured = 1 - studies.planar_frequencies(amps, model=model)
    assert np.allclose(measured, surfaces.planar_frequency_shift(amps, model=model), rtol=0.01)


@pytest.mark.scipy_slow  # 50000 time units per ellipse: over a minute each on scipy
@pytest.mark.parametrize("model", ["reduced", "exact"])
def test_precession_rate_matches_simulated_ellipses(model):
    a = np.array([0.05])
    measured = studies.precession_rates(a, a / 2, model=model)
    assert np.allclose(measured, surfaces.precession_rate(a, a / 2, model=model), rtol=0.01)


def test_the_sphere_shifts_four_times_less():
    assert surfaces.planar_frequency_shift(0.1, model="reduced") == pytest.approx(
        4 * surfaces.planar_frequency_shift(0.1, model="exact")
    )


def test_unknown_model_is_refused():
    with pytest.raises(ValueError, match="model"):
        surfaces.planar_frequency_shift(0.1, model="rod")
