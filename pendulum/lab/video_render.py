"""Rendered videos of a pendulum of known truth, to test :mod:`pendulum.lab.video`.

:func:`render_video` draws a shaded sphere (the bob) at given positions onto
a textured background (smooth blotches, a grid of floor tiles and a few dark
bars: clutter the tracker must ignore), with the string from the bob to the
suspension point's image, motion blur (the bob averaged over the exposure),
a lighting drift (a slow change of brightness), sensor noise, and encodes it
as H.264 in MP4 with PyAV. :func:`render_pendulum` does this for a
simulation (:func:`pendulum.simulate`) seen from below at a chosen pixel
scale, and returns the truth in the pixels and metres a tracker should find.

Frames are rendered and encoded one at a time (bounded memory). Pixel
centres are at integer coordinates (the convention of
:class:`pendulum.lab.video.VideoTrack`).
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from typing import Any

import numpy as np

__all__ = ["RenderedVideo", "render_video", "render_pendulum", "background_texture"]


@dataclass(frozen=True, eq=False)
class RenderedVideo:
    """A rendered video and its truth.

    Attributes
    ----------
    path : str
    t : ndarray
        Frame times in s (the time stamps written).
    col, row : ndarray
        The bob's centre in pixels at each frame's time (mid-exposure).
    scale : float
        Metres per pixel.
    x, y : ndarray
        The bob's position in metres (rod's axes, release convention of
        :func:`pendulum.simulate`), ``x = (col − col0) · scale``,
        ``y = −(row − row0) · scale``.
    truth : dict
        The simulation's parameters (κ, release, length, ...), if any.
    settings : dict
        The rendering's parameters.
    """

    path: str
    t: np.ndarray
    col: np.ndarray
    row: np.ndarray
    scale: float
    x: np.ndarray
    y: np.ndarray
    truth: dict[str, Any] = field(default_factory=dict)
    settings: dict[str, Any] = field(default_factory=dict)


def background_texture(height: int, width: int, *, seed: int = 0) -> np.ndarray:
    """A cluttered floor in [0.45, 0.9]: blotches, tile lines and dark bars."""
    from scipy import ndimage

    rng = np.random.default_rng(seed)
    blot = ndimage.gaussian_filter(rng.normal(size=(height, width)), 6.0)
    blot = blot / (np.abs(blot).max() + 1e-12)
    fine = ndimage.gaussian_filter(rng.normal(size=(height, width)), 1.0)
    fine = fine / (np.abs(fine).max() + 1e-12)
    img = 0.68 + 0.12 * blot + 0.04 * fine
    rr, cc = np.mgrid[0:height, 0:width]
    tile = max(16, min(height, width) // 5)
    img -= 0.08 * ((rr % tile < 2) | (cc % tile < 2))  # tile joints
    for _ in range(3):  # a few dark bars (a table leg, a cable)
        r0, c0 = rng.integers(0, height), rng.integers(0, width)
        h, w = (int(rng.integers(2, 5)), int(rng.integers(width // 6, width // 3)))
        if rng.random() < 0.5:
            h, w = w, h
        img[r0 : r0 + h, c0 : c0 + w] -= 0.15
    return np.clip(img, 0.45, 0.9).astype(np.float32)


def _sphere_patch(frac_r, frac_c, R, albedo, light, ss):
    """Coverage and shaded value of a sphere of radius R at (frac_r, frac_c) in its patch."""
    n = int(math.ceil(R)) + 2
    size = 2 * n + 1
    off = (np.arange(ss) + 0.5) / ss - 0.5
    rr = (np.arange(size) - n)[:, None, None, None] + off[None, None, :, None] - frac_r
    cc = (np.arange(size) - n)[None, :, None, None] + off[None, None, None, :] - frac_c
    q = (rr * rr + cc * cc) / (R * R)
    inside = q < 1.0
    nz = np.sqrt(np.clip(1.0 - q, 0.0, 1.0))
    lr, lc, lz = light
    lam = np.clip((-rr / R) * lr + (cc / R) * lc + nz * lz, 0.0, None)
    spec = np.clip((-rr / R) * lr + (cc / R) * lc + nz * lz, 0.0, 1.0) ** 40
    shade = albedo * (0.35 + 0.65 * lam) + 0.25 * spec
    cov = inside.mean(axis=(2, 3))
    val = np.where(inside, shade, 0.0).sum(axis=(2, 3)) / np.maximum(inside.sum(axis=(2, 3)), 1)
    return n, cov, val


def _line(img, p, q, width, value):
    """Draw an anti-aliased segment p→q (row, col) of ``width`` px onto ``img`` in place."""
    H, W = img.shape
    r0 = max(int(math.floor(min(p[0], q[0]) - width - 1)), 0)
    r1 = min(int(math.ceil(max(p[0], q[0]) + width + 2)), H)
    c0 = max(int(math.floor(min(p[1], q[1]) - width - 1)), 0)
    c1 = min(int(math.ceil(max(p[1], q[1]) + width + 2)), W)
    if r1 <= r0 or c1 <= c0:
        return
    rr, cc = np.mgrid[r0:r1, c0:c1].astype(np.float64)
    dr, dc = q[0] - p[0], q[1] - p[1]
    L2 = dr * dr + dc * dc
    s = np.clip(((rr - p[0]) * dr + (cc - p[1]) * dc) / L2, 0, 1) if L2 > 0 else 0.0
    dist = np.hypot(rr - p[0] - s * dr, cc - p[1] - s * dc)
    cov = np.clip(width / 2 + 0.5 - dist, 0.0, 1.0) * min(width, 1.0)
    sub = img[r0:r1, c0:c1]
    sub[...] = (1 - cov) * sub + cov * value


def render_video(
    path,
    t,
    col,
    row,
    *,
    width: int,
    height: int,
    radius_px: float,
    pivot: tuple[float, float] | None = None,
    blur: float = 0.0,
    noise: float = 0.0,
    drift: float = 0.0,
    string_px: float = 0.0,
    albedo: float = 0.12,
    crf: int = 18,
    seed: int = 0,
    fps: float | None = None,
    progress: bool = False,
) -> str:
    """Render the bob at ``(col[k], row[k])`` at times ``t[k]`` and encode an MP4 (H.264).

    Parameters
    ----------
    path : str or path-like
        The MP4 to write.
    t, col, row : array_like
        Frame times (s, increasing; uneven times give a variable frame rate)
        and the bob's centre in pixels at each (pixel centres at integers).
    width, height : int
        Frame size, even, ``>= 16``.
    radius_px : float
        The bob's radius in pixels, ``>= 2``.
    pivot : (col, row), optional
        Where the string ends (the suspension point's image); default: the
        mean position.
    blur : float
        Motion blur: the exposure as a fraction of the frame interval,
        ``0 <= blur <= 1`` (the bob is averaged over 5 positions across it).
    noise : float
        Standard deviation of the sensor noise, in grey levels of 255.
    drift : float
        Relative amplitude of the lighting drift (brightness ``1 + drift
        sin(2π t / 17 s)`` plus a ramp of ``drift`` over the video).
    string_px : float
        Width of the string in pixels (0: no string; below 1, a fainter line).
    albedo : float
        The bob's brightness (0 black, 1 white); the background is 0.45-0.9.
    crf : int
        x264 quality (0 lossless ... 51; 18 is visually lossless).
    seed : int
        Background and noise.
    fps : float, optional
        Nominal rate for the container; default from the median frame interval.
    progress : bool
        Show a progress bar.

    Returns
    -------
    str
        The path written.
    """
    import av

    from ..progress import progress_bar

    t = np.asarray(t, dtype=float)
    col = np.asarray(col, dtype=float)
    row = np.asarray(row, dtype=float)
    if not (t.ndim == 1 and t.shape == col.shape == row.shape and len(t) >= 2):
        raise ValueError("t, col and row must be 1-D arrays of equal length >= 2")
    if np.any(np.diff(t) <= 0):
        raise ValueError("t must be strictly increasing")
    if width % 2 or height % 2 or width < 16 or height < 16:
        raise ValueError(f"width and height must be even and >= 16; got {width}x{height}")
    if radius_px < 2:
        raise ValueError(f"radius_px must be >= 2 pixels; got {radius_px!r}")
    if not 0 <= blur <= 1:
        raise ValueError(f"blur must satisfy 0 <= blur <= 1 (fraction of a frame); got {blur!r}")
    dt = float(np.median(np.diff(t)))
    fps = fps or 1.0 / dt
    if pivot is None:
        pivot = (float(np.mean(col)), float(np.mean(row)))
    rng = np.random.default_rng(seed + 1)
    bg = background_texture(height, width, seed=seed)
    light = np.array([0.5, -0.4, 0.77])
    light /= np.linalg.norm(light)
    ss = 4
    nsub = 5 if blur > 0 else 1
    duration = float(t[-1] - t[0]) or 1.0
    # time base: microseconds, so that any time stamp is exact enough
    from fractions import Fraction

    container = av.open(os.fspath(path), mode="w")
    try:
        stream = container.add_stream("libx264", rate=Fraction(fps).limit_denominator(1000))
        stream.width, stream.height = width, height
        stream.pix_fmt = "yuv420p"
        stream.time_base = Fraction(1, 90000)
        stream.codec_context.time_base = Fraction(1, 90000)
        stream.options = {"crf": str(crf), "preset": "veryfast", "tune": "grain"}
        with progress_bar(len(t), enabled=progress, desc="rendering", unit="frame") as bar:
            for k in range(len(t)):
                img = bg.copy()
                # positions across the exposure (centred on the frame's time)
                if nsub > 1:
                    lo, hi = max(k - 1, 0), min(k + 1, len(t) - 1)
                    vr = (row[hi] - row[lo]) / (t[hi] - t[lo])
                    vc = (col[hi] - col[lo]) / (t[hi] - t[lo])
                    taus = (np.arange(nsub) + 0.5) / nsub - 0.5
                    taus = taus * blur * dt
                else:
                    vr = vc = 0.0
                    taus = np.zeros(1)
                if string_px > 0:
                    _line(img, (row[k], col[k]), (pivot[1], pivot[0]), string_px, 0.2)
                acc_cov = None
                for tau in taus:
                    rc, cc_ = row[k] + vr * tau, col[k] + vc * tau
                    ir, ic = int(round(rc)), int(round(cc_))
                    n, cov, val = _sphere_patch(rc - ir, cc_ - ic, radius_px, albedo, light, ss)
                    if acc_cov is None:
                        size = 2 * n + 1 + 2 * int(math.ceil(abs(vr * dt) + abs(vc * dt))) + 4
                        R0, C0 = int(round(row[k])) - size // 2, int(round(col[k])) - size // 2
                        acc_cov = np.zeros((size, size))
                        acc_val = np.zeros((size, size))
                    a, b = ir - n - R0, ic - n - C0
                    acc_cov[a : a + 2 * n + 1, b : b + 2 * n + 1] += cov / len(taus)
                    acc_val[a : a + 2 * n + 1, b : b + 2 * n + 1] += cov * val / len(taus)
                # composite the (blurred) bob onto the frame, clipped to the frame
                size = acc_cov.shape[0]
                r_lo, c_lo = max(R0, 0), max(C0, 0)
                r_hi, c_hi = min(R0 + size, height), min(C0 + size, width)
                if r_hi > r_lo and c_hi > c_lo:
                    cv = acc_cov[r_lo - R0 : r_hi - R0, c_lo - C0 : c_hi - C0]
                    vv = acc_val[r_lo - R0 : r_hi - R0, c_lo - C0 : c_hi - C0]
                    sub = img[r_lo:r_hi, c_lo:c_hi]
                    sub[...] = (1 - cv) * sub + vv
                tt = (t[k] - t[0]) / duration
                gain = 1.0 + drift * (math.sin(2 * math.pi * t[k] / 17.0) + tt - 0.5)
                frame = img * (255.0 * gain)
                if noise > 0:
                    frame += noise * rng.standard_normal(frame.shape, dtype=np.float32)
                frame8 = np.clip(np.rint(frame), 0, 255).astype(np.uint8)
                vf = av.VideoFrame.from_ndarray(frame8, format="gray")
                vf = vf.reformat(format="yuv420p")
                vf.pts = int(round((t[k] - t[0]) * 90000))
                vf.time_base = Fraction(1, 90000)
                for packet in stream.encode(vf):
                    container.mux(packet)
                bar.update(1)
        for packet in stream.encode():
            container.mux(packet)
    finally:
        container.close()
    return os.fspath(path)


def render_pendulum(
    path,
    kappa: float,
    x0: float,
    y0: float,
    *,
    length: float = 1.0,
    duration_s: float = 10.0,
    fps: float = 30.0,
    scale: float = 2e-3,
    width: int = 160,
    height: int = 128,
    radius_m: float = 0.02,
    model: str = "exact",
    gamma: float = 0.1,
    damping: float = 0.0,
    g: float = 9.81,
    jitter: float = 0.0,
    seed: int = 0,
    **render,
) -> RenderedVideo:
    """Render a simulated release seen from below and return its truth.

    The pendulum (:func:`pendulum.simulate`, released from rest at
    ``(x0, y0)`` in units of ``l``) is filmed from ``t = 0`` for
    ``duration_s`` at ``fps``; the rest position is the frame's centre; the
    image's columns are ``x`` and its rows ``−y`` (rows point down); one pixel
    is ``scale`` metres in the plane of the bob.

    Parameters
    ----------
    path : str or path-like
        The MP4 to write.
    kappa, x0, y0, length, model, gamma, damping, g
        As in :func:`pendulum.simulate` (``length`` in m).
    duration_s, fps : float
        Length of the film in seconds, and its frame rate (frames per second).
    scale : float
        Metres per pixel, ``> 0``.
    width, height : int
        Frame size in pixels (even).
    radius_m : float
        The bob's radius in m.
    jitter : float
        Variable frame rate: each frame's time moves by a uniform random
        fraction ``±jitter/2`` of the frame interval, ``0 <= jitter < 1``.
    seed : int
        Background, noise and jitter.
    **render
        ``blur``, ``noise``, ``drift``, ``string_px``, ``albedo``, ``crf``,
        ``progress`` of :func:`render_video`.

    Returns
    -------
    RenderedVideo
    """
    from ..params import check_positive
    from ..simulation import simulate

    check_positive("scale", scale)
    check_positive("duration_s", duration_s)
    check_positive("fps", fps)
    if not 0 <= jitter < 1:
        raise ValueError(f"jitter must satisfy 0 <= jitter < 1; got {jitter!r}")
    n = int(math.floor(duration_s * fps)) + 1
    rng = np.random.default_rng(seed + 7)
    t = np.arange(n) / fps
    if jitter > 0:
        t[1:] += (rng.random(n - 1) - 0.5) * jitter / fps
    omega = math.sqrt(g / length)
    # fine grid, then cubic interpolation at the (possibly uneven) frame times
    n_fine = int(math.ceil(t[-1] * omega / 0.05)) + 2
    traj = simulate(kappa, x0, y0, t_max=t[-1] * omega, n=n_fine, model=model, gamma=gamma,
                    damping=damping)  # fmt: skip
    from scipy.interpolate import CubicSpline

    tau = t * omega
    x = CubicSpline(traj.t, traj.x)(tau) * length
    y = CubicSpline(traj.t, traj.y)(tau) * length
    col0, row0 = (width - 1) / 2, (height - 1) / 2
    col = col0 + x / scale
    row = row0 - y / scale
    render_video(path, t, col, row, width=width, height=height, radius_px=radius_m / scale,
                 pivot=(col0, row0), seed=seed, fps=fps, **render)  # fmt: skip
    truth = dict(kappa=kappa, x0=x0, y0=y0, length=length, g=g, model=model, gamma=gamma,
                 damping=damping)  # fmt: skip
    settings = dict(duration_s=duration_s, fps=fps, scale=scale, width=width, height=height,
                    radius_m=radius_m, jitter=jitter, seed=seed, **render)  # fmt: skip
    return RenderedVideo(path=os.fspath(path), t=t, col=col, row=row, scale=scale, x=x, y=y,
                         truth=truth, settings=settings)  # fmt: skip
