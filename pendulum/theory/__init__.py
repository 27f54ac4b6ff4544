"""The theories of the modulated motion, behind one interface.

Every theory is looked up here, by name, and offers the same four things::

    >>> from pendulum import theory
    >>> theory.names()
    ('multiscale', 'slowflow', 'slowflow-sphere')
    >>> t = theory.get("slowflow")
    >>> t.label
    'slow flow'
    >>> m = t.predict(0.01, 0.04, 0.08)       # a Modulation, m.source == "slowflow"
    >>> traj = t.trajectory(0.01, 0.04, 0.08, [0.0, 1.0, 2.0])   # a Trajectory
    >>> t.validity(0.01, 0.04, 0.08) is None  # None: the theory applies here
    True

``"multiscale"``
    The paper's method of multiple scales (non-resonant), its formulas
    evaluated at the root of the release equations: :mod:`pendulum.multiscale`.
``"slowflow"``
    The resonant slow flow of the reduced (paraboloid) model:
    :mod:`pendulum.slowflow`.
``"slowflow-sphere"``
    The same averaging for the bob on a sphere (the ``sphere`` model):
    ``pendulum.slowflow.predict(..., model="sphere")``.
``"slowflow-order2"``, ``"slowflow-order2-sphere"``
    The second-order slow flow of either model,
    ``pendulum.slowflow.predict(..., order=2)``, under its own name. It
    corrects the period and Δσ only (its σ and ζ are the first order's) and
    has no motion of its own, so :meth:`Theory.trajectory` refuses it and
    :func:`names`, the theories with the whole interface, does not list it.

Importing this package is cheap: the theories' modules load on first use
(real ``import`` statements inside the loaders below, so the import graph
shows them), and none of the numeric paths imports SymPy.

Packages
--------
:mod:`pendulum.theory.multiscale`
    The paper's method of multiple scales: the SymPy derivation (``steps``),
    the printed equations (``printed``), the formulas as numbers
    (``formulas``), the release equations' roots (``roots``).
:mod:`pendulum.theory.slowflow`
    The resonant slow flow: first order in closed form (``first_order``),
    second order (``order2``), their SymPy derivations, the phase portrait.
:mod:`pendulum.theory.normal_modes`
    The linear normal modes of the rod model (SymPy).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass, field
from types import ModuleType
from typing import Any

from ..labels import SOURCE_LABELS
from .multiscale.roots import NoPhysicalRoot

__all__ = ["Theory", "names", "get", "NoPhysicalRoot"]


@dataclass(frozen=True)
class Theory:
    """One theory of the modulated motion, as the registry hands it out.

    Attributes
    ----------
    name : str
        Registry name; also the ``source`` of its :class:`~pendulum.records.Modulation`
        and the ``model`` of its :class:`~pendulum.records.Trajectory`.
    label : str
        The display label, from :data:`pendulum.labels.SOURCE_LABELS`.
    load : callable
        Returns the module that implements it (importing it on first use).
    options : dict
        Keyword options passed to that module's ``predict`` and ``trajectory``.
    """

    name: str
    label: str
    load: Callable[[], ModuleType]
    options: dict[str, Any] = field(default_factory=dict)

    @property
    def module(self) -> ModuleType:
        """The module that implements the theory (its ``predict``, ``validity``, ...)."""
        return self.load()

    def predict(self, kappa, x0, y0):
        """The theory's :class:`~pendulum.records.Modulation` for a release from rest.

        Parameters
        ----------
        kappa : float
            Coupling coefficient, ``0 <= kappa < 1``.
        x0, y0 : float
            Release point (units of the string length).

        Returns
        -------
        Modulation
            With ``source == self.name``.

        Raises
        ------
        ValueError
            Bad input, or a point outside the theory's domain
            (:class:`NoPhysicalRoot` for the paper's formulas).
        """
        m = self.module.predict(kappa, x0, y0, **self.options)
        return m if m.source == self.name else dataclasses.replace(m, source=self.name)

    def trajectory(self, kappa, x0, y0, t):
        """The theory's motion ``x(t), y(t)`` as a :class:`~pendulum.records.Trajectory`.

        ``model`` is the theory's name, ``backend`` is ``"theory"`` and
        ``tol`` is 0 (a formula, not an integration). The velocities are the
        theory's own (the time derivative of its ``x(t), y(t)`` at its order).
        """
        impl = getattr(self.module, "theory_trajectory", None)
        if impl is None:
            raise ValueError(
                f"the theory {self.name!r} has no motion of its own (it corrects the "
                "modulation period only); use the first order's trajectory"
            )
        return impl(kappa, x0, y0, t, **self.options)

    def validity(self, kappa, x0, y0, *, strict: bool = True) -> str | None:
        """``None`` where the theory applies at this point, else why not (short).

        By default (``strict=True``) it says why not both where the theory gives no
        answer and where it answers but its own assumptions fail (the ordering of the
        expansion, a root far from the release, a series that lost precision): where
        it says nothing, the prediction is within the theory's stated ``PERIOD_RTOL``
        of a simulation (``tests/test_theory_edges.py`` checks it on random releases).
        ``strict=False`` answers only "does :meth:`predict` give an answer here?".
        """
        return self.module.validity(kappa, x0, y0, strict=strict, **self.options)

    def __repr__(self) -> str:
        return f"Theory({self.name!r}, label={self.label!r})"


def _multiscale() -> ModuleType:
    from .multiscale import formulas

    return formulas


def _slowflow() -> ModuleType:
    from . import slowflow

    return slowflow


def _order2() -> ModuleType:
    from .slowflow import order2

    return order2


def _entry(name: str, load: Callable[[], ModuleType], **options) -> Theory:
    return Theory(name, SOURCE_LABELS[name], load, options)


_REGISTRY: dict[str, Theory] = {
    "multiscale": _entry("multiscale", _multiscale),
    "slowflow": _entry("slowflow", _slowflow),
    "slowflow-sphere": _entry("slowflow-sphere", _slowflow, model="sphere"),
    "slowflow-order2": _entry("slowflow-order2", _order2),
    "slowflow-order2-sphere": _entry("slowflow-order2-sphere", _order2, model="sphere"),
}

#: The theories with the whole interface (a motion of their own), in display order.
_LISTED = ("multiscale", "slowflow", "slowflow-sphere")


def names() -> tuple[str, ...]:
    """The names of the theories with the whole interface, in display order.

    The second-order entries (``"slowflow-order2"``, ``"slowflow-order2-sphere"``)
    are registered too (:func:`get` knows them) but not listed: they have no
    :meth:`Theory.trajectory`.
    """
    return _LISTED


def get(name: str) -> Theory:
    """The theory called ``name``.

    Raises
    ------
    ValueError
        For an unknown name; the message lists the valid ones.
    """
    try:
        return _REGISTRY[name]
    except (KeyError, TypeError):
        valid = ", ".join(repr(n) for n in _REGISTRY)
        raise ValueError(f"unknown theory {name!r}; the theories are {valid}") from None
