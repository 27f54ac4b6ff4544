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

Importing this package is cheap: the theories' modules load on first use,
and none of the numeric paths imports SymPy.

Modules of the package
----------------------
:mod:`pendulum.theory.multiscale_derivation`
    The SymPy derivation of the paper's section III B, step by step.
:mod:`pendulum.theory.multiscale_printed`
    The paper's printed equations, transcribed, to compare with the derivation.
:mod:`pendulum.theory.multiscale_formulas`
    The paper's formulas as numbers; :func:`predict`, :func:`trajectory`.
:mod:`pendulum.theory.multiscale_roots`
    The release equations' roots (continuation, all roots), :class:`NoPhysicalRoot`.
:mod:`pendulum.theory.slowflow`
    The resonant slow flow, numbers only: closed-form period and lines.
:mod:`pendulum.theory.slowflow_derivation`
    The slow flow's averaging in SymPy, for the paraboloid and the sphere.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass, field
from typing import Any

from ..labels import SOURCE_LABELS
from .multiscale_roots import NoPhysicalRoot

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
    module : str
        The module (under ``pendulum``) that implements it.
    options : dict
        Keyword options passed to that module's ``predict`` and ``trajectory``.
    """

    name: str
    label: str
    module: str
    options: dict[str, Any] = field(default_factory=dict)

    def _impl(self):
        return importlib.import_module(f"pendulum.{self.module}")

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
        return self._impl().predict(kappa, x0, y0, **self.options)

    def trajectory(self, kappa, x0, y0, t):
        """The theory's motion ``x(t), y(t)`` as a :class:`~pendulum.records.Trajectory`.

        ``model`` is the theory's name, ``backend`` is ``"theory"`` and
        ``tol`` is 0 (a formula, not an integration). The velocities are the
        theory's own (the time derivative of its ``x(t), y(t)`` at its order).
        """
        return self._impl().theory_trajectory(kappa, x0, y0, t, **self.options)

    def validity(self, kappa, x0, y0, *, strict: bool = True) -> str | None:
        """``None`` where the theory applies at this point, else why not (short).

        By default (``strict=True``) it says why not both where the theory gives no
        answer and where it answers but its own assumptions fail (the ordering of the
        expansion, a root far from the release, a series that lost precision): where
        it says nothing, the prediction is within the theory's stated ``PERIOD_RTOL``
        of a simulation (``tests/test_theory_edges.py`` checks it on random releases).
        ``strict=False`` answers only "does :meth:`predict` give an answer here?".
        """
        return self._impl().validity(kappa, x0, y0, strict=strict, **self.options)

    def __repr__(self) -> str:
        return f"Theory({self.name!r}, label={self.label!r})"


_REGISTRY: dict[str, Theory] = {
    "multiscale": Theory("multiscale", SOURCE_LABELS["multiscale"], "theory.multiscale_formulas"),
    "slowflow": Theory("slowflow", SOURCE_LABELS["slowflow"], "theory.slowflow"),
    "slowflow-sphere": Theory(
        "slowflow-sphere",
        SOURCE_LABELS["slowflow-sphere"],
        "theory.slowflow",
        {"model": "sphere"},
    ),
}


def names() -> tuple[str, ...]:
    """The registered theories' names, in display order."""
    return tuple(_REGISTRY)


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
