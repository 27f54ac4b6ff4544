"""NAFF on NumPy: Laskar's frequency analysis with no compile step.

:func:`naff` finds the strongest lines ``a_k exp(2 pi i f_k n)`` of an evenly
sampled complex signal, one after the other (Laskar's Numerical Analysis of
Fundamental Frequencies):

1. weight the signal with a Hann window of order ``p`` (:func:`window`);
2. take the strongest bin of its FFT (cropped to a power of two) as a first
   estimate ``f_0``, resolution ``1/M``;
3. scan ``[f_0 - 1/M, f_0 + 1/M]`` in steps of ``1/(5M)``, all at once, for
   the maxima of ``|F(f)|``, ``F(f) = mean_n(w_n z_n exp(-2 pi i f n))``;
   each is refined to a root of ``d|F|^2/df`` by bracketed root finding
   (Illinois regula falsi, to the last bit), and the highest is the line,
   with complex amplitude ``F(f)``;
4. subtract ``a exp(2 pi i f n)`` from the signal and go back to 1.

This is the algorithm of the ``nafflib`` package (the same window, scan and
subtraction) written with NumPy array operations, so that its first call costs
what every later call costs: ``nafflib`` compiles its kernels with numba in
every new process (seconds; numba's on-disk cache does not remove the start-up
of its compiler), which stalled every fresh process, book page and test. The
frequencies agree with ``nafflib``'s to ``1e-10`` (``tests/test_naff.py``
keeps them agreeing; ``nafflib`` stays in the ``dev`` extra as that oracle).
Like ``nafflib``, each line is subtracted as found rather than
orthogonalised against the earlier ones (a Gram-Schmidt step): with the
order-2 window, well separated lines are orthogonal to far below the
precision asked for here, and the two engines stay comparable line by line.

Frequencies are in cycles per sample, in ``[-1/2, 1/2)``;
:func:`pendulum.spectral.peaks` turns them into angular frequencies.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["naff", "window"]

#: Points of the scan around the FFT estimate: ``[f0 - 1/M, f0 + 1/M]`` in steps of ``1/(5M)``.
_SCAN = np.arange(11) / 5.0 - 1.0
#: A refinement stops after this many steps (it needs about ten).
_MAX_STEPS = 100
#: A refinement stops when its bracket is this narrow (cycles per sample; ~100 ulp of 0.1).
_XTOL = 1e-15


def window(N: int, *, order: int = 2) -> np.ndarray:
    """Hann window of order ``order`` over ``N`` samples, normalised to mean 1.

    ``c_p (1 + cos(2 pi (n - m) / N))**p`` with ``c_p = 2**p p!**2 / (2p)!``
    and centre ``m = N//2 - 1`` for even ``N``, ``N//2`` for odd ``N`` (as in
    ``nafflib``). Order 2 suppresses the leakage of a line into its
    neighbours far below the plain Hann window's.
    """
    p = int(order)
    n = np.arange(N)
    centre = N // 2 - 1 if N % 2 == 0 else N // 2
    c = 2**p * math.factorial(p) ** 2 / math.factorial(2 * p)
    return c * (1.0 + np.cos(2 * np.pi * (n - centre) / N)) ** p


def _cis(phase: np.ndarray) -> np.ndarray:
    """``exp(1j * phase)`` from real cosine and sine (vectorised in NumPy; complex exp is not)."""
    out = np.empty(phase.shape, dtype=complex)
    out.real = np.cos(phase)
    out.imag = np.sin(phase)
    return out


def _sums(s: np.ndarray, n: np.ndarray):
    """``mean(s)`` and ``mean(i n s)``: ``F`` and ``-dF/df / 2 pi`` for ``s = zw exp(-2 pi i f n)``.

    NumPy's reductions, not BLAS (``np.dot``): no thread start-up per call.
    """
    N = len(s)
    return s.sum() / N, 1j * (n * s).sum() / N


def _transform(zw: np.ndarray, n: np.ndarray, f: float):
    """``F(f) = mean(zw exp(-2 pi i f n))`` and its companion (see :func:`_sums`)."""
    return _sums(zw * _cis(-2 * np.pi * f * n), n)


def _slope(F, G) -> float:
    """``Re(conj(F) G)``: ``-d|F|^2/df / (4 pi)``, rising through 0 at a maximum of ``|F|``."""
    return F.real * G.real + F.imag * G.imag


def _scan(zw: np.ndarray, n: np.ndarray, grid: np.ndarray):
    """``F`` and the slope at every point of the evenly spaced ``grid``, as arrays.

    One phase factor per step (``exp(-2 pi i h n)``, ``h`` the spacing) carries the
    products from one point to the next: two trigonometric evaluations per sample for
    the whole scan, and a rounding error of a few ulp after the ten steps.
    """
    s = zw * _cis(-2 * np.pi * grid[0] * n)
    step = _cis(-2 * np.pi * (grid[1] - grid[0]) * n)
    F = np.empty(len(grid), dtype=complex)
    G = np.empty(len(grid), dtype=complex)
    for j in range(len(grid)):
        if j:
            s *= step
        F[j], G[j] = _sums(s, n)
    return F, F.real * G.real + F.imag * G.imag


def _refine(zw, n, a, b, ga, gb):
    """The root of the slope in ``[a, b]`` (``ga <= 0 <= gb``) and ``F`` there.

    Illinois regula falsi: bracketing, superlinear, to the last representable
    frequency.
    """
    side = 0
    f, F = a, None
    for _ in range(_MAX_STEPS):
        f = (a * gb - b * ga) / (gb - ga) if gb != ga else 0.5 * (a + b)
        if not a < f < b:  # converged to an end of the bracket
            f = a if abs(ga) <= abs(gb) else b
            F, _ = _transform(zw, n, f)
            break
        F, G = _transform(zw, n, f)
        g = _slope(F, G)
        if g == 0 or b - a <= _XTOL:
            break
        if g < 0:
            a, ga = f, g
            if side == -1:
                gb *= 0.5
            side = -1
        else:
            b, gb = f, g
            if side == 1:
                ga *= 0.5
            side = 1
    return f, F


def _line(zw: np.ndarray, n: np.ndarray):
    """The strongest line of the windowed signal ``zw``: ``(amplitude, frequency)``."""
    N = len(zw)
    M = 2 ** int(math.log2(N))
    f0 = int(np.argmax(np.abs(np.fft.fft(zw, n=M)))) / M
    if f0 >= 0.5:
        f0 -= 1.0
    grid = f0 + _SCAN / M
    Fs, gs = _scan(zw, n, grid)
    best_f, best_F = None, None
    for j in range(len(grid) - 1):
        if gs[j] <= 0 <= gs[j + 1]:
            f, F = _refine(zw, n, grid[j], grid[j + 1], gs[j], gs[j + 1])
            if best_F is None or abs(F) > abs(best_F):
                best_f, best_F = f, F
    if best_F is None:  # no maximum inside the scan (never seen): its best point
        j = int(np.argmax(np.abs(Fs)))
        best_f, best_F = float(grid[j]), complex(Fs[j])
    return complex(best_F), float(best_f)


def naff(z, n_lines: int, *, order: int = 2) -> tuple[np.ndarray, np.ndarray]:
    """The ``n_lines`` strongest lines of a complex signal, strongest first.

    Parameters
    ----------
    z : array_like
        Evenly sampled complex (or real) signal, at least 16 samples, finite.
    n_lines : int
        Number of lines to extract, ``>= 1``. A real signal has each line
        twice (at ``+f`` and ``-f``), so ask for ``2 k + 1`` to get ``k``
        lines and the mean.
    order : int
        Order of the Hann window (:func:`window`), ``>= 1``.

    Returns
    -------
    amplitudes : ndarray of complex
        ``a_k``, the complex amplitude of each line at the first sample.
    frequencies : ndarray of float
        ``f_k`` in cycles per sample, in ``[-1/2, 1/2)``.

    Raises
    ------
    ValueError
        For a signal that is not one-dimensional, shorter than 16 samples or
        not finite, or an ``n_lines`` or ``order`` below 1.
    """
    z = np.array(z, dtype=complex)
    if z.ndim != 1 or len(z) < 16:
        raise ValueError(f"z must be one-dimensional with at least 16 samples; got {z.shape}")
    if not np.all(np.isfinite(z)):
        bad = int(np.flatnonzero(~np.isfinite(z))[0])
        raise ValueError(f"z must be finite; z[{bad}] = {z[bad]}")
    if int(n_lines) != n_lines or n_lines < 1:
        raise ValueError(f"n_lines must be an integer >= 1; got {n_lines!r}")
    if int(order) != order or order < 1:
        raise ValueError(f"order must be an integer >= 1; got {order!r}")
    N = len(z)
    n = np.arange(N, dtype=float)
    w = window(N, order=order)
    amps = np.empty(int(n_lines), dtype=complex)
    freqs = np.empty(int(n_lines))
    for k in range(int(n_lines)):
        a, f = _line(z * w, n)
        amps[k], freqs[k] = a, f
        z -= a * np.exp(2j * np.pi * f * n)
    return amps, freqs
