"""What the slow flow's two orders share: the models, their coefficients, the release check.

Numbers only (no SymPy). :mod:`~pendulum.theory.slowflow.first_order`,
:mod:`~pendulum.theory.slowflow.order2` and
:mod:`~pendulum.theory.slowflow.portrait` import from here, so none of them
reaches into another's private names.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..._checks import check_kappa, plain
from ..._checks import check_release as _check_disc

__all__ = [
    "MODELS",
    "COEFFICIENTS",
    "SOURCE",
    "Coefficients",
    "coefficients",
    "check_release",
    "detuning",
]

#: Models the slow flow is derived for.
MODELS = ("reduced", "sphere")


@dataclass(frozen=True)
class Coefficients:
    """Cubic coefficients of the averaged equations (see the module docstring).

    ``dA/dt = −i [δ A + self |A|² A + cross |B|² A + coupling Ā B²]``.
    """

    model: str
    self_phase: float
    cross_phase: float
    coupling: float

    def __post_init__(self):
        if not math.isclose(self.self_phase - self.cross_phase, self.coupling, rel_tol=1e-15):
            raise ValueError("the closed form needs self_phase - cross_phase == coupling")


#: The averaged equations' coefficients of each model, as derived by
#: :func:`pendulum.theory.slowflow.derivation.coefficients` (exact rationals).
COEFFICIENTS = {
    "reduced": Coefficients("reduced", 1 / 4, 0.0, 1 / 4),
    "sphere": Coefficients("sphere", 1 / 16, -1 / 8, 3 / 16),
}

#: The registry name (and ``source``) of each model's slow flow.
SOURCE = {"reduced": "slowflow", "sphere": "slowflow-sphere"}


def coefficients(model) -> Coefficients:
    """The :class:`Coefficients` of ``model``, or ``ValueError`` naming the valid models."""
    try:
        return COEFFICIENTS[model]
    except (KeyError, TypeError):
        valid = ", ".join(map(repr, MODELS))
        raise ValueError(f"model must be one of {valid}; got {plain(model, exact=True)}") from None


def check_release(kappa, x0, y0) -> tuple[float, float, float]:
    """``(kappa, x0, y0)`` as floats: a small-amplitude release resolved in double precision."""
    kappa, x0, y0 = _check_disc(
        kappa,
        x0,
        y0,
        r2_max=0.25,
        rule=(
            "the slow flow is a weakly nonlinear (small-amplitude) theory: it needs "
            "x0**2 + y0**2 < 0.25"
        ),
    )
    if 0 < kappa < 2.3e-308:
        raise ValueError(
            f"kappa = {plain(kappa, exact=True)} is below the smallest normal double "
            "(2.2e-308): its "
            "modulation period (about 1e154 or more) is not computable; use kappa = 0 "
            "(no modulation) or kappa >= 2.3e-308"
        )
    for name, v in (("x0", x0), ("y0", y0)):
        if v != 0 and v * v < 2.3e-308:  # the square underflows (subnormal or zero)
            raise ValueError(
                f"{name} = {plain(v, exact=True)} is too small for double precision: "
                f"{name}**2 underflows. "
                f"Use {name} = 0 for a release on an axis, or |{name}| >= 1.5e-154"
            )
    return kappa, x0, y0


def detuning(kappa: float) -> float:
    """Linear detuning ``δ = 1 − sqrt(1 − κ) = κ/2 + κ²/8 + …``.

    Evaluated as ``κ / (1 + sqrt(1 − κ))``, accurate for tiny κ.
    """
    kappa = check_kappa(kappa, whole_range=True)
    return kappa / (1 + math.sqrt(1 - kappa))
