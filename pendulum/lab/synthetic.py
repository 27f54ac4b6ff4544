"""Realistic fake tracking data: a simulated pendulum seen by a camera and a tracker.

:func:`synthetic_measurement` films :func:`pendulum.simulate` as a student's camera
and Tracker would (damping, camera offset and tilt, tracking noise, pixel
quantisation, dropped frames) and returns a :class:`Measurement`, for exercises,
tests and the coverage study (:mod:`pendulum.lab.coverage`); the book's worked
dataset (``pendulum/data/synthetic_tracker.txt``) is one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields
from typing import Any

import numpy as np

from ..params import check_finite, check_positive
from ..records import Trajectory

__all__ = ["Measurement", "synthetic_measurement"]


@dataclass(frozen=True, eq=False)
class Measurement:
    """Fake tracking data, as a camera and Tracker would give them.

    Attributes
    ----------
    t : ndarray
        Frame times in seconds; the clock starts at 0 at the first frame.
    x, y : ndarray
        Tracked position in metres, in the camera's axes.
    length, g : float
        The pendulum's length (m) and gravity (m/s²).
    fps : float
        Nominal frame rate.
    t_release : float
        Release time on the clock of ``t`` (``-start_s``).
    truth : Trajectory
        The dimensionless simulation sampled at the frames that were kept.
    settings : dict
        Every argument of :func:`synthetic_measurement`.
    """

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    length: float
    g: float
    fps: float
    t_release: float
    truth: Trajectory
    settings: dict[str, Any] = field(default_factory=dict)

    def to_csv(self, path, *, name: str = "mass A") -> None:
        """Write a Tracker-like export: a name line, ``t,x,y``, then one row per frame."""
        with open(path, "w", encoding="utf-8") as fh:
            fh.write(f"{name}\nt,x,y\n")
            for row in zip(self.t, self.x, self.y, strict=True):
                fh.write("{:.6f},{:.6g},{:.6g}\n".format(*row))


def synthetic_measurement(
    kappa: float,
    x0: float,
    y0: float,
    length: float,
    duration_s: float,
    *,
    fps: float = 30.0,
    noise: float = 5e-4,
    damping: float = 0.0,
    seed: int | None = None,
    g: float = 9.81,
    pixel: float = 5e-4,
    offset: tuple[float, float] = (0.0, 0.0),
    rotate: float = 0.0,
    start_s: float = 0.0,
    dropped: float = 0.0,
    model: str = "reduced",
    gamma: float = 0.1,
) -> Measurement:
    """Realistic fake tracking data from :func:`pendulum.simulate`.

    The pendulum is released from rest at ``(x0, y0)`` (units of ``l``); the
    camera films from ``start_s`` after release for ``duration_s`` at ``fps``.
    Then the camera's view is applied: positions in metres, turned by
    ``-rotate`` (so that ``analyse(..., rotate=rotate)`` turns them back),
    shifted by ``offset``, plus Gaussian tracking noise, rounded to the pixel
    grid; a fraction ``dropped`` of the frames is removed at random (uneven
    sampling).

    Parameters
    ----------
    kappa : float
        Coupling coefficient, ``0 <= kappa < 1``.
    x0, y0 : float
        Release point in units of ``l``.
    length : float
        Pendulum length in m, ``> 0``.
    duration_s : float
        Length of the film in s, ``> 0``.
    fps : float
        Frame rate, ``> 0``.
    noise : float
        Standard deviation of the tracking error in m, ``>= 0``.
    damping : float
        Dimensionless viscous damping as in :func:`pendulum.simulate`
        (``0 <= damping < 0.1``); the amplitude decays as
        ``exp(-damping ω_y t)`` in seconds. A heavy bob on a thin string has
        a quality factor ``Q = 1/(2 damping)`` of order 1000.
    seed : int, optional
        Seed of the random generator (noise and dropped frames).
    g : float
        Gravity in m/s², ``> 0``.
    pixel : float
        Size of one pixel in m (positions are rounded to it), ``>= 0``; 0
        turns the quantisation off.
    offset : (float, float)
        Position of the equilibrium in the camera's axes, m.
    rotate : float
        Angle (radians) of the camera's axes from the rod's; see :func:`~pendulum.lab.analyse`.
    start_s : float
        Time from release to the first frame in s, ``>= 0``.
    dropped : float
        Fraction of frames dropped at random, ``0 <= dropped < 0.5``; the
        first and last frames are kept.
    model, gamma
        As in :func:`pendulum.simulate`.

    Returns
    -------
    Measurement
    """
    from ..simulation import simulate

    length = check_positive("length", length)
    duration_s = check_positive("duration_s", duration_s)
    fps = check_positive("fps", fps)
    g = check_positive("g", g)
    noise = check_finite("noise", noise)
    if noise < 0:
        raise ValueError(f"noise (tracking error in m) must satisfy noise >= 0; got {noise!r}")
    pixel = check_finite("pixel", pixel)
    if pixel < 0:
        raise ValueError(f"pixel (pixel size in m) must satisfy pixel >= 0; got {pixel!r}")
    start_s = check_finite("start_s", start_s)
    if start_s < 0:
        raise ValueError(f"start_s must satisfy start_s >= 0; got {start_s!r}")
    dropped = check_finite("dropped", dropped)
    if not 0 <= dropped < 0.5:
        raise ValueError(f"dropped must satisfy 0 <= dropped < 0.5; got {dropped!r}")
    rotate = check_finite("rotate", rotate)
    try:
        ox, oy = (check_finite("offset", v) for v in offset)
    except TypeError:
        raise ValueError(f"offset must be a pair of numbers (metres); got {offset!r}") from None

    omega_y = math.sqrt(g / length)
    k0 = int(math.ceil(start_s * fps - 1e-9))
    n = int(math.floor(duration_s * fps + 1e-9)) + 1
    k_last = k0 + n - 1
    if k_last < 1:
        raise ValueError(f"duration_s * fps must be >= 1 frame; got {duration_s * fps!r}")
    full = simulate(
        kappa, x0, y0, t_max=k_last / fps * omega_y, n=k_last + 1, model=model, gamma=gamma,
        damping=damping,
    )  # fmt: skip
    rng = np.random.default_rng(seed)
    keep = np.arange(k0, k_last + 1)
    if dropped > 0 and len(keep) > 2:
        inner = keep[1:-1]
        mask = rng.random(len(inner)) >= dropped
        keep = np.concatenate([keep[:1], inner[mask], keep[-1:]])
    kw = {f.name: getattr(full, f.name) for f in fields(full)}
    n_full = len(full.t)
    for k, v in kw.items():  # every per-sample array: t, x, y, vx, vy, X, vX, ...
        if isinstance(v, np.ndarray) and v.ndim >= 1 and len(v) == n_full:
            kw[k] = v[keep]
    truth = Trajectory(**kw)
    c, s = math.cos(rotate), math.sin(rotate)
    xm, ym = truth.x * length, truth.y * length
    xc, yc = c * xm + s * ym, -s * xm + c * ym  # turned by -rotate
    xc, yc = xc + ox, yc + oy
    if noise > 0:
        xc = xc + rng.normal(0.0, noise, len(xc))
        yc = yc + rng.normal(0.0, noise, len(yc))
    if pixel > 0:
        xc, yc = np.round(xc / pixel) * pixel, np.round(yc / pixel) * pixel
    t = (keep - k0) / fps
    settings = dict(
        kappa=kappa, x0=x0, y0=y0, length=length, duration_s=duration_s, fps=fps,
        noise=noise, damping=damping, seed=seed, g=g, pixel=pixel, offset=(ox, oy),
        rotate=rotate, start_s=start_s, dropped=dropped, model=model, gamma=gamma,
    )  # fmt: skip
    return Measurement(
        t=t, x=xc, y=yc, length=length, g=g, fps=fps, t_release=-k0 / fps, truth=truth,
        settings=settings,
    )  # fmt: skip
