"""The paper's multiple-scales formulas as numbers, and its prediction for a release.

:func:`sigma_x`, :func:`sigma_y`, :func:`delta_sigma`, :func:`period`,
:func:`zeta_x`, :func:`zeta_y` evaluate the paper's formulas at the line
amplitudes ``(a, b)``: the frequencies defined after Eq. (36)
(``eq:full x3``), the period Eq. (40) (``eq:T``) and the modulation depths
of Eq. (39) (``eq:x & y final``). :func:`predict` solves the release
equations (:mod:`pendulum.theory.multiscale.roots`) and returns the same
:class:`~pendulum.records.Modulation` record that :func:`pendulum.modulation`
measures from a simulation; :func:`trajectory` is the analytic ``x(t), y(t)``.

Numbers only: this module does not import SymPy. The derivation of these
formulas is :mod:`pendulum.theory.multiscale.steps`.
"""

from __future__ import annotations

import math

import numpy as np

from ..._checks import check_finite_values as _amp
from ..._checks import check_kappa, check_release, plain
from ..._checks import check_kappas as _check_kappa_array
from ...records import Modulation, Trajectory
from .roots import NoPhysicalRoot, amplitude_roots, amplitudes

__all__ = [
    "NoPhysicalRoot",
    "SIGMA_FORMS",
    "sigma_x",
    "sigma_y",
    "delta_sigma",
    "period",
    "zeta_x",
    "zeta_y",
    "amplitudes",
    "amplitude_roots",
    "trajectory",
    "predict",
    "predict_from_amplitudes",
    "validity",
    "theory_trajectory",
    "ORDERING_MAX",
    "ROOT_SHIFT_MAX",
    "KAPPA_MAX",
    "PERIOD_RTOL",
]


#: Forms of ``sigma_x`` (and hence ``delta_sigma``, ``period``).
SIGMA_FORMS = ("first-order", "printed", "exact-kappa")


def _check_form(form):
    if form not in SIGMA_FORMS:
        valid = ", ".join(map(repr, SIGMA_FORMS))
        raise ValueError(f"form must be one of {valid}; got {plain(form, exact=True)}")


def _out(v):
    return float(v) if np.ndim(v) == 0 else v


def sigma_x(kappa, a, *, b=None, form: str = "first-order"):
    """Main frequency of ``x``: ``sigma_x``, defined after ``eq:full x3``.

    Parameters
    ----------
    kappa : float or array_like
        Coupling coefficient, ``0 <= kappa < 1``.
    a : float or array_like
        Amplitude of the main ``x`` line (not ``x0``; see :func:`amplitudes`).
    b : float or array_like, optional
        Unused: ``sigma_x`` does not depend on ``b`` (the cross terms cancel
        at the secular frequency, :func:`third_order_forcing`). Accepted so
        that all formula functions take ``(kappa, a, b)``.
    form : {"first-order", "printed", "exact-kappa"}
        ``"first-order"`` (default): ``1 - a**2/4 - kappa/2``, the form the
        paper uses in ``eq:x & y final`` and ``eq:T``. ``"printed"``: the
        paper's definition ``(1 - kappa/2) - (1 - 3 kappa/2) a**2/4``.
        ``"exact-kappa"``: this module's derivation without truncation in
        ``kappa``, ``sqrt(1-kappa) - (1-kappa)**1.5 a**2/4``.

    Examples
    --------
    >>> sigma_x(0.01, 0.03)   # 1 - 0.03**2/4 - 0.01/2
    0.994775
    """
    _check_form(form)
    kappa = _check_kappa_array(kappa)
    a = _amp("a", a)
    if form == "first-order":
        v = 1 - a**2 / 4 - kappa / 2
    elif form == "printed":
        v = (1 - kappa / 2) - (1 - 1.5 * kappa) * a**2 / 4
    else:
        v = np.sqrt(1 - kappa) - (1 - kappa) ** 1.5 * a**2 / 4
    return _out(v)


def sigma_y(kappa, a, b, *, form: str = "first-order"):
    """Main frequency of ``y``: ``sigma_y = 1 - b**2/4`` (all forms agree).

    ``kappa`` and ``a`` are validated but do not enter.
    """
    _check_form(form)
    _check_kappa_array(kappa)
    _amp("a", a)
    b = _amp("b", b)
    return _out(1 - b**2 / 4)


def delta_sigma(kappa, a, b, *, form: str = "first-order"):
    """``Delta sigma = sigma_y - sigma_x`` (signed); first order: ``(a**2 - b**2 + 2 kappa)/4``."""
    sy = np.asarray(sigma_y(kappa, a, b, form=form))
    return _out(sy - np.asarray(sigma_x(kappa, a, b=b, form=form)))


def period(kappa, a, b, *, form: str = "first-order"):
    """Amplitude-modulation period ``T = pi/|Delta sigma|``. Implements ``eq:T``.

    With the default form this is ``4 pi/|a**2 - b**2 + 2 kappa|``, the
    printed formula (the absolute value only matters where ``Delta sigma <
    0``, outside the paper's examples). It is implemented as printed: at
    ``kappa = 0`` it is finite although a release from rest shows no
    modulation (the book discusses this). ``inf`` where ``Delta sigma = 0``.
    """
    ds = np.asarray(delta_sigma(kappa, a, b, form=form), dtype=float)
    with np.errstate(divide="ignore"):
        v = np.where(ds == 0, np.inf, np.pi / np.abs(np.where(ds == 0, 1.0, ds)))
    return _out(v)


def zeta_x(kappa, a, b):
    """Signed modulation depth of ``x``: ``(1 - kappa) b**2/(2 b**2 - a**2 - 4 kappa)``.

    The ratio of the two coefficients of ``eq:x & y final x``. ``nan`` where
    the denominator vanishes.
    """
    kappa = _check_kappa_array(kappa)
    a, b = _amp("a", a), _amp("b", b)
    den = 2 * b**2 - a**2 - 4 * kappa
    with np.errstate(divide="ignore", invalid="ignore"):
        v = np.where(den == 0, np.nan, (1 - kappa) * b**2 / np.where(den == 0, 1.0, den))
    return _out(v)


def zeta_y(kappa, a, b):
    """Signed modulation depth of ``y``: ``(1 - kappa) a**2/(2 a**2 - b**2 + 4 kappa)``.

    The ratio of the two coefficients of ``eq:x & y final y`` (the paper
    prints only ``zeta_x``). ``nan`` where the denominator vanishes.
    """
    kappa = _check_kappa_array(kappa)
    a, b = _amp("a", a), _amp("b", b)
    den = 2 * a**2 - b**2 + 4 * kappa
    with np.errstate(divide="ignore", invalid="ignore"):
        v = np.where(den == 0, np.nan, (1 - kappa) * a**2 / np.where(den == 0, 1.0, den))
    return _out(v)


def trajectory(kappa, x0, y0, t, *, form: str = "first-order"):
    """The analytic solution ``eq:x & y final`` for a release from rest at ``(x0, y0)``.

    Parameters
    ----------
    kappa, x0, y0 : float
        As in :func:`amplitudes`.
    t : array_like
        Times (units of ``1/omega_y``).
    form : str
        Form of ``sigma_x`` (see :func:`sigma_x`).

    Returns
    -------
    (x, y) : tuple of ndarray
    """
    t = np.asarray(_amp("t", t), dtype=float)
    a_, b_, sx, sy, cx, cy = _lines(kappa, x0, y0, form)
    x_ = a_ * np.cos(sx * t) + cx * np.cos((2 * sy - sx) * t)
    y_ = b_ * np.cos(sy * t) + cy * np.cos((2 * sx - sy) * t)
    return x_, y_


def _lines(kappa, x0, y0, form):
    """Amplitudes and frequencies of the four lines of ``eq:x & y final``."""
    _check_form(form)
    a_, b_ = amplitudes(kappa, x0, y0)
    kappa = check_kappa(kappa, whole_range=True)
    sx, sy = sigma_x(kappa, a_, b=b_, form=form), sigma_y(kappa, a_, b_, form=form)
    cx = (1 - kappa) * a_ * b_**2 / (2 * b_**2 - a_**2 - 4 * kappa)
    cy = (1 - kappa) * a_**2 * b_ / (2 * a_**2 - b_**2 + 4 * kappa)
    return a_, b_, sx, sy, cx, cy


def theory_trajectory(kappa, x0, y0, t, *, form: str = "first-order") -> Trajectory:
    """:func:`trajectory` as a :class:`~pendulum.records.Trajectory` (``model="multiscale"``).

    The velocities are the time derivatives of Eq. (39) (``eq:x & y final``).
    This is what ``pendulum.theory.get("multiscale").trajectory`` returns.
    """
    kappa, x0, y0 = check_release(kappa, x0, y0)
    t = np.asarray(_amp("t", t), dtype=float)
    if t.ndim != 1 or len(t) < 1:
        raise ValueError(f"t must be a non-empty 1-D array of times; got shape {t.shape}")
    a_, b_, sx, sy, cx, cy = _lines(kappa, x0, y0, form)
    sxs, sys_ = 2 * sy - sx, 2 * sx - sy
    return Trajectory(
        t=t,
        x=a_ * np.cos(sx * t) + cx * np.cos(sxs * t),
        y=b_ * np.cos(sy * t) + cy * np.cos(sys_ * t),
        vx=-a_ * sx * np.sin(sx * t) - cx * sxs * np.sin(sxs * t),
        vy=-b_ * sy * np.sin(sy * t) - cy * sys_ * np.sin(sys_ * t),
        X=None,
        vX=None,
        model="multiscale",
        kappa=kappa,
        gamma=math.nan,
        x0=x0,
        y0=y0,
        vx0=0.0,
        vy0=0.0,
        backend="theory",
        tol=0.0,
    )


#: The paper's expansion orders the release against the coupling: the cubic
#: terms (amplitude squared) are small against the detuning κ/2. Measured on
#: random releases (``tests/test_theory_edges.py``), T errs by at most about
#: 10 % while ``x0**2 + y0**2 <= ORDERING_MAX * kappa``, by up to 80 % beyond.
ORDERING_MAX = 1.0
#: The root ``(a, b)`` of the release equations is a small correction to the
#: release ``(x0, y0)`` on the expansion's branch; a root further than this
#: (relative, either component) is outside what the expansion describes.
ROOT_SHIFT_MAX = 0.25
#: Above this κ the expansion's own O(κ) corrections to T exceed about 10 %.
KAPPA_MAX = 0.3
#: Where :func:`validity` with ``strict=True`` says nothing, the period is
#: within this relative tolerance of the numerics of the reduced model
#: (the property test of ``tests/test_theory_edges.py`` checks it).
PERIOD_RTOL = 0.12


def validity(kappa, x0, y0, *, form: str = "first-order", strict: bool = False) -> str | None:
    """``None`` when :func:`predict` has an answer at this release, else the short reason.

    The reasons: the input is invalid, the release is at rest, or the
    release equations have no root on the small-amplitude branch
    (:class:`NoPhysicalRoot`: κ = 0 with both amplitudes nonzero, or a
    release on the y axis with ``y0**2 >= 2 kappa``).

    With ``strict=True`` it also names where :func:`predict` answers but the
    expansion's own assumptions fail, for a modulated release (both ``x0``
    and ``y0`` non-zero): the ordering ``x0**2 + y0**2 <= ORDERING_MAX *
    kappa`` (:data:`ORDERING_MAX`), a root ``(a, b)`` of ``eq:x0 & y0`` more
    than :data:`ROOT_SHIFT_MAX` (relative) from the release, and
    ``kappa > KAPPA_MAX``. Where ``strict=True`` says nothing, ``T`` is
    within :data:`PERIOD_RTOL` of the reduced model's numerics.
    """
    try:
        kappa, x0, y0 = check_release(kappa, x0, y0)
        _check_form(form)
    except ValueError as exc:
        return f"invalid input: {exc}"
    if x0 == 0 and y0 == 0:
        return "the bob is released at rest at the origin: nothing to predict"
    try:
        a, b = amplitudes(kappa, x0, y0)
    except NoPhysicalRoot as exc:
        why = str(exc).partition(": ")[2].partition(". The release amplitudes")[0]
        return f"no physical root of the release equations: {why}"
    if not strict or x0 == 0 or y0 == 0:
        return None
    n = x0 * x0 + y0 * y0
    if n > ORDERING_MAX * kappa:
        return (
            f"the ordering assumption fails: x0**2 + y0**2 = {n:.3g} exceeds "
            f"{ORDERING_MAX:g} * kappa = {ORDERING_MAX * kappa:.3g} (the expansion needs the "
            "amplitude squared small against the coupling); use the slow flow"
        )
    shift = max(abs(float(a) / x0 - 1), abs(float(b) / y0 - 1))
    if shift > ROOT_SHIFT_MAX:
        return (
            f"the root of the release equations (a, b) = ({float(a):.4g}, {float(b):.4g}) lies "
            f"{shift:.3g} (relative) from the release ({x0:.4g}, {y0:.4g}), more than "
            f"ROOT_SHIFT_MAX = {ROOT_SHIFT_MAX:g}: outside the expansion's small correction"
        )
    if kappa > KAPPA_MAX:
        return (
            f"kappa = {kappa:.4g} exceeds KAPPA_MAX = {KAPPA_MAX:g}: the first-order expansion's "
            "O(kappa) corrections to T exceed about 10 %"
        )
    return None


def predict_from_amplitudes(
    kappa, a, b, *, form: str = "first-order", meta: dict | None = None
) -> Modulation:
    """The paper's :class:`~pendulum.records.Modulation` at given amplitudes ``(a, b)``.

    Like :func:`predict` but without solving ``eq:x0 & y0``; useful where
    that has no root (for instance ``kappa = 0``, where ``eq:T`` is still
    finite). Field meanings as in :func:`pendulum.modulation`; a zero
    amplitude gives ``None`` for the fields of that line, as the numerics do
    for motion along an axis.
    """
    _check_form(form)
    kappa = check_kappa(kappa, whole_range=True)
    a, b = _amp("a", a), _amp("b", b)
    if np.ndim(a) or np.ndim(b):
        raise ValueError(
            f"a and b must be scalars; got a={plain(a, exact=True)}, b={plain(b, exact=True)}"
        )
    info = {"a": a, "b": b, "kappa": kappa, "form": form}
    info.update(meta or {})
    if a == 0 and b == 0:
        raise ValueError("a and b are both zero: the bob is at rest, nothing to predict")
    if a == 0 or b == 0:
        sx = None if a == 0 else sigma_x(kappa, a, b=b, form=form)
        sy = None if b == 0 else sigma_y(kappa, a, b, form=form)
        return Modulation(
            sigma_x=sx,
            sigma_x_side=None,
            sigma_y=sy,
            sigma_y_side=None,
            delta_sigma=None,
            zeta_x=None if a == 0 else 0.0,
            zeta_y=None if b == 0 else 0.0,
            period=None,
            source="multiscale",
            meta=info,
        )
    sx, sy = sigma_x(kappa, a, b=b, form=form), sigma_y(kappa, a, b, form=form)
    ds = sy - sx
    return Modulation(
        sigma_x=sx,
        sigma_x_side=2 * sy - sx,
        sigma_y=sy,
        sigma_y_side=2 * sx - sy,
        delta_sigma=ds,
        zeta_x=zeta_x(kappa, a, b),
        zeta_y=zeta_y(kappa, a, b),
        period=None if ds == 0 else math.pi / abs(ds),
        source="multiscale",
        meta=info,
    )


def predict(kappa, x0, y0, *, form: str = "first-order") -> Modulation:
    """The paper's multiple-scales prediction for a release from rest at ``(x0, y0)``.

    Solves ``eq:x0 & y0`` with :func:`amplitudes` and evaluates ``sigma_x``,
    ``sigma_y``, ``sigma_x' = 2 sigma_y - sigma_x``,
    ``sigma_y' = 2 sigma_x - sigma_y``, ``Delta sigma = sigma_y - sigma_x``,
    ``zeta_x``, ``zeta_y`` and ``T = pi/|Delta sigma|`` (``eq:T``). The
    record has the same fields, meanings and signs as the one
    :func:`pendulum.modulation` measures from a simulation.

    Parameters
    ----------
    kappa : float
        ``0 <= kappa < 1``.
    x0, y0 : float
        Release point (units of ``l``).
    form : {"first-order", "printed", "exact-kappa"}
        Form of ``sigma_x``; see :func:`sigma_x`. The default is the paper's.

    Returns
    -------
    Modulation
        ``source="multiscale"``; ``meta`` holds ``a, b, kappa, x0, y0``,
        ``form`` and ``a_over_x0``, ``b_over_y0``.

    Raises
    ------
    NoPhysicalRoot
        If ``eq:x0 & y0`` has no root on the small-amplitude branch.
    ValueError
        For invalid input (including ``x0 = y0 = 0``).

    Examples
    --------
    >>> m = predict(0.01, 0.03, 0.06)
    >>> round(m.period)
    710
    """
    kappa, x0, y0 = check_release(kappa, x0, y0)
    if x0 == 0 and y0 == 0:
        raise ValueError("x0 and y0 are both zero: the bob is at rest, nothing to predict")
    a_, b_ = amplitudes(kappa, x0, y0)
    meta = {
        "x0": x0,
        "y0": y0,
        "a_over_x0": a_ / x0 if x0 else None,
        "b_over_y0": b_ / y0 if y0 else None,
    }
    return predict_from_amplitudes(kappa, a_, b_, form=form, meta=meta)
