"""Paraboloid or sphere: the small-amplitude theory of the two bowls.

The paper truncates the bob's height to ``z = (x² + y²)/2`` (units of ``l``),
so its ``reduced`` model is a particle on a paraboloid. The real bob moves on
a sphere, ``z = 1 − sqrt(1 − x² − y²)``, which the ``exact`` model keeps. At
``kappa = 0`` two classical results tell the surfaces apart:

* a planar swing of amplitude ``a`` runs at ``ω ≈ 1 − c a²`` with
  ``c = 1/4`` on the paraboloid (the paper's ``σ = 1 − a²/4``) and
  ``c = 1/16`` on the sphere (the plane pendulum);
* a nearly elliptical swing with semi-axes ``a``, ``b`` precesses at
  ``p · ab`` with ``p = 1/2`` on the paraboloid and ``p = 3/8`` on the sphere
  (Airy's result).

:func:`planar_frequencies` and :func:`precession_rates` measure the same
quantities from simulations (also reachable as ``pendulum.studies.*``);
``tests/test_surfaces.py`` checks the one against the other.
"""

from __future__ import annotations

import math

import numpy as np

from . import precomputed
from ._checks import check_finite
from .batch import simulate_many
from .simulation import default_backend
from .spectral import peaks

__all__ = [
    "FREQUENCY_SHIFT",
    "PRECESSION",
    "CIRCLE_DEPTH",
    "planar_frequency_shift",
    "precession_rate",
    "planar_frequencies",
    "precession_rates",
]

#: ``c`` in ``1 − ω ≈ c a²`` for a planar swing, by model.
FREQUENCY_SHIFT = {"reduced": 1 / 4, "exact": 1 / 16}
#: ``p`` in ``rate ≈ p a b`` for Airy's precession, by model.
PRECESSION = {"reduced": 1 / 2, "exact": 3 / 8}
#: :func:`precession_rates` measures the rate from the line of the counter-rotating
#: circle; below this amplitude (relative to the main line) the swing is a circle
#: to NAFF's precision (about 1e-13 on these records) and there is no rate to measure.
CIRCLE_DEPTH = 1e-8


def _coefficient(table: dict, model: str) -> float:
    if model not in table:
        raise ValueError(f"model must be one of {', '.join(map(repr, table))}; got {model!r}")
    return table[model]


def planar_frequency_shift(a, *, model: str = "reduced"):
    """Small-amplitude frequency shift ``1 − ω`` of a planar swing of amplitude ``a``.

    ``a²/4`` on the paraboloid (``"reduced"``), ``a²/16`` on the sphere
    (``"exact"`` at ``kappa = 0``).
    """
    return _coefficient(FREQUENCY_SHIFT, model) * np.asarray(a, dtype=float) ** 2


def precession_rate(a, b, *, model: str = "reduced"):
    """Small-amplitude precession rate of an ellipse with semi-axes ``a``, ``b``.

    ``ab/2`` on the paraboloid (``"reduced"``), Airy's ``3ab/8`` on the sphere
    (``"exact"`` at ``kappa = 0``).
    """
    return _coefficient(PRECESSION, model) * np.asarray(a, dtype=float) * np.asarray(b, float)


# ------------------------------------------------------------ measurements
def _first_bad(name: str, values: np.ndarray, bad: np.ndarray) -> ValueError:
    i = int(np.flatnonzero(bad)[0])
    return ValueError(f"{name}[{i}] = {float(values[i]):g}: {name} must be finite")


def planar_frequencies(
    amplitudes, *, model: str = "reduced", t_max: float = 2000.0, **kwargs
) -> np.ndarray:
    """Measured frequency of planar swings of amplitude ``a`` along ``y`` (``kappa = 0``).

    Released from ``(0, a)`` at rest on a rigid support, the swing stays on
    the ``y`` axis; its main line, by NAFF, is returned for each amplitude.
    Compare with ``1 −`` :func:`planar_frequency_shift`.

    Parameters
    ----------
    amplitudes : float or array_like
        Non-zero amplitudes (a bob released at the bottom never swings; the
        small-amplitude limit of the frequency is ``ω_y = 1``).
    model : str
        ``"reduced"`` (paraboloid) or ``"exact"`` (sphere at ``kappa = 0``).
    t_max : float
        Record length of each swing.
    **kwargs
        Passed to :func:`pendulum.simulate_many` (``backend``, ``tol`` ...).
    """
    amps = np.asarray(amplitudes, dtype=float).ravel()
    if amps.size == 0:
        raise ValueError("amplitudes must hold at least one amplitude; got none")
    if not np.all(np.isfinite(amps)):
        raise _first_bad("amplitudes", amps, ~np.isfinite(amps))
    if np.any(amps == 0):
        i = int(np.flatnonzero(amps == 0)[0])
        raise ValueError(
            f"amplitudes[{i}] = 0: a bob released at the bottom does not swing, so it has no "
            "frequency to measure (the small-amplitude limit is 1, i.e. omega_y); "
            "give non-zero amplitudes"
        )
    trajs = simulate_many(0.0, 0.0, amps, t_max=t_max, model=model, **kwargs)
    return np.array([peaks(tr.y, tr.dt, n=1).frequency[0] for tr in trajs])


def precession_rates(a, b, *, model: str = "reduced", t_max: float | None = None, **kwargs):
    """Measured precession rate of a nearly elliptical swing, semi-axes ``a``, ``b``.

    Released from ``(a, 0)`` with velocity ``(0, b)`` on a rigid support
    (``kappa = 0``), the bob traces an ellipse of semi-axes about ``a`` and
    ``b`` whose axes turn slowly (Airy's precession), in the sense of the
    bob's rotation. In ``x + iy`` the motion is two counter-rotating circles,
    at ``ω₊`` and ``−ω₋``; the ellipse turns at ``(ω₊ − ω₋)/2``, which is half
    the spacing of the two lines of ``x(t)``. Returned (as a magnitude) for
    each ``(a, b)`` pair; compare with :func:`precession_rate`.

    A planar swing (``a = 0`` or ``b = 0``: a segment through the centre)
    does not precess, by symmetry: its rate is 0 exactly. A circular swing
    (on the paraboloid ``a = b`` is an exact circle) has no axes to turn and
    no second line to measure: it is refused (:data:`CIRCLE_DEPTH`), rather
    than answered with NAFF's round-off.

    Parameters
    ----------
    a, b : float or array_like
        Semi-axes (broadcast), not both zero at any point.
    model : str
        ``"reduced"`` (particle on a paraboloid) or ``"exact"`` (spherical
        pendulum at ``kappa = 0``).
    t_max : float, optional
        Record length; default 8 expected precession periods ``2π/(ab/2)``,
        clipped to ``[2000, 50000]``.
    **kwargs
        Passed to :func:`pendulum.simulate_many` (``n``, ``backend`` ...).
    """
    a, b = (np.asarray(v, dtype=float).ravel() for v in np.broadcast_arrays(a, b))
    if a.size == 0:
        raise ValueError("a and b must hold at least one pair; got none")
    for name, v in (("a", a), ("b", b)):
        if not np.all(np.isfinite(v)):
            raise _first_bad(name, v, ~np.isfinite(v))
    rest = (a == 0) & (b == 0)
    if np.any(rest):
        i = int(np.flatnonzero(rest)[0])
        raise ValueError(
            f"a[{i}] = b[{i}] = 0: the bob rests at the bottom and traces no ellipse; "
            "give a or b non-zero"
        )
    out = np.zeros(a.size)
    swing = (a != 0) & (b != 0)  # the others are planar: no precession
    if not np.any(swing):
        return out
    if t_max is None:
        ab = np.min(0.5 * np.abs(a[swing] * b[swing]))
        t_max = float(math.ceil(min(max(8 * 2 * math.pi / ab, 2000.0), 5e4)))
    t_max = check_finite("t_max", t_max)
    kwargs.setdefault("n", int(2 * t_max) + 1)
    # a result computed once and shipped (pendulum.precomputed), keyed on every argument
    backend = kwargs.get("backend", "auto")
    key = precomputed.key(
        a=a[swing], b=b[swing], model=model, t_max=t_max,
        backend=default_backend() if backend == "auto" else backend,
        **{n: v for n, v in kwargs.items() if n != "backend"},
    )  # fmt: skip
    rates = precomputed.lookup("precession_rates", key)
    if rates is None:
        trajs = simulate_many(0.0, a[swing], 0.0, t_max=t_max, vy0=b[swing], model=model, **kwargs)
        rates = []
        for i, tr in zip(np.flatnonzero(swing), trajs, strict=True):
            stride = max(1, int(round(1.0 / tr.dt)))
            p = peaks(tr.x[::stride], tr.dt * stride, n=4)
            # The counter-rotating circle: the strongest other line near the carrier
            # (never a harmonic near 3, nor NAFF's round-off beside the main line).
            near = [k for k in range(1, len(p)) if abs(p.frequency[k] - p.frequency[0]) < 0.5]
            k = max(near, key=lambda j: p.amplitude[j], default=None)
            depth = 0.0 if k is None else float(p.amplitude[k] / p.amplitude[0])
            if depth < CIRCLE_DEPTH:
                raise ValueError(
                    f"(a[{i}], b[{i}]) = ({a[i]:g}, {b[i]:g}) swings on a circle: x(t) has no "
                    "second line to measure a precession by (its relative amplitude is "
                    f"{depth:.2g}, below CIRCLE_DEPTH = {CIRCLE_DEPTH:g}), and a circle has no "
                    "axes that could turn. "
                    "A nearly circular ellipse precesses at about p a b (precession_rate); give "
                    "b != a"
                )
            rates.append(0.5 * abs(p.frequency[0] - p.frequency[k]))
        precomputed.store("precession_rates", key, [float(r) for r in rates])
    out[swing] = rates
    return out
