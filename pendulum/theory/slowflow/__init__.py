"""The resonant slow flow (1:1 internal resonance, detuning κ/2): its face.

Six modules, one job each; the arrows between them point one way
(``first_order`` and ``order2`` both build on ``common``, ``order2`` on
``first_order``; this face on both):

===========================  ==========================================================
``common``                   models, coefficients, the release check, detuning
``first_order``              the first order in closed form (numbers only)
``order2``                   the second order: the period one order further
``derivation``               the first order's averaging in SymPy
``order2_derivation``        the second order's Lie-series normal form in SymPy
``portrait``                 the phase portrait of the reduced flow
===========================  ==========================================================

This face holds the first order's names (its ``__all__``) and :func:`predict`,
which takes the order; :mod:`pendulum.slowflow`, the name the book uses, is
this face again. Importing it loads no SymPy.
"""

from __future__ import annotations

from ..._checks import plain
from ...records import Modulation
from . import first_order
from .first_order import *  # noqa: F403  (the first order: first_order.__all__)

__all__ = list(first_order.__all__)


def predict(
    kappa: float, x0: float, y0: float, *, model: str = "reduced", order: int = 1
) -> Modulation:
    """The slow flow's prediction of every :class:`~pendulum.records.Modulation` field.

    Parameters
    ----------
    kappa : float
        ``0 <= kappa < 1``.
    x0, y0 : float
        Release point, ``x0**2 + y0**2 < 0.25``.
    model : {"reduced", "sphere"}
        The model averaged: the paraboloid of the paper's Eq. (18) or the bob
        on a sphere (the ``sphere`` model of :func:`pendulum.simulate`).
    order : {1, 2}
        Order of the averaging: ``1`` (default) is
        :func:`pendulum.theory.slowflow.first_order.predict`, ``2``
        :func:`pendulum.theory.slowflow.order2.predict` (the period and Δσ
        one order further).

    Returns
    -------
    Modulation
        ``source="slowflow"`` (``"slowflow-sphere"`` for the sphere). With
        ``kappa = 0`` there is no modulation: ``period`` is ``None``,
        ``delta_sigma`` 0 and ζ 0, as in the numerics.
    """
    if isinstance(order, bool) or order not in (1, 2):
        raise ValueError(f"order must be 1 or 2; got {plain(order, exact=True)}")
    if order == 2:
        from . import order2

        return order2.predict(kappa, x0, y0, model=model)
    return first_order.predict(kappa, x0, y0, model=model)
