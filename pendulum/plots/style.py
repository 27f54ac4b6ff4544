"""The house style of every figure: palette, rcParams, and the helpers each figure module shares.

:data:`PALETTE` is the Okabe–Ito colour-blind-safe palette and :data:`COLORS`
assigns it to roles (``x`` and ``y``, numerics and each theory). :data:`STYLE`
holds the shared rcParams; :func:`style` applies them as a context manager and
:func:`styled` wraps a figure function in it.

Importing this module inside a Jupyter kernel selects the inline backend (when
``MPLBACKEND`` names a non-interactive one) and makes :data:`STYLE` the session's
rcParams; in scripts and pytest it changes nothing.
"""

from __future__ import annotations

import contextlib
import functools

import matplotlib as mpl
import matplotlib.pyplot as plt

from ..labels import AXIS_LABELS, COMPONENT_COLORS, GEOMETRY_COLORS, PALETTE, SOURCE_COLORS

__all__ = [
    "PALETTE",
    "COLORS",
    "LABELS",
    "STYLE",
    "style",
    "styled",
    "figure",
    "axes_or_new",
    "tidy",
    "legend_below",
    "legend_above",
    "kernel_shell",
    "release_label",
]


def kernel_shell():
    """The IPython shell of a Jupyter kernel this runs in, or None (scripts, pytest)."""
    import sys

    if "ipykernel" not in sys.modules:
        return None
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover - ipykernel always brings IPython
        return None
    shell = get_ipython()
    return shell if shell is not None and hasattr(shell, "kernel") else None


def show_figures_in_kernels() -> bool:
    """Use the inline backend in a Jupyter kernel, whatever ``MPLBACKEND`` says.

    ipykernel selects its inline backend only when ``MPLBACKEND`` is unset. With
    ``MPLBACKEND=Agg`` exported (as CI and many build scripts do) every figure of an
    executed notebook is drawn and then silently dropped: the built book has no
    figures. A kernel always wants its figures shown, so in a kernel whose backend is
    a non-interactive one this switches to ``%matplotlib inline``. Outside a kernel
    (scripts, pytest) nothing changes. Returns True when it switched.
    """
    shell = kernel_shell()
    if shell is None:
        return False
    current = getattr(mpl.rcParams, "_get_backend_or_none", mpl.get_backend)
    backend = str(current() or "").lower()
    if backend not in ("agg", "pdf", "svg", "ps", "cairo", "template"):
        return False
    shell.run_line_magic("matplotlib", "inline")
    return True


show_figures_in_kernels()


#: The Okabe–Ito palette, and colours by role: from :mod:`pendulum.labels`, the one table.
#: The same role has the same colour in every figure.
COLORS = {**COMPONENT_COLORS, **SOURCE_COLORS, **GEOMETRY_COLORS}

#: Axis labels (symbol and unit) of the paper's quantities (:data:`pendulum.labels.AXIS_LABELS`).
LABELS = AXIS_LABELS


def release_label(traj) -> str:
    """The release of a record as a panel title: ``κ``, ``x_0`` and ``y_0`` to three digits."""
    # Three significant digits: a fitted κ or a measured amplitude has no more.
    return rf"$\kappa={traj.kappa:.3g}$, $x_0={traj.x0:.3g}$, $y_0={traj.y0:.3g}$"


_CYCLE = [PALETTE[k] for k in ("blue", "orange", "green", "vermillion", "purple", "sky", "black")]

#: Shared rcParams of every figure of the course.
STYLE = {
    "axes.prop_cycle": mpl.cycler(color=_CYCLE),
    "axes.grid": True,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "axes.titlesize": 10,
    "axes.labelsize": 10,
    "font.size": 10,
    "grid.alpha": 0.3,
    "grid.linewidth": 0.6,
    "legend.fontsize": 8.5,
    "legend.frameon": False,
    "lines.linewidth": 1.2,
    "lines.markersize": 4.5,
    "xtick.labelsize": 9,
    "ytick.labelsize": 9,
    # 150 dpi: crisp on high-density screens; the book shows images at most at the page
    # width, so a figure 7.5 in wide is downscaled, never blown up.
    "figure.dpi": 150,
    "savefig.dpi": 150,
    "figure.constrained_layout.use": True,
    "mathtext.fontset": "dejavusans",
}


def house_style_in_kernels() -> bool:
    """In a Jupyter kernel, make :data:`STYLE` the session's rcParams.

    Every page of the book imports this module, so a figure drawn there with plain
    pyplot (a quick log-log plot, a student's own figure) has the same fonts, colours
    and resolution as the course's figures, which draw inside :func:`style` anyway.
    Outside a kernel (scripts, pytest) nothing changes. Returns True when it applied.
    """
    shell = kernel_shell()
    if shell is None:
        return False
    interactive = mpl.rcParams["interactive"]
    mpl.rcParams.update(STYLE)
    dict.update(mpl.rcParams, {"interactive": interactive})
    return True


house_style_in_kernels()


@contextlib.contextmanager
def style():
    """Apply the course's :data:`STYLE` inside a ``with`` block.

    On leaving, every rcParam is restored except ``interactive``: the first
    figure of a Jupyter session activates the inline backend, which turns
    interactive mode on; restoring it would stop later figures from being
    shown.
    """
    keep = {}
    try:
        with mpl.rc_context(STYLE):
            try:
                yield
            finally:
                keep = {"interactive": mpl.rcParams["interactive"]}
    finally:
        dict.update(mpl.rcParams, keep)


def styled(fn):
    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        with style():
            return fn(*args, **kwargs)

    return wrapper


def axes_or_new(ax, *, figsize=(5.0, 3.2)):
    """``(fig, ax)``: the given axes and their figure, or a new styled-size figure."""
    if ax is None:
        fig, ax = plt.subplots(figsize=figsize)
        return fig, ax
    return ax.figure, ax


def tidy(ax):
    """Apply the style to axes made outside :func:`style`."""
    ax.grid(True, alpha=STYLE["grid.alpha"], linewidth=STYLE["grid.linewidth"])
    for side in ("top", "right"):
        ax.spines[side].set_visible(False)


@styled
def figure(*, nrows: int = 1, ncols: int = 1, figsize=None, **kwargs):
    """An empty styled figure with a grid of axes (``plt.subplots``).

    Returns
    -------
    fig, axes
    """
    if figsize is None:
        figsize = (min(3.2 * ncols + 0.6, 9.5), 2.9 * nrows + 0.3)
    fig, axes = plt.subplots(nrows, ncols, figsize=figsize, **kwargs)
    return fig, axes


def legend_below(ax, *, ncols: int = 2, **kwargs):
    """A legend under the axes, below the tick labels and the x label, clear of the data."""
    from matplotlib.transforms import offset_copy

    below = offset_copy(ax.transAxes, fig=ax.figure, y=-34, units="points")
    kwargs.setdefault("fontsize", 7.5)
    return ax.legend(
        loc="upper center", bbox_to_anchor=(0.5, 0.0), bbox_transform=below, ncols=ncols, **kwargs
    )


def legend_above(ax, *, ncols: int = 3, **kwargs):
    """A legend above the axes, right-aligned, clear of the data."""
    return ax.legend(loc="lower right", bbox_to_anchor=(1.0, 1.0), ncols=ncols, **kwargs)
