"""From a phone video to a track of the bob: decoding, detection, calibration.

A student films the pendulum from below (or above) and :func:`track_video`
finds the bob in every frame, so that :func:`pendulum.lab.analyse` can
take the record without Tracker in between.

Decoding
    `PyAV <https://pyav.basswood-io.com>`_ (the ``video`` extra): its wheels
    carry their own FFmpeg, so H.264 and H.265 in MP4 or MOV (what phones
    write) decode on every platform without a system codec. OpenCV's headless
    wheel decodes too, but it hides the stream's time stamps behind a nominal
    frame rate; phones record with a *variable* frame rate, so every frame's
    own time ``pts × time_base`` is used here. Frames are streamed one at a
    time (memory stays bounded whatever the length of the video) and only the
    luma plane is read: no colour conversion.

Finding the bob
    A background (the per-pixel median of frames spread over the first
    seconds, while the bob moves) is subtracted; its brightness follows the
    lighting by one gain per frame, measured in the region of interest. The
    bob is the compact blob of the largest contrast there (dark or bright,
    found in the first frame, or nearest to ``start``); a morphological
    opening removes the thin string. Its position is the centroid of the
    contrast, each pixel weighted by its share of the bob's own contrast
    (clipped to 1), which uses the partial pixels at the rim: a sub-pixel
    position. The region of interest follows the bob (a constant-velocity
    prediction); a frame in which no blob of the bob's size is found, or in
    which the bob touches the frame's edge, is a *gap* (NaN), never filled.

Calibration
    Positions are pixels (columns right, rows turned to point *up*, so that
    ``x, y`` are right-handed as in Tracker) until a scale in metres per pixel
    is given, directly or from two points of a ruler of known length
    (:func:`scale_from_ruler`). The ruler must lie at the height of the bob:
    a ruler at a distance ``D_r`` from the lens gives a scale wrong by the
    factor ``D_b / D_r`` for a bob at ``D_b``.

Camera tilt
    If the phone is tilted by an angle ``β`` from square to the plane of
    motion, a pinhole camera at a distance ``D`` maps the plane onto the image
    by a constant offset, a *linear* map whose scales along and across the
    tilt axis differ by the factor ``cos β``, and a keystone of relative size
    ``(r/D) tan β`` over a swing of radius ``r`` (:func:`tilted_camera`
    derives it). A linear map that is constant in time keeps the frequency of
    every spectral line; what it changes is (i) the amplitudes, by factors
    between ``1/cos β`` and ``1/cos² β`` (a ruler across the tilt axis absorbs
    the first), which enter κ through the slow flow's amplitude correction;
    and (ii), when the tilt axis is skew to the rod's axes, the angle between
    the directions in which the two main lines swing, so that no rotation
    separates them: each component keeps a trace ``~ (1 − cos β)`` of the
    other line, which moves the measured frequencies slightly. Both effects
    are of order ``1 − cos β ≈ β²/2``: on the record of
    ``tests/test_video_tilt.py`` (κ = 0.05, release (0.03, 0.06) l, 180 s)
    ``δκ/κ ≈ 0.1 (1 − cos β)`` for a tilt about a rod axis and
    ``≈ 0.22 (1 − cos β)`` about a skew one, ``δT/T`` 0 and
    ``≈ −0.16 (1 − cos β)``: below 0.1 % at 5°, about 0.3 % at 10°. Keep the
    phone level within 5° (a spirit-level app, or the phone lying on a
    glass plate), or measure the tilt and take it into the error budget. The
    keystone's combination lines (at ``2σ`` and ``σ_x ± σ_y``) lie far from
    the main lines and do not move them.

The output is the Tracker text layout that :func:`pendulum.lab.load_csv`
reads (:meth:`VideoTrack.to_tracker`), with a column ``quality`` per frame
and empty cells for the gaps.
"""

from __future__ import annotations

import math
import os
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

import numpy as np

__all__ = [
    "VIDEO_EXTENSIONS",
    "VideoInfo",
    "VideoTrack",
    "is_video",
    "probe",
    "frames",
    "track_video",
    "scale_from_ruler",
    "tilted_camera",
    "MAX_LOST",
]

#: File name endings treated as videos by ``python -m pendulum analyse``.
VIDEO_EXTENSIONS = (".mp4", ".mov", ".m4v", ".avi", ".mkv", ".webm", ".3gp", ".mts", ".m2ts")
#: Largest fraction of frames in which the bob may be lost before tracking is refused.
MAX_LOST = 0.2
#: Formats whose first plane is 8-bit luma (read directly, no conversion).
_LUMA8 = {"yuv420p", "yuvj420p", "yuv422p", "yuvj422p", "yuv444p", "yuvj444p", "nv12", "nv21",
          "gray", "gray8"}  # fmt: skip
#: Container formats of still images (PyAV opens those as one-frame "videos").
_STILL = ("image2", "png_pipe", "jpeg_pipe", "bmp_pipe", "tiff_pipe", "webp_pipe", "gif")


def is_video(path) -> bool:
    """Whether ``path`` names a video by its ending (one of :data:`VIDEO_EXTENSIONS`)."""
    return os.fspath(path).lower().endswith(VIDEO_EXTENSIONS)


def _av():
    try:
        import av
    except ImportError:  # pragma: no cover - the video extra is installed in the tests
        raise ValueError(
            "reading videos needs PyAV: pip install 'asymmetric-pendulum-course[video]' "
            "(or pip install av)"
        ) from None
    return av


@dataclass(frozen=True)
class VideoInfo:
    """What the container says about a video's picture stream.

    Attributes
    ----------
    path : str
    width, height : int
        Frame size in pixels.
    n_frames : int or None
        Frame count from the header (``None`` if not stored; a phone's VFR
        file may store an estimate).
    duration_s : float or None
    fps : float or None
        The container's average frame rate (only for the progress bar and the
        report: the times used are each frame's own).
    codec : str
    """

    path: str
    width: int
    height: int
    n_frames: int | None
    duration_s: float | None
    fps: float | None
    codec: str


def _open(path):
    """Open ``path``; every failure is a ValueError naming the file and what to do."""
    av = _av()
    name = os.fsdecode(path)
    if not os.path.exists(name):
        raise ValueError(f"{name}: no such file")
    if os.path.isdir(name):
        raise ValueError(f"{name} is a folder; give a video file")
    if os.path.getsize(name) == 0:
        raise ValueError(f"{name} is empty (0 bytes): copy the video again from the phone")
    try:
        container = av.open(name)
    except (av.error.FFmpegError, UnicodeDecodeError) as exc:
        raise ValueError(
            f"{name} is not a video that can be read (corrupt or unknown format: "
            f"{str(exc).splitlines()[0] if str(exc) else type(exc).__name__}); "
            "export it again as MP4 (H.264)"
        ) from None
    fmt = container.format.name
    if not container.streams.video:
        kinds = sorted({s.type for s in container.streams})
        container.close()
        what = "audio only" if kinds == ["audio"] else f"streams: {', '.join(kinds) or 'none'}"
        raise ValueError(f"{name} has no picture stream ({what}): give the video file")
    if any(fmt.split(",")[0] == s or fmt.startswith(s) for s in _STILL):
        container.close()
        raise ValueError(f"{name} is a still image ({fmt}), not a video: film the swing")
    return container


def _info(path, container) -> VideoInfo:
    stream = container.streams.video[0]
    cc = stream.codec_context
    duration = None
    if stream.duration is not None and stream.time_base is not None:
        duration = float(stream.duration * stream.time_base)
    elif container.duration is not None:
        duration = container.duration / 1e6
    rate = stream.average_rate or stream.guessed_rate
    return VideoInfo(
        path=os.fsdecode(path), width=int(cc.width), height=int(cc.height),
        n_frames=int(stream.frames) or None, duration_s=duration,
        fps=float(rate) if rate else None, codec=cc.name,
    )  # fmt: skip


def probe(path) -> VideoInfo:
    """The :class:`VideoInfo` of ``path`` (raises ValueError if it is not a video)."""
    container = _open(path)
    try:
        return _info(path, container)
    finally:
        container.close()


def _luma(frame) -> np.ndarray:
    """The frame's luma as a 2-D uint8 array (a view of the plane where possible)."""
    if frame.format.name in _LUMA8:
        plane = frame.planes[0]
        buf = np.frombuffer(plane, dtype=np.uint8)
        return buf.reshape(frame.height, plane.line_size)[:, : frame.width]
    return frame.to_ndarray(format="gray")


def frames(path) -> Iterator[tuple[float, np.ndarray]]:
    """Yield ``(t, luma)`` for every frame of the video ``path``, streamed.

    ``t`` is the frame's own time stamp in seconds (``pts × time_base``, so a
    variable frame rate is honoured), counted from the first frame; ``luma``
    a 2-D ``uint8`` array, valid until the next frame is read (copy it to
    keep it).

    Raises
    ------
    ValueError
        The file is missing, not a video, a still image, audio only, or
        corrupt (also when the damage is found part-way; the message says at
        which time).
    """
    av = _av()
    name = os.fsdecode(path)
    container = _open(path)
    try:
        stream = container.streams.video[0]
        stream.thread_type = "AUTO"
        t0 = None
        last = None
        try:
            for frame in container.decode(stream):
                if frame.pts is None or frame.time_base is None:
                    raise ValueError(
                        f"{name}: a frame has no time stamp; re-encode the video as MP4"
                    )
                t = float(frame.pts * frame.time_base)
                if t0 is None:
                    t0 = t
                t -= t0
                if last is not None and t <= last:
                    continue  # a repeated or out-of-order stamp: keep times increasing
                last = t
                yield t, _luma(frame)
        except av.error.FFmpegError as exc:
            at = f" after t = {last:.3f} s" if last is not None else ""
            raise ValueError(
                f"{name} is corrupt{at} ({str(exc).splitlines()[0]}); export it again as MP4"
            ) from None
        if last is None:
            raise ValueError(f"{name} holds no decodable frame: it is corrupt or empty")
    finally:
        container.close()


def scale_from_ruler(p1, p2, length: float) -> float:
    """Metres per pixel from two points ``p1, p2`` (pixels) a known ``length`` (m) apart.

    Raises
    ------
    ValueError
        If the points coincide or ``length`` is not a positive number.
    """
    from ..params import check_positive

    length = check_positive("ruler length", length)
    (x1, y1), (x2, y2) = (tuple(map(float, p)) for p in (p1, p2))
    d = math.hypot(x2 - x1, y2 - y1)
    if not math.isfinite(d) or d < 1.0:
        raise ValueError(
            f"ruler points must be at least 1 pixel apart; got {p1!r} and {p2!r} ({d:.3g} px)"
        )
    return length / d


def tilted_camera(x, y, tilt: float, *, axis: float = 0.0, distance: float = 1.5):
    """The image of points ``(x, y)`` of the plane of motion in a tilted pinhole camera.

    The camera looks up (or down) at the plane from ``distance`` metres; its
    optical axis is turned by ``tilt`` (radians) from the plane's normal, about
    the in-plane line through the rest position at the angle ``axis`` (radians)
    from ``x``. The focal length equals ``distance``, so a square camera
    (``tilt = 0``) gives back ``(x, y)``. With ``a`` along the tilt axis and
    ``b`` across it, ``ε = b / distance``:

    .. math::

        u = \\frac{a}{\\cos\\beta - \\varepsilon\\sin\\beta}
          = \\frac{a}{\\cos\\beta}\\,(1 + \\varepsilon\\tan\\beta + \\dots),\\qquad
        v = D\\tan(\\beta + \\arctan\\varepsilon)
          = D\\tan\\beta + \\frac{b}{\\cos^2\\beta}\\,(1 + \\varepsilon\\tan\\beta + \\dots),

    a constant offset, a linear map whose two scales differ by the factor
    ``cos β``, and a keystone of relative size ``(b/D) tan β`` (see the
    module's *Camera tilt*). The offset ``D tan β`` is removed here.

    Parameters
    ----------
    x, y : array_like
        Positions in the plane, m (rest position at the origin).
    tilt : float
        The camera's tilt β in radians, ``|tilt| < π/2``.
    axis : float
        Direction of the tilt axis in the plane, radians from ``x``.
    distance : float
        From the lens to the plane, m, ``> 0``.

    Returns
    -------
    (u, v) : ndarray
        Image positions (in metres at the plane's scale on the optical axis),
        in the camera's axes turned with the tilt axis back to ``x``.
    """
    from ..params import check_finite, check_positive

    tilt = check_finite("tilt", tilt)
    if not abs(tilt) < math.pi / 2:
        raise ValueError(f"tilt must satisfy |tilt| < pi/2 (radians); got {tilt!r}")
    axis = check_finite("axis", axis)
    D = check_positive("distance", distance)
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    c, s = math.cos(axis), math.sin(axis)
    a, b = c * x + s * y, -s * x + c * y
    eps = b / D
    u = a / (math.cos(tilt) - eps * math.sin(tilt))
    v = D * (np.tan(tilt + np.arctan(eps)) - math.tan(tilt))
    return c * u - s * v, s * u + c * v


# ================================================================ tracking
@dataclass(frozen=True, eq=False)
class VideoTrack:
    """The bob's position in every frame of a video.

    Attributes
    ----------
    t : ndarray
        Each frame's time in s from the first frame.
    col, row : ndarray
        Sub-pixel position in the image (column right, row down; pixel
        centres at integers); NaN in the frames where the bob was lost.
    quality : ndarray
        Per frame, in [0, 1]: how closely the blob's total contrast matches
        the bob's in the first frame (``min(s, 1/s)`` of their ratio ``s``);
        0 where lost.
    radius_px : float
        The bob's radius in pixels (from its area in the first frame).
    polarity : int
        ``-1`` for a bob darker than the background, ``+1`` for brighter.
    info : VideoInfo
    settings : dict
        The arguments of :func:`track_video`.
    """

    t: np.ndarray
    col: np.ndarray
    row: np.ndarray
    quality: np.ndarray
    radius_px: float
    polarity: int
    info: VideoInfo
    settings: dict[str, Any] = field(default_factory=dict)

    @property
    def found(self) -> np.ndarray:
        """Boolean mask of the frames with a position."""
        return np.isfinite(self.col)

    @property
    def lost_fraction(self) -> float:
        return float(1.0 - self.found.mean())

    def xy(self, *, scale: float | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Positions ``x = col``, ``y = −row`` (pixels), times ``scale`` (m/px) if given."""
        s = 1.0 if scale is None else float(scale)
        return self.col * s, -self.row * s

    def to_tracker(self, path, *, scale: float | None = None) -> None:
        """Write the Tracker text layout :func:`pendulum.lab.load_csv` reads.

        Comment lines (the video, units, bob size, lost frames), the track's
        name, the columns ``t, x, y, quality``; lost frames keep their row
        with empty ``x, y`` cells (``load_csv`` skips them with a warning).
        ``x, y`` are metres with ``scale`` (m/px), else pixels, as the header
        says.
        """
        x, y = self.xy(scale=scale)
        unit = "m" if scale is not None else "px"
        calib = (
            f"calibrated: {scale:.6g} m per pixel"
            if scale is not None
            else "NOT calibrated: x, y in pixels; pass --scale M_PER_PX to analyse"
        )
        lost = int((~self.found).sum())
        with open(path, "w", encoding="utf-8", newline="\n") as fh:
            fh.write(
                f"# tracked by python -m pendulum track from {os.path.basename(self.info.path)}\n"
            )
            fh.write(f"# units: t in s (each frame's own time stamp), x and y in {unit}; {calib}\n")
            fh.write(
                "# axes: x = image column (right), y = image row turned up; origin: pixel (0, 0)\n"
            )
            fh.write(
                f"# video: {self.info.width}x{self.info.height} {self.info.codec}, "
                f"{len(self.t)} frames; bob radius {self.radius_px:.2f} px, "
                f"{'dark' if self.polarity < 0 else 'bright'}; lost in {lost} frames (empty)\n"
            )
            fh.write("# quality: 1 = the blob matches the bob of the first frame, 0 = lost\n")
            fh.write("mass A\n")
            fh.write(f"t\tx ({unit})\ty ({unit})\tquality\t\n")
            for k in range(len(self.t)):
                if self.found[k]:
                    fh.write(f"{self.t[k]:.6f}\t{x[k]:.7g}\t{y[k]:.7g}\t{self.quality[k]:.3f}\t\n")
                else:
                    fh.write(f"{self.t[k]:.6f}\t\t\t0\t\n")


def _background(path, *, n: int, span_s: float, first=None) -> np.ndarray:
    """Per-pixel median of ``n`` frames spread over the first ``span_s`` seconds."""
    info = probe(path)
    span = span_s
    if info.duration_s:
        span = min(span_s, info.duration_s)
    targets = np.linspace(0.0, span, n, endpoint=False)
    stack = []
    k = 0
    for t, luma in frames(path):
        if k < n and t >= targets[k] - 1e-9:
            stack.append(luma.copy())
            k += 1
            while k < n and t >= targets[k]:
                k += 1
        if t > span or k >= n:
            break
    if len(stack) < 3:
        raise ValueError(
            f"{info.path}: only {len(stack)} frame(s); a video of the swing needs many frames"
        )
    return np.median(np.stack(stack), axis=0).astype(np.float32)


def _components(mask, ndimage):
    lab, n = ndimage.label(mask)
    if n == 0:
        return lab, []
    idx = np.arange(1, n + 1)
    areas = ndimage.sum_labels(np.ones_like(lab), lab, idx)
    com = ndimage.center_of_mass(mask, lab, idx)
    return lab, list(zip(idx, areas, com, strict=True))


def _first_detection(luma, bg, start, ndimage, name):
    """Bob in the first frame: (row, col, radius, polarity, contrast)."""
    img = luma.astype(np.float32)
    gain = float(np.median(img) / max(np.median(bg), 1e-6))
    d = img - gain * bg
    mad = float(np.median(np.abs(d - np.median(d)))) * 1.4826
    thr = max(6.0 * mad, 12.0)
    best = None
    for pol in (-1, 1):
        mask = ndimage.binary_opening(pol * d > thr, structure=np.ones((3, 3), bool))
        lab, comps = _components(mask, ndimage)
        for i, area, (r, c) in comps:
            if area < 12:
                continue
            rows, cols = np.nonzero(lab == i)
            h, w = np.ptp(rows) + 1, np.ptp(cols) + 1
            if area / (h * w) < 0.5 or not 0.5 <= h / w <= 2.0:
                continue  # not a compact disc (string, edge, shadow)
            # the bob's contrast: a low quantile over its interior, so that the lit side's
            # pixels also weigh fully in the centroid (no bias toward the shadowed side)
            inner = ndimage.binary_erosion(lab == i, iterations=2)
            vals = pol * d[inner] if inner.any() else pol * d[rows, cols]
            contrast = float(np.percentile(vals, 10))
            if start is not None:
                score = -math.hypot(c - start[0], r - start[1])
                if -score > 3 * math.sqrt(area / math.pi) + 10:
                    continue
            else:
                score = area * contrast
            if best is None or score > best[0]:
                best = (score, r, c, math.sqrt(area / math.pi), pol, contrast)
    if best is None:
        where = f" near --start {start[0]:g},{start[1]:g}" if start is not None else ""
        raise ValueError(
            f"no bob found in the first frame of {name}{where}: no compact moving blob stands "
            "out from the background; film the bob against a plain, contrasting background "
            "(and set it swinging before filming), or give its position with --start X,Y"
        )
    return best[1:]


def track_video(
    path,
    *,
    start: tuple[float, float] | None = None,
    max_lost: float = MAX_LOST,
    background_frames: int = 25,
    background_s: float = 20.0,
    progress: bool = True,
) -> VideoTrack:
    """Track the bob through the video ``path`` (streamed, bounded memory).

    Parameters
    ----------
    path : str or path-like
        A video PyAV can read (phones: H.264 or H.265 in MP4 or MOV).
    start : (float, float), optional
        The bob's ``(column, row)`` in pixels in the first frame, where the
        automatic choice (the compact blob of most contrast) is ambiguous.
    max_lost : float
        Largest fraction of frames in which the bob may be lost,
        ``0 <= max_lost < 1``; more raises ValueError (the bob left the
        frame, or something hides it).
    background_frames : int
        Frames (``>= 5``) whose median is the background.
    background_s : float
        They are spread over this many seconds from the start (``> 0``); the
        bob must move by more than its size meanwhile.
    progress : bool
        Show a progress bar (tqdm).

    Returns
    -------
    VideoTrack

    Raises
    ------
    ValueError
        A bad file (see :func:`frames`), no bob, a bob lost in too many
        frames, or a bad argument (named with its valid range).
    """
    from scipy import ndimage

    from ..params import check_positive
    from ..progress import progress_bar

    name = os.fsdecode(path)
    if not (isinstance(max_lost, (int, float)) and 0 <= max_lost < 1):
        raise ValueError(f"max_lost must satisfy 0 <= max_lost < 1; got {max_lost!r}")
    if not (isinstance(background_frames, int) and background_frames >= 5):
        raise ValueError(f"background_frames must be an integer >= 5; got {background_frames!r}")
    check_positive("background_s", background_s)
    info = probe(path)
    if start is not None:
        sx, sy = (float(v) for v in start)
        if not (0 <= sx < info.width and 0 <= sy < info.height):
            raise ValueError(
                f"--start {sx:g},{sy:g} lies outside the {info.width}x{info.height} frame "
                "(column, row in pixels from the top left)"
            )
        start = (sx, sy)
    bg = _background(path, n=background_frames, span_s=background_s)
    H, W = bg.shape

    ts, cols, rows, quals = [], [], [], []
    state: dict[str, Any] = {}
    total = None
    if info.fps and info.duration_s:
        total = int(round(info.fps * info.duration_s))
    elif info.n_frames:
        total = info.n_frames
    with progress_bar(total, enabled=progress, desc="tracking", unit="frame") as bar:
        for t, luma in frames(path):
            if luma.shape != (H, W):
                raise ValueError(f"{name}: the frame size changes at t = {t:.3f} s")
            if not state:
                r, c, R, pol, contrast = _first_detection(luma, bg, start, ndimage, name)
                state = dict(R=R, pol=pol, C=contrast, hist=[(r, c)], lost=0, W0=None)
            res = _locate(luma, bg, state, ndimage)
            ts.append(t)
            if res is None:
                cols.append(np.nan)
                rows.append(np.nan)
                quals.append(0.0)
                state["lost"] += 1
            else:
                r, c, wsum = res
                if state["W0"] is None:
                    state["W0"] = wsum
                s = wsum / state["W0"]
                cols.append(c)
                rows.append(r)
                quals.append(float(min(s, 1 / s)) if s > 0 else 0.0)
                # after a gap the last position is stale: predict from this one alone
                state["hist"] = [(r, c)] if state["lost"] else (state["hist"] + [(r, c)])[-2:]
                state["lost"] = 0
            bar.update(1)
    t_arr = np.asarray(ts)
    col = np.asarray(cols)
    lost = ~np.isfinite(col)
    if len(t_arr) < 2:
        raise ValueError(f"{name} holds {len(t_arr)} frame(s): a still image, not a video")
    if lost.mean() > max_lost:
        k = int(np.argmax(lost))
        raise ValueError(
            f"the bob was lost in {lost.mean():.0%} of the frames of {name} (first at "
            f"t = {t_arr[k]:.2f} s; at most {max_lost:.0%} allowed): it left the frame or was "
            "hidden; film with the whole swing in view, from farther away"
        )
    return VideoTrack(
        t=t_arr, col=col, row=np.asarray(rows), quality=np.asarray(quals),
        radius_px=float(state["R"]), polarity=int(state["pol"]), info=info,
        settings=dict(start=start, max_lost=max_lost, background_frames=background_frames,
                      background_s=background_s),
    )  # fmt: skip


def _locate(luma, bg, state, ndimage):
    """The bob near its predicted place: (row, col, total weight) or None (lost).

    The region of interest around the predicted place is thresholded at half the bob's
    contrast; of its blobs of about the bob's size, the nearest to the prediction is
    cleaned (a 3x3 opening cuts the string) in its own bounding box only, which keeps
    the work per frame proportional to the bob's size.
    """
    R, C, pol = state["R"], state["C"], state["pol"]
    H, W = bg.shape
    hist = state["hist"]
    if len(hist) == 2 and state["lost"] == 0:
        (r1, c1), (r2, c2) = hist
        pr, pc = 2 * r2 - r1, 2 * c2 - c1
        speed = math.hypot(r2 - r1, c2 - c1)
    else:
        pr, pc = hist[-1]
        speed = 0.0
    half = int(math.ceil(2.5 * R + 2 * speed + 6)) * (2 ** min(state["lost"], 6))
    r0, r1_ = max(int(pr) - half, 0), min(int(pr) + half + 1, H)
    c0, c1_ = max(int(pc) - half, 0), min(int(pc) + half + 1, W)
    if r1_ - r0 < 3 or c1_ - c0 < 3:
        return None
    img = luma[r0:r1_, c0:c1_].astype(np.float32)
    b = bg[r0:r1_, c0:c1_]
    step = max(1, int(min(img.shape) // 48))  # the lighting gain from a sample of pixels
    gain = float(np.median(img[::step, ::step])) / max(float(np.median(b[::step, ::step])), 1e-6)
    d = img - gain * b
    if pol < 0:
        np.negative(d, out=d)
    lab, n = ndimage.label(d > 0.5 * C)
    if n == 0:
        return None
    area0 = math.pi * R * R
    areas = np.bincount(lab.ravel(), minlength=n + 1)
    boxes = ndimage.find_objects(lab)
    good = []
    for i in np.nonzero((areas >= 0.3 * area0) & (areas <= 4.0 * area0))[0]:
        if i == 0:
            continue
        sr, sc = boxes[i - 1]
        dist = math.hypot(
            (sr.start + sr.stop - 1) / 2 + r0 - pr, (sc.start + sc.stop - 1) / 2 + c0 - pc
        )
        good.append((dist, int(i)))
    if not good:
        return None
    _, i = min(good)
    sr, sc = boxes[i - 1]
    m = 3  # margin: the rim's partial pixels and the dilation below
    ra, rb = max(sr.start - m, 0), min(sr.stop + m, lab.shape[0])
    ca, cb = max(sc.start - m, 0), min(sc.stop + m, lab.shape[1])
    core = ndimage.binary_opening(lab[ra:rb, ca:cb] == i, structure=np.ones((3, 3), bool))
    sub, k = ndimage.label(core)
    if k == 0:
        return None
    if k > 1:  # the opening cut off pieces (of the string): keep the largest
        core = sub == (np.argmax(np.bincount(sub.ravel())[1:]) + 1)
    area = int(core.sum())
    if not 0.3 * area0 <= area <= 3.0 * area0:
        return None
    rows = np.nonzero(core.any(axis=1))[0]
    cols = np.nonzero(core.any(axis=0))[0]
    top, bottom = rows[0] + ra + r0, rows[-1] + ra + r0
    left, right = cols[0] + ca + c0, cols[-1] + ca + c0
    if top == 0 or left == 0 or bottom == H - 1 or right == W - 1:
        return None  # touches the frame's edge: partly outside, its centroid would be biased
    support = ndimage.binary_dilation(core, iterations=2)
    w = np.clip(d[ra:rb, ca:cb] / C, 0.0, 1.0) * support
    wsum = float(w.sum())
    if wsum <= 0:
        return None
    rr = np.arange(ra + r0, rb + r0, dtype=np.float64)
    cc = np.arange(ca + c0, cb + c0, dtype=np.float64)
    row = float(w.sum(axis=1) @ rr) / wsum
    col = float(w.sum(axis=0) @ cc) / wsum
    return row, col, wsum
