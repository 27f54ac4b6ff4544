"""Equations of motion and conserved energies of the five pendulum models.

All models are dimensionless: time is measured in ``1/omega_y`` and lengths
in the string length ``l``, as in the paper. A model is *data*: a name, the
names of its state variables and parameters, a right-hand side and an energy.

The right-hand sides are written once, with plain arithmetic, so the same
function serves two purposes. Called with floats it is the right-hand side
of the scipy backend; called with heyoka expressions it builds the Taylor
integrator of the heyoka backend. They are hand-derived closed forms of the
mass-matrix systems; ``tests/test_lagrangian.py`` checks them against the
SymPy derivation in :mod:`pendulum.lagrangian`.

Models
------
``linear``
    The Lissajous limit: ``x'' = -(1 - kappa) x``, ``y'' = -y``.
``reduced``
    The paper's two-dimensional equations, Eq. (18) (``eq:simplified equations``),
    from the Lagrangian
    ``L = xdot**2/(2(1-kappa)) + ydot**2/2 + (x xdot + y ydot)**2/2 - (x**2 + y**2)/2``.
``sphere``
    The reduced model with the exact spherical height
    ``z_c = 1 - sqrt(1 - x**2 - y**2)`` of the paper's Eq. (3)
    (``eq:coordinate_zc``) kept whole instead of its paraboloid
    truncation ``(x**2 + y**2)/2``. It isolates the sphere-against-paraboloid
    effect from the rod's reduction; see :func:`_sphere_rhs`.
``rod``
    The three-degree-of-freedom equations with the rod coordinate ``X``
    (Eq. (7), ``eq:3D equations``), parameters ``kappa`` and ``gamma``.
``exact``
    The same apparatus with the exact geometry
    ``z_c = 1 - sqrt(1 - x**2 - y**2)`` in both the kinetic and the
    potential energy. With ``kappa = 0`` the rod is rigid, ``X = 0``, and
    this is the spherical pendulum.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

__all__ = ["Model", "MODELS", "get_model", "model_names", "dissipation_rate", "damped_rhs"]


@dataclass(frozen=True)
class Model:
    """A dimensionless model of the pendulum.

    Attributes
    ----------
    name : str
        Registry name, e.g. ``"reduced"``.
    variables : tuple of str
        Names of the state variables, positions first, then velocities,
        e.g. ``("x", "y", "vx", "vy")``.
    parameters : tuple of str
        Names of the runtime parameters, ``("kappa", "gamma")``.
    rhs : callable
        ``rhs(state, kappa, gamma, sqrt)`` returns the list of time
        derivatives. Written with arithmetic only, so that ``state`` may hold
        floats, NumPy arrays or heyoka expressions; ``sqrt`` is the matching
        square root.
    energy : callable
        ``energy(state, kappa, gamma)`` returns the conserved energy
        (NumPy, vectorised over samples).
    kinetic : callable
        ``kinetic(state, kappa, gamma)``, the kinetic part of ``energy``
        (quadratic in the velocities), written with arithmetic only like
        ``rhs`` so that it also builds heyoka expressions.
    description : str
        One line for humans.
    """

    name: str
    variables: tuple[str, ...]
    parameters: tuple[str, ...]
    rhs: Callable
    energy: Callable
    kinetic: Callable
    description: str

    @property
    def dim(self) -> int:
        """Number of state variables."""
        return len(self.variables)

    @property
    def has_rod(self) -> bool:
        """Whether the state includes the rod coordinate ``X``."""
        return "X" in self.variables


# ---------------------------------------------------------------- linear
def _linear_rhs(s, kappa, gamma, sqrt):
    x, y, vx, vy = s
    return [vx, vy, -(1 - kappa) * x, -y]


def _linear_kinetic(s, kappa, gamma):
    x, y, vx, vy = s
    return 0.5 * vx * vx / (1 - kappa) + 0.5 * vy * vy


def _linear_energy(s, kappa, gamma):
    x, y, vx, vy = s
    return 0.5 * vx**2 / (1 - kappa) + 0.5 * vy**2 + 0.5 * (x**2 + y**2)


# --------------------------------------------------------------- reduced
def _reduced_rhs(s, kappa, gamma, sqrt):
    # Mass matrix [[c + x^2, x y], [x y, 1 + y^2]], c = 1/(1 - kappa), and
    # generalised force -(1 + vx^2 + vy^2) (x, y). Cramer's rule gives:
    x, y, vx, vy = s
    c = 1 / (1 - kappa)
    f = 1 + vx * vx + vy * vy
    det = c * (1 + y * y) + x * x
    return [vx, vy, -f * x / det, -f * c * y / det]


def _reduced_kinetic(s, kappa, gamma):
    x, y, vx, vy = s
    u = x * vx + y * vy
    return 0.5 * vx * vx / (1 - kappa) + 0.5 * vy * vy + 0.5 * u * u


def _reduced_energy(s, kappa, gamma):
    x, y, vx, vy = s
    return (
        0.5 * vx**2 / (1 - kappa) + 0.5 * vy**2 + 0.5 * (x * vx + y * vy) ** 2 + 0.5 * (x**2 + y**2)
    )


# ---------------------------------------------------------------- sphere
def _sphere_rhs(s, kappa, gamma, sqrt):
    """Right-hand side of the ``sphere`` model.

    The Lagrangian is that of the reduced model, the paper's Eq. (18)
    (``eq:simplified equations``), with the bob's height kept as the exact
    spherical ``z_c = 1 - sqrt(1 - r**2)`` of Eq. (3) (``eq:coordinate_zc``):

    ``L = xdot**2/(2(1-kappa)) + ydot**2/2 + (x xdot + y ydot)**2/(2 w) - (1 - sqrt(w))``,
    ``w = 1 - x**2 - y**2``.

    Its mass matrix is ``diag(c, 1) + r r^T / w`` with ``c = 1/(1-kappa)``
    and its generalised force ``-h (x, y)`` with
    ``h = v**2/w + u**2/w**2 + 1/sqrt(w)``, ``u = x xdot + y ydot``. Cramer's
    rule gives ``xdd = -h w x / D``, ``ydd = -h w c y / D`` with
    ``D = c (w + y**2) + x**2``. With ``kappa = 0`` it is the spherical
    pendulum; expanded to fourth order in ``r`` it is the reduced model plus
    the potential ``r**4/8``. ``gamma`` is unused (no rod).
    """
    x, y, vx, vy = s
    c = 1 / (1 - kappa)
    w, h = _exact_terms(x, y, vx, vy, sqrt)
    hw = h * w / (c * (w + y * y) + x * x)
    return [vx, vy, -hw * x, -hw * c * y]


def _sphere_kinetic(s, kappa, gamma):
    x, y, vx, vy = s
    u = x * vx + y * vy
    return 0.5 * vx * vx / (1 - kappa) + 0.5 * vy * vy + 0.5 * u * u / (1 - x * x - y * y)


def _sphere_energy(s, kappa, gamma):
    """Conserved energy of the ``sphere`` model (kinetic + ``1 - sqrt(w)``)."""
    x, y, vx, vy = s
    w = 1 - x**2 - y**2
    return (
        0.5 * vx**2 / (1 - kappa)
        + 0.5 * vy**2
        + 0.5 * (x * vx + y * vy) ** 2 / w
        + (1 - np.sqrt(w))
    )


# ------------------------------------------------------------------- rod
def _solve_with_rod(m11, m12, m22, f1, f2, fX, gamma):
    """Solve the 3x3 system whose rod row is ``xdd + (1+gamma) Xdd = fX``.

    The bob rows are ``m11 xdd + m12 ydd + Xdd = f1`` and
    ``m12 xdd + m22 ydd = f2``. Eliminating ``Xdd`` leaves a 2x2 system.
    """
    g = gamma / (1 + gamma)
    a = m11 - 1 + g  # coefficient of xdd once Xdd is eliminated
    F1 = f1 - fX / (1 + gamma)
    det = a * m22 - m12 * m12
    xdd = (m22 * F1 - m12 * f2) / det
    ydd = (a * f2 - m12 * F1) / det
    Xdd = (fX - xdd) / (1 + gamma)
    return xdd, ydd, Xdd


def _rod_rhs(s, kappa, gamma, sqrt):
    x, y, X, vx, vy, vX = s
    f = 1 + vx * vx + vy * vy
    xdd, ydd, Xdd = _solve_with_rod(1 + x * x, x * y, 1 + y * y, -f * x, -f * y, -X / kappa, gamma)
    return [vx, vy, vX, xdd, ydd, Xdd]


def _rod_kinetic(s, kappa, gamma):
    x, y, X, vx, vy, vX = s
    u = x * vx + y * vy
    return 0.5 * (vx + vX) * (vx + vX) + 0.5 * vy * vy + 0.5 * u * u + 0.5 * gamma * vX * vX


def _rod_energy(s, kappa, gamma):
    x, y, X, vx, vy, vX = s
    kinetic = (
        0.5 * (vx + vX) ** 2 + 0.5 * vy**2 + 0.5 * (x * vx + y * vy) ** 2 + 0.5 * gamma * vX**2
    )
    return kinetic + 0.5 * X**2 / kappa + 0.5 * (x**2 + y**2)


# ----------------------------------------------------------------- exact
def _exact_terms(x, y, vx, vy, sqrt):
    w = 1 - x * x - y * y
    u = x * vx + y * vy
    h = (vx * vx + vy * vy) / w + u * u / (w * w) + 1 / sqrt(w)
    return w, h


def _exact_rhs(s, kappa, gamma, sqrt):
    x, y, X, vx, vy, vX = s
    w, h = _exact_terms(x, y, vx, vy, sqrt)
    xdd, ydd, Xdd = _solve_with_rod(
        1 + x * x / w, x * y / w, 1 + y * y / w, -h * x, -h * y, -X / kappa, gamma
    )
    return [vx, vy, vX, xdd, ydd, Xdd]


def _exact_kinetic(s, kappa, gamma):
    x, y, X, vx, vy, vX = s
    u = x * vx + y * vy
    w = 1 - x * x - y * y
    return 0.5 * (vx + vX) * (vx + vX) + 0.5 * vy * vy + 0.5 * u * u / w + 0.5 * gamma * vX * vX


def _exact_energy(s, kappa, gamma):
    x, y, X, vx, vy, vX = s
    w = 1 - x**2 - y**2
    kinetic = (
        0.5 * (vx + vX) ** 2 + 0.5 * vy**2 + 0.5 * (x * vx + y * vy) ** 2 / w + 0.5 * gamma * vX**2
    )
    return kinetic + 0.5 * X**2 / kappa + (1 - np.sqrt(w))


def _spherical_rhs(s, kappa, gamma, sqrt):
    # Rigid support (kappa = 0): the mass matrix is I + r r^T / w, whose
    # inverse applied to -h (x, y) gives -h w (x, y).
    x, y, vx, vy = s
    w, h = _exact_terms(x, y, vx, vy, sqrt)
    return [vx, vy, -h * w * x, -h * w * y]


def _spherical_kinetic(s, kappa, gamma):
    x, y, vx, vy = s
    u = x * vx + y * vy
    return 0.5 * (vx * vx + vy * vy) + 0.5 * u * u / (1 - x * x - y * y)


def _spherical_energy(s, kappa, gamma):
    x, y, vx, vy = s
    w = 1 - x**2 - y**2
    return 0.5 * (vx**2 + vy**2) + 0.5 * (x * vx + y * vy) ** 2 / w + (1 - np.sqrt(w))


_P = ("kappa", "gamma")
_XY = ("x", "y", "vx", "vy")
_XYX = ("x", "y", "X", "vx", "vy", "vX")

MODELS: dict[str, Model] = {
    "linear": Model(
        "linear",
        _XY,
        _P,
        _linear_rhs,
        _linear_energy,
        _linear_kinetic,
        "Lissajous limit (no coupling)",
    ),
    "reduced": Model(
        "reduced",
        _XY,
        _P,
        _reduced_rhs,
        _reduced_energy,
        _reduced_kinetic,
        "paper's 2-D equations, Eq. (18) (eq:simplified equations)",
    ),
    "sphere": Model(
        "sphere",
        _XY,
        _P,
        _sphere_rhs,
        _sphere_energy,
        _sphere_kinetic,
        "2-D reduced model with the exact spherical height, Eq. (3) (eq:coordinate_zc)",
    ),
    "rod": Model(
        "rod",
        _XYX,
        _P,
        _rod_rhs,
        _rod_energy,
        _rod_kinetic,
        "3-DOF equations with rod, Eq. (7) (eq:3D equations)",
    ),
    "exact": Model(
        "exact",
        _XYX,
        _P,
        _exact_rhs,
        _exact_energy,
        _exact_kinetic,
        "3-DOF with exact string geometry (no truncation)",
    ),
}

#: Rigid-support variants used internally when ``kappa == 0`` (then X = 0).
RIGID: dict[str, Model] = {
    "rod": MODELS["reduced"],
    "exact": Model(
        "exact",
        _XY,
        _P,
        _spherical_rhs,
        _spherical_energy,
        _spherical_kinetic,
        "spherical pendulum (rigid support, kappa = 0)",
    ),
}


def model_names() -> tuple[str, ...]:
    """Names of the public models, in order of increasing fidelity."""
    return tuple(MODELS)


def get_model(name: str, *, kappa: float | None = None) -> Model:
    """Return the model called ``name``.

    Parameters
    ----------
    name : str
        One of ``"linear"``, ``"reduced"``, ``"sphere"``, ``"rod"``, ``"exact"``.
    kappa : float, optional
        If given and zero, return the rigid-support variant of ``rod`` and
        ``exact`` (whose rod coordinate is identically zero).

    Raises
    ------
    ValueError
        If ``name`` is not a known model.
    """
    if not isinstance(name, str) or name not in MODELS:
        raise ValueError(f"model must be one of {', '.join(map(repr, MODELS))}; got {name!r}")
    if kappa is not None and kappa == 0 and name in RIGID:
        return RIGID[name]
    return MODELS[name]


def with_damping(model: Model, derivs: list, state: list, damping) -> list:
    """Add linear viscous damping ``-2 damping v`` to the bob's accelerations.

    A phenomenological model of air drag on the bob: the amplitude of a
    small oscillation decays as ``exp(-damping t)``. The rod is undamped.
    """
    half = model.dim // 2
    out = list(derivs)
    out[half] = out[half] - 2 * damping * state[half]  # vx
    out[half + 1] = out[half + 1] - 2 * damping * state[half + 1]  # vy
    return out


def dissipation_rate(model: Model, state: list, kappa, gamma, damping):
    """Power that the damping of :func:`with_damping` takes out of the energy.

    With accelerations ``a = M^-1 f + delta``, ``delta = -2 damping v_bob``,
    the energy changes at ``dE/dt = v^T M delta``. For the quadratic kinetic
    energy ``K = v^T M v / 2`` the polarisation identity gives
    ``v^T M w = (K(v + w) - K(v - w)) / 2``, so the rate needs only the
    model's ``kinetic``, and works on floats, arrays and heyoka expressions.
    Returns ``-dE/dt >= 0``; for a unit mass matrix it is
    ``2 damping (vx**2 + vy**2)``.
    """
    half = model.dim // 2
    pos, vel = list(state[:half]), list(state[half : model.dim])
    plus, minus = list(vel), list(vel)  # v - w and v + w with w = -2 v_bob
    for i in (0, 1):
        plus[i] = 3 * vel[i]
        minus[i] = -1 * vel[i]
    k_plus = model.kinetic(pos + plus, kappa, gamma)
    k_minus = model.kinetic(pos + minus, kappa, gamma)
    return damping * (k_plus - k_minus) / 2


def damped_rhs(model: Model, state: list, kappa, gamma, damping, sqrt) -> list:
    """Right-hand side of the damped model with the dissipated work appended.

    ``state`` holds the model's variables followed by ``W``, the energy
    dissipated since the start; ``E + W`` is conserved.
    """
    s = list(state[: model.dim])
    derivs = with_damping(model, model.rhs(s, kappa, gamma, sqrt), s, damping)
    return derivs + [dissipation_rate(model, s, kappa, gamma, damping)]


def float_rhs(model: Model, kappa: float, gamma: float, *, damping: float = 0.0) -> Callable:
    """A fast ``f(t, state) -> list`` on Python floats, for scipy.

    With ``damping`` the state carries the dissipated work last (see
    :func:`damped_rhs`).
    """
    rhs = model.rhs
    if damping == 0:

        def f(t, s):
            return rhs(s.tolist(), kappa, gamma, math.sqrt)

    else:

        def f(t, s):
            return damped_rhs(model, s.tolist(), kappa, gamma, damping, math.sqrt)

    return f
