"""Bad and edge input to the theories: each row is a right answer or a clear error.

Every row states the call and the expected outcome: a value checked against
an independent one (an analytic limit, a quadrature with mpmath, the paper's
formula), or an exception type with a phrase of its message. Nothing here
may hang: the slow flow's cost does not grow as kappa -> 0.
"""

from __future__ import annotations

import math
import warnings

import mpmath
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from pendulum import multiscale, slowflow, theory


def _period_by_quadrature(kappa, x0, y0, g=0.25):
    """T = 2 int_{p0}^{p1} dp / sqrt(8 g delta (p - p0)(p1 - p)(p - p2)), with mpmath.

    Independent of the code: exact detuning, roots by mpmath.polyroots, the
    integral by tanh-sinh quadrature at 40 digits.
    """
    with mpmath.workdps(40):
        k = mpmath.mpf(kappa)
        delta = 1 - mpmath.sqrt(1 - k)
        kk = delta / (2 * g)
        p0, q0 = mpmath.mpf(x0) ** 2, mpmath.mpf(y0) ** 2
        N = p0 + q0
        r = sorted(mpmath.re(v) for v in mpmath.polyroots([1, -(N - kk), -kk * p0]))
        p2, p1 = r
        f = lambda p: 1 / mpmath.sqrt(8 * g * delta * (p - p0) * (p1 - p) * (p - p2))  # noqa: E731
        return float(2 * mpmath.quad(f, [p0, p1]))


def _approx(expected, rel):
    return lambda v: v == pytest.approx(expected, rel=rel)


# (id, call, expected): expected is a predicate on the result, or (exception, phrase).
ROWS = [
    # --- slow flow: tiny but valid kappa is fast and right (issue 11: it used to hang)
    (
        "slowflow T at kappa=1e-12",
        lambda: slowflow.period(1e-12, 0.04, 0.08),
        _approx(_period_by_quadrature(1e-12, 0.04, 0.08), 1e-9),
    ),
    (
        "slowflow predict at kappa=1e-12",
        lambda: slowflow.predict(1e-12, 0.04, 0.08).period,
        _approx(_period_by_quadrature(1e-12, 0.04, 0.08), 1e-9),
    ),
    (
        "slowflow T at kappa=1e-9, x0=y0",
        lambda: slowflow.period(1e-9, 0.05, 0.05),
        _approx(_period_by_quadrature(1e-9, 0.05, 0.05), 1e-9),
    ),
    (
        "slowflow T at kappa=1e-300 (still finite)",
        lambda: slowflow.period(1e-300, 0.04, 0.08),
        # kappa -> 0: p1 -> N, p2 -> 0, T -> 2 K(q0/N) / sqrt(2 g delta N), delta = kappa/2.
        _approx(float(2 * mpmath.ellipk(0.8) / mpmath.sqrt(0.5 * 0.5e-300 * 0.008)), 1e-12),
    ),
    (
        "slowflow T near the y axis, kappa=1e-4",
        lambda: slowflow.period(1e-4, 1e-5, 0.08),
        _approx(_period_by_quadrature(1e-4, 1e-5, 0.08), 1e-8),
    ),
    # --- slow flow: inputs it cannot resolve say so
    (
        "slowflow x0=1e-300 (x0**2 underflows)",
        lambda: slowflow.predict(0.01, 1e-300, 0.08),
        (ValueError, "x0 = 1e-300 is too small for double precision"),
    ),
    (
        "slowflow y0=1e-300",
        lambda: slowflow.predict(0.01, 0.08, 1e-300),
        (ValueError, "y0**2 underflows"),
    ),
    (
        "slowflow release within 1e-12 of the y axis",
        lambda: slowflow.predict(1e-4, 1e-12, 0.08),
        (ValueError, "too close to the y axis"),
    ),
    (
        "slowflow subnormal kappa",
        lambda: slowflow.predict(5e-324, 0.04, 0.08),
        (ValueError, "below the smallest normal double"),
    ),
    (
        "slowflow release outside the small-amplitude range",
        lambda: slowflow.predict(0.01, 0.3, 0.45),
        (ValueError, "x0**2 + y0**2 < 0.25; got x0=0.3, y0=0.45"),
    ),
    (
        "slowflow unknown model",
        lambda: slowflow.predict(0.01, 0.04, 0.08, model="cone"),
        (ValueError, "model must be one of 'reduced', 'sphere'; got 'cone'"),
    ),
    (
        "slowflow order 3",
        lambda: slowflow.predict(0.01, 0.04, 0.08, order=3),
        (ValueError, "order must be 1 or 2; got 3"),
    ),
    (
        "slowflow order 1 is the default",
        lambda: slowflow.predict(0.01, 0.04, 0.08, order=1).period,
        _approx(_period_by_quadrature(0.01, 0.04, 0.08), 1e-10),
    ),
    ("slowflow at rest", lambda: slowflow.predict(0.01, 0.0, 0.0), (ValueError, "never moves")),
    (
        "slowflow nan kappa",
        lambda: slowflow.predict(math.nan, 0.04, 0.08),
        (ValueError, "kappa must be a finite real number with 0 <= kappa < 1; got nan"),
    ),
    (
        "slowflow string x0",
        lambda: slowflow.predict(0.01, "0.04", 0.08),
        (ValueError, "x0 must be a finite real number"),
    ),
    # --- plain numbers in messages, numpy scalars accepted
    (
        "slowflow np.float64 kappa out of range: plain number",
        lambda: slowflow.predict(np.float64(3.3), 0.04, 0.08),
        (ValueError, "0 <= kappa < 1; got 3.3"),
    ),
    (
        "multiscale np.float64 kappa out of range: plain number",
        lambda: multiscale.predict(np.float64(1.5), 0.03, 0.06),
        (ValueError, "0 <= kappa < 1; got 1.5"),
    ),
    (
        "multiscale np.float32 release outside the string length",
        lambda: multiscale.predict(0.01, np.float32(0.75), np.float64(0.75)),
        (ValueError, "x0**2 + y0**2 < 1 (units of l); got x0=0.75, y0=0.75"),
    ),
    (
        "slowflow numpy scalars give the float answer",
        lambda: slowflow.predict(np.float64(0.01), np.float32(0.5) / 10, np.int64(0)).sigma_x,
        # A swing along x: sigma_x = 1 - delta - |A|^2/4, delta = 1 - sqrt(1 - kappa).
        _approx(math.sqrt(0.99) - 0.05**2 / 4, 1e-7),
    ),
    (
        "multiscale numpy scalars",
        lambda: multiscale.sigma_x(np.float64(0.01), np.float64(0.03)),
        _approx(1 - 0.03**2 / 4 - 0.005, 1e-15),
    ),
    # --- no modulation where there is none
    (
        "slowflow kappa=0: no modulation",
        lambda: slowflow.period(0.0, 0.03, 0.06),
        lambda v: v is None,
    ),
    (
        "slowflow numpy int kappa=0",
        lambda: slowflow.predict(np.int64(0), 0.03, 0.06).period,
        lambda v: v is None,
    ),
    (
        "slowflow weak nonlinearity = the paper's eq:T",
        lambda: slowflow.period(0.05, 0.002, 0.004) * slowflow.detuning(0.05) / 0.025,
        _approx(4 * math.pi / (0.002**2 - 0.004**2 + 0.1), 1e-4),
    ),
    # --- the paper's formulas and the registry
    (
        "multiscale kappa=0: no physical root",
        lambda: multiscale.predict(0.0, 0.03, 0.06),
        (theory.NoPhysicalRoot, "no physical root of eq:x0 & y0"),
    ),
    (
        "multiscale y axis beyond sqrt(2 kappa)",
        lambda: multiscale.amplitudes(0.01, 0.0, 0.2),
        (theory.NoPhysicalRoot, "sqrt(2 kappa) = 0.141421"),
    ),
    (
        "multiscale kappa tiny against the amplitudes: bounded, refused",
        lambda: multiscale.predict(1e-300, 1e-104, 1e-104),
        (theory.NoPhysicalRoot, "the continuation did not reach the release"),
    ),
    ("registry unknown theory", lambda: theory.get("wkb"), (ValueError, "the theories are")),
    (
        "registry validity of a bad kappa names it",
        lambda: theory.get("slowflow").validity(np.float64(2.0), 0.03, 0.06),
        lambda v: "kappa" in v and "got 2.0" in v and "np.float64" not in v,
    ),
]


@pytest.mark.parametrize("call, expected", [r[1:] for r in ROWS], ids=[r[0] for r in ROWS])
def test_row(call, expected):
    if isinstance(expected, tuple):
        exc, phrase = expected
        with pytest.raises(exc) as info:
            call()
        msg = str(info.value)
        assert phrase in msg
        assert "np.float" not in msg and "np.int" not in msg
    else:
        assert expected(call())


def test_the_table_is_large_enough():
    assert len(ROWS) >= 12


_value = st.one_of(
    st.just(0.0),
    st.floats(-0.7, 0.7),
    st.floats(-300, -1).map(lambda e: 10.0**e),
    st.floats(-300, -1).map(lambda e: -(10.0**e)),
)


@settings(max_examples=300, deadline=None)
@given(
    kappa=st.one_of(st.just(0.0), st.floats(-300, -0.01).map(lambda e: 10.0**e)),
    x0=_value,
    y0=_value,
)
def test_paper_formulas_are_finite_or_say_why(kappa, x0, y0):
    """multiscale.predict: a finite record (validity None) or a ValueError (validity says why).

    No floating-point warning either (a 0/0 once leaked from the root continuation).
    """
    th = theory.get("multiscale")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        reason = th.validity(kappa, x0, y0, strict=False)  # refusals only, as predict's
        try:
            m = multiscale.predict(kappa, x0, y0)
        except ValueError as exc:
            assert reason is not None
            assert "np.float" not in str(exc)
            return
    assert reason is None
    for v in m.as_dict().values():
        assert v is None or math.isfinite(v)
