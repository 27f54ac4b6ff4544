"""The bob moving: a matplotlib animation of a record, and the same as embeddable HTML."""

from __future__ import annotations

import math

import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np

from ..records import Trajectory
from .style import COLORS, LABELS, style, tidy

__all__ = ["animation", "animation_html"]


# ----------------------------------------------------------------- animation
def animation(
    traj: Trajectory,
    *,
    n_frames: int = 64,
    trail: float = 2 * math.pi,
    figsize=(3.7, 4.1),
    dpi: int = 80,
    interval: int = 80,
):
    """The bob moving, with its recent trace and the pattern built so far.

    The frames are spread evenly over the whole record, so that each frame
    jumps many oscillations and the animation shows the *slow* evolution:
    the bright trace is the last ``trail`` time units (one oscillation by
    default, the short-term ellipse), the faint one everything before.

    Parameters
    ----------
    traj : Trajectory
    n_frames : int
    trail : float
        Length of the bright trace, in units of ``1/ω_y``.
    figsize, dpi :
        Size of each frame; keep small for embedding.
    interval : int
        Milliseconds between frames.

    Returns
    -------
    matplotlib.animation.FuncAnimation
        Its figure is ``anim._fig``; it is closed so that it is not shown
        twice in a notebook.
    """
    from matplotlib.animation import FuncAnimation

    if isinstance(n_frames, bool) or not isinstance(n_frames, int) or n_frames < 2:
        raise ValueError(f"n_frames must be an integer >= 2; got {n_frames!r}")
    big = {"font.size": 11, "axes.labelsize": 11, "xtick.labelsize": 10, "ytick.labelsize": 10}
    with style(), mpl.rc_context(big):
        fig, ax = plt.subplots(figsize=figsize, dpi=dpi)
        ax.locator_params(nbins=5)
        lim = 1.1 * max(np.max(np.abs(traj.x)), np.max(np.abs(traj.y)))
        ax.set_xlim(-lim, lim)
        ax.set_ylim(-lim, lim)
        ax.set_aspect("equal")
        ax.set_xlabel(LABELS["x"])
        ax.set_ylabel(LABELS["y"])
        tidy(ax)
        # the faint pattern opaque, light and without antialiasing: each pixel is background
        # or pattern, which keeps the frames small (see evolution)
        light = 1 - 0.55 * (1 - np.array(mpl.colors.to_rgb(COLORS["pattern"])))
        (past,) = ax.plot([], [], color=light, lw=0.5, antialiased=False, label="pattern")
        (recent,) = ax.plot([], [], color=COLORS["ellipse"], lw=1.8, label="last oscillation")
        (bob,) = ax.plot([], [], "o", color=COLORS["bob"], ms=6, label="bob")
        title = ax.set_title("", fontsize=11)
        leg = ax.legend(
            loc="upper center",
            bbox_to_anchor=(0.5, -0.17),
            ncols=3,
            fontsize=9,
            handlelength=1.2,
            columnspacing=0.8,
        )
        leg.legend_handles[0].set_linewidth(1.5)
        leg.legend_handles[0].set_alpha(1.0)
    n_trail = max(2, int(round(trail / traj.mean_dt)))
    stops = np.linspace(n_trail, len(traj.t) - 1, n_frames).astype(int)
    step = max(1, len(traj.t) // 3000)  # thin the faint pattern (smaller frames)

    def draw(k):
        i = stops[k]
        past.set_data(traj.x[:i:step], traj.y[:i:step])
        recent.set_data(traj.x[i - n_trail : i + 1], traj.y[i - n_trail : i + 1])
        bob.set_data([traj.x[i]], [traj.y[i]])
        title.set_text(f"t = {traj.t[i]:.0f}")
        return past, recent, bob, title

    anim = FuncAnimation(fig, draw, frames=n_frames, interval=interval, blit=False)
    plt.close(fig)
    return anim


def animation_html(
    traj: Trajectory,
    *,
    embed_limit_mb: float = 3.0,
    frame_format: str = "jpeg",
    quality: int = 60,
    alt: str | None = None,
    **kwargs,
) -> str:
    """:func:`animation` as self-contained HTML/JavaScript (matplotlib's ``HTMLWriter``).

    The frames are embedded as JPEG by default: the dense pattern makes PNG
    frames four times larger. At the default size and ``quality`` a frame
    takes about 12 kB (16 kB in the page, base64-encoded).

    Parameters
    ----------
    traj : Trajectory
    embed_limit_mb : float
        matplotlib's ``animation.embed_limit``; frames beyond it are dropped
        (with a warning), so keep the animation below it.
    frame_format : {"jpeg", "png"}
    quality : int
        JPEG quality, 1 to 95 (keyword-only); ignored for PNG.
    alt : str, optional
        Alt text of the animation's image, for screen readers (keyword-only); default a
        sentence saying what the frames show.
    **kwargs
        Passed to :func:`animation`.
    """
    import html
    import tempfile
    from pathlib import Path

    from matplotlib.animation import HTMLWriter

    if frame_format not in ("jpeg", "png"):
        raise ValueError(f"frame_format must be 'jpeg' or 'png'; got {frame_format!r}")
    if isinstance(quality, bool) or not isinstance(quality, int) or not 1 <= quality <= 95:
        raise ValueError(f"quality must be an integer from 1 to 95; got {quality!r}")
    anim = animation(traj, **kwargs)
    rc = {"animation.embed_limit": embed_limit_mb, "animation.frame_format": frame_format}
    savefig = {"pil_kwargs": {"quality": quality}} if frame_format == "jpeg" else {}
    with mpl.rc_context(rc), tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp, "animation.html")
        writer = HTMLWriter(fps=1000 / anim._interval, embed_frames=True, default_mode="loop")
        # The figure's own dpi: in a kernel the house style sets savefig.dpi to 150, which
        # would triple the pixels (and the page's weight) of every frame.
        anim.save(str(path), writer=writer, dpi=anim._fig.dpi, savefig_kwargs=savefig)
        text = path.read_text()
    if alt is None:
        alt = (
            f"Animation in {kwargs.get('n_frames', 64)} frames of the bob in the horizontal "
            "plane: the bob, its last oscillation and the pattern it has drawn so far"
        )
    # matplotlib's controls are 11 buttons of 36 px and a 374 px slider: on a phone they
    # overflow the page. Let them shrink with the screen, and the frame too.
    narrow = (
        "<style>.animation{max-width:100%}.animation img{max-width:100%;height:auto}"
        "input[type=range].anim-slider{width:min(374px,100%)}"
        ".anim-buttons button{width:min(36px,8vw)}</style>"
    )
    text = text.replace('<div class="animation">', narrow + '\n<div class="animation">', 1)
    return text.replace("<img id=", f'<img alt="{html.escape(alt)}" id=', 1)
