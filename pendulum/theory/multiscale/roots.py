"""The release equations of the paper's solution, solved: which ``(a, b)`` a release gives.

The paper's solution is written with the amplitudes ``a, b`` of its main
spectral lines; a release from rest at ``(x0, y0)`` fixes them through
Eq. (41), ``eq:x0 & y0``. :func:`amplitudes` returns the physical root (the
one continuously connected to ``a = x0, b = y0`` as the release shrinks),
:func:`amplitude_roots` all real roots, and :class:`NoPhysicalRoot` says
when there is none. Numbers only: this module does not import SymPy.
"""

from __future__ import annotations

import math

import numpy as np

from ..._checks import check_release, plain

__all__ = ["NoPhysicalRoot", "amplitudes", "amplitude_roots"]


class NoPhysicalRoot(ValueError):
    """``eq:x0 & y0`` has no root on the small-amplitude branch.

    The release amplitudes are outside the validity of the non-resonant
    expansion. See :func:`amplitudes`.
    """


def _release_map(kappa, a_, b_):
    c = 1 - kappa
    dx = 2 * b_ * b_ - a_ * a_ - 4 * kappa
    dy = 2 * a_ * a_ - b_ * b_ + 4 * kappa
    return a_ + c * a_ * b_ * b_ / dx, b_ + c * a_ * a_ * b_ / dy, dx, dy


def _jacobian(kappa, a_, b_, dx, dy):
    """Jacobian of :func:`_release_map`, written with ratios (no ``dx**2`` underflow)."""
    c = 1 - kappa
    uy = b_ / dx
    vx, vy = a_ / dy, b_ / dy
    return np.array(
        [
            [
                1 + c * b_ * uy + 2 * c * (a_ * uy) ** 2,
                2 * c * a_ * uy - 4 * c * (a_ * uy) * (b_ * uy),
            ],
            [
                2 * c * b_ * vx - 4 * c * (a_ * vy) * (a_ * vx),
                1 + c * a_ * vx + 2 * c * (b_ * vx) ** 2,
            ],
        ]
    )


def _no_root(kappa, x0, y0, why, advice="use a smaller release or a larger kappa"):
    return NoPhysicalRoot(
        f"no physical root of eq:x0 & y0 for kappa={plain(kappa, exact=True)}, "
        f"x0={plain(x0, exact=True)}, y0={plain(y0, exact=True)}: {why}. "
        "The release amplitudes are outside the validity of the non-resonant expansion "
        f"(the paper's multiple-scales solution); {advice}."
    )


def amplitudes(kappa, x0, y0) -> tuple[float, float]:
    """Solve ``eq:x0 & y0`` for the line amplitudes ``(a, b)``.

    Root selection
    --------------
    ``eq:x0 & y0`` has up to nine real roots (always at least three: two
    sit near ``b = +-2 sqrt(kappa)`` next to the pole ``2a**2 - b**2 + 4kappa
    = 0`` whatever the release point); the paper only says that
    "unrealistic solutions are eliminated". This function returns **the
    root continuously connected to** ``a = x0, b = y0`` **as the release
    amplitudes shrink to zero**: it follows the roots for the release
    points ``(s x0, s y0)`` from ``s = 0``, where the root is ``a = b = 0``
    and ``(a, b) ~ s (x0, y0)``, to ``s = 1`` (natural-parameter
    continuation with a tangent predictor and Newton corrector; a step is
    accepted only if Newton converges close to the prediction, so the path
    cannot jump to another root).

    Along that branch the denominators keep their small-amplitude signs,
    ``2 b**2 - a**2 - 4 kappa < 0 < 2 a**2 - b**2 + 4 kappa``. If one of them
    passes through zero, the branch ends and :class:`NoPhysicalRoot` is
    raised. This happens

    * at ``kappa = 0`` (with ``x0 y0 != 0``): both denominators vanish as
      ``s -> 0``, so there is no small-amplitude branch at all (the x and y
      frequencies coincide, the expansion is resonant);
    * for a release on the ``y`` axis (``x0 = 0``, so ``a = 0``) with
      ``y0**2 >= 2 kappa``, where ``2 b**2 - 4 kappa`` reaches zero.

    For ``kappa > 0`` and ``x0 y0 != 0`` the branch reaches ``s = 1``
    (``a`` keeps the sign of ``x0``, which keeps ``2 b**2 - a**2 - 4 kappa``
    away from zero, and ``2 a**2 - b**2 + 4 kappa`` cannot vanish at finite
    ``y0``). The root is then returned even where the expansion is poor;
    ``predict(...).meta`` carries ``a/x0`` and the ``zeta`` values to judge.

    Parameters
    ----------
    kappa : float
        ``0 <= kappa < 1``.
    x0, y0 : float
        Release point (units of ``l``), ``x0**2 + y0**2 < 1``.

    Returns
    -------
    (a, b) : tuple of float
        With the signs of ``x0`` and ``y0``.

    Raises
    ------
    NoPhysicalRoot
        Where the branch ends (see above).
    ValueError
        For invalid input.
    """
    kappa, x0, y0 = check_release(kappa, x0, y0)
    if x0 == 0 and y0 == 0:
        if kappa == 0:
            raise _no_root(
                kappa, x0, y0, "at kappa = 0 both denominators vanish at a = b = 0", _RESONANT
            )
        return 0.0, 0.0
    if y0 == 0:  # b = 0 solves the y equation; then a = x0 exactly, dx < 0 < dy
        return x0, 0.0
    if x0 == 0:  # a = 0 solves the x equation; then b = y0 exactly
        if y0 * y0 >= 2 * kappa:
            raise _no_root(
                kappa,
                x0,
                y0,
                "on the y axis (a = 0) the denominator 2b^2 - a^2 - 4kappa passes through zero "
                f"at |y0| = sqrt(2 kappa) = {math.sqrt(2 * kappa):.6g}",
                "use |y0| < sqrt(2 kappa) or a larger kappa",
            )
        return 0.0, y0
    if kappa == 0:
        raise _no_root(
            kappa,
            x0,
            y0,
            "at kappa = 0 the denominators 2b^2 - a^2 - 4kappa and 2a^2 - b^2 + 4kappa both "
            "vanish as the amplitudes shrink to zero, so there is no small-amplitude branch "
            "(the x and y frequencies coincide: 1:1 resonance)",
            _RESONANT,
        )
    return _continue(kappa, x0, y0)


_RESONANT = "use kappa > 0, or the resonant slow flow (pendulum.slowflow) at kappa = 0"

#: Most continuation steps :func:`amplitudes` takes (a few hundred suffice where the
#: expansion applies); beyond, the release is refused as outside its validity.
_MAX_STEPS = 5000


def _continue(kappa, x0, y0):
    scale = max(abs(x0), abs(y0))
    target = np.array([x0, y0])
    z = np.zeros(2)
    s = 0.0
    ds = min(0.05, 0.1 * math.sqrt(kappa) / scale)
    min_ds = 1e-13
    tol = 1e-13 * scale
    reason = None
    steps = 0
    while s < 1.0:
        steps += 1
        if steps > _MAX_STEPS:  # bounded cost: kappa tiny against the amplitudes squared
            raise _no_root(
                kappa,
                x0,
                y0,
                f"the continuation did not reach the release in {_MAX_STEPS} steps (it got to "
                f"s = {s:.3g}): kappa is tiny against x0**2 + y0**2 = {x0 * x0 + y0 * y0:.3g}, "
                "where the expansion is resonant",
                _RESONANT,
            )
        s_new = min(1.0, s + ds)
        _, _, dx, dy = _release_map(kappa, z[0], z[1])
        J = _jacobian(kappa, z[0], z[1], dx, dy)
        dz = np.linalg.solve(J, target * (s_new - s))
        zp = z + dz
        zn, ok, why = _newton(kappa, zp, target * s_new, tol)
        if ok and np.linalg.norm(zn - zp) > 0.3 * np.linalg.norm(dz) + 10 * tol:
            ok, why = False, "corrector moved too far"
        if ok:
            _, _, dxn, dyn = _release_map(kappa, zn[0], zn[1])
            if not (dxn < 0 < dyn):
                ok = False
                which = "2b^2 - a^2 - 4kappa" if dxn >= 0 else "2a^2 - b^2 + 4kappa"
                why = f"the denominator {which} passes through zero near s = {s_new:.6g}"
            elif np.linalg.det(_jacobian(kappa, zn[0], zn[1], dxn, dyn)) <= 0:
                ok, why = False, f"the branch folds back near s = {s_new:.6g}"
        if ok:
            z, s = zn, s_new
            ds = min(2 * ds, 0.1)
        else:
            reason = why
            ds /= 2
            if ds < min_ds:
                raise _no_root(kappa, x0, y0, f"the small-amplitude branch ends: {reason}")
    z, _, _ = _newton(kappa, z, target, 1e-16 * scale, max_iter=4)  # polish
    return float(z[0]), float(z[1])


def _newton(kappa, z, target, tol, max_iter=12):
    z = z.copy()
    for _ in range(max_iter):
        fx, fy, dx, dy = _release_map(kappa, z[0], z[1])
        if dx == 0 or dy == 0 or not (math.isfinite(fx) and math.isfinite(fy)):
            return z, False, "hit a zero denominator"
        F = np.array([fx, fy]) - target
        J = _jacobian(kappa, z[0], z[1], dx, dy)
        try:
            step = np.linalg.solve(J, F)
        except np.linalg.LinAlgError:
            return z, False, "singular Jacobian"
        z = z - step
        if np.linalg.norm(step) <= tol:
            return z, True, ""
    return z, False, "Newton did not converge"


def amplitude_roots(kappa, x0, y0) -> list[tuple[float, float]]:
    """All real roots ``(a, b)`` of ``eq:x0 & y0`` (for display and comparison).

    Clearing denominators, the ``x`` equation gives
    ``b**2 = (a - x0)(a**2 + 4 kappa)/((3 - kappa) a - 2 x0)`` and the
    ``y`` equation ``b = y0 (2a**2 - b**2 + 4kappa)/((3-kappa) a**2 - b**2 + 4kappa)``;
    eliminating ``b`` leaves a polynomial of degree 9 in ``a``. Each real
    root is polished by Newton's method on the original equations and kept
    if it solves them (residual ``< 1e-12`` of the release amplitude) off
    the zero denominators.

    Returns
    -------
    list of (a, b)
        Sorted by ``a``.
    """
    kappa, x0, y0 = check_release(kappa, x0, y0)
    P = np.polynomial.polynomial
    N = P.polymul([-x0, 1.0], [4 * kappa, 0.0, 1.0])
    M = np.array([-2 * x0, 3 - kappa])
    U = P.polysub(P.polyadd(P.polymul([0, 0, 3 - kappa], M), 4 * kappa * M), N)
    V = P.polysub(P.polyadd(P.polymul([0, 0, 2.0], M), 4 * kappa * M), N)
    poly = P.polysub(P.polymul(N, P.polymul(U, U)), y0 * y0 * P.polymul(M, P.polymul(V, V)))
    poly = np.trim_zeros(np.asarray(poly, dtype=float), "b")
    if len(poly) <= 1:  # degenerate (x0 = y0 = 0 and kappa = 0)
        return []
    roots = []
    scale = max(abs(x0), abs(y0), math.sqrt(kappa), 1e-300)
    for r in P.polyroots(poly):
        if abs(r.imag) > 1e-7 * max(1.0, abs(r)):
            continue
        ar = float(r.real)
        uu, vv = float(P.polyval(ar, U)), float(P.polyval(ar, V))
        if uu == 0:
            continue
        br = y0 * vv / uu
        # Polish on the original equations (b from the eliminant can be ill-conditioned).
        z, ok, _ = _newton(kappa, np.array([ar, br]), np.array([x0, y0]), 1e-15 * scale, 30)
        ar, br = float(z[0]), float(z[1])
        fx, fy, dx, dy = _release_map(kappa, ar, br)
        if not ok or dx == 0 or dy == 0:
            continue
        if abs(fx - x0) < 1e-12 * scale and abs(fy - y0) < 1e-12 * scale:
            if not any(abs(ar - p) + abs(br - q) < 1e-10 * scale for p, q in roots):
                roots.append((ar, br))
    return sorted(roots)
