"""Precomputed frames of a live widget, for the static book (no kernel, no network).

A live widget of :mod:`pendulum.interactive` redraws its figure when a control moves.
On the static HTML page no kernel runs, so :func:`record_frames` (one control) and
:func:`record_grid` (several, e.g. κ × amplitude) drive the widget itself over a
small grid at build time and keep, for each grid point, the PNG the widget drew,
its readout and its numbers (``widget.values``). :func:`slider_html` turns the
frames into one ``<input type=range>`` per control, an ``<img>`` and the readout,
which ``book/_ext/static/frame-slider.js`` (the book's own script, loaded on every
page by ``_config.yml``) swaps with no request: every frame is a ``data:`` URI in
the page.

The widget is passed in (duck-typed: ``controls``, ``image``, ``readout``,
``values``, and ``set(**values)`` if it has one), so this workflow module imports
nothing from the presentation layer, and the frames are the live widget's own
pictures and numbers. ``n_colors=N`` stores each picture with a palette of at most
``N`` colours (Pillow's max-coverage quantizer), which makes a figure's PNG about
five times smaller; :func:`palette_deviation` measures what that changed.
"""

from __future__ import annotations

import base64
import html
import io
import itertools
import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

__all__ = [
    "NORMAL_MODE_KAPPAS",
    "EXPLORER_GRID",
    "N_COLORS",
    "VALIDITY_ALPHAS",
    "MAX_FRAMES",
    "Frame",
    "FrameGrid",
    "record_frames",
    "record_grid",
    "palette_deviation",
    "slider_html",
    "SliderHTML",
]

#: The κ grid of chapter 3's static normal-mode figure (on the live slider's 0.005 step).
NORMAL_MODE_KAPPAS = (0.01, 0.02, 0.03, 0.05, 0.07, 0.1, 0.125, 0.15, 0.175, 0.2)
#: The κ × α grid of chapter 1's static Explorer (on the live sliders' steps, 0.001 and
#: 0.005): from the rigid support (κ = 0) to the paper's largest κ, and from a small swing
#: to the paper's main example (α = 0.1, ``y0 = 2 α``); the points chapter 1's Think!
#: prompts ask about. 15 frames keep the chapter under 3 MB.
EXPLORER_GRID = {"kappa": (0.0, 0.01, 0.02, 0.05, 0.1), "alpha": (0.01, 0.03, 0.1)}
#: Palette size of the book's static frames (keeps chapter 1 under 3 MB, chapter 3 at 1.5).
N_COLORS = 128
#: The α values of chapter 6's static validity widget: the rows of its map.
VALIDITY_ALPHAS = (0.01, 0.02, 0.03, 0.04, 0.05, 0.06)
#: At most this many frames on one slider (the page stays light).
MAX_FRAMES = 30


@dataclass(frozen=True)
class Frame:
    """One precomputed frame: where on the grid, the widget's PNG and its numbers.

    ``value`` is the control's value for one control (:func:`record_frames`) and
    the tuple of the controls' values, in the grid's order, for several
    (:func:`record_grid`).
    """

    value: float | tuple[float, ...]
    png: bytes
    readout: str
    values: dict = field(default_factory=dict)

    @property
    def src(self) -> str:
        """The PNG as a ``data:`` URI."""
        return "data:image/png;base64," + base64.b64encode(self.png).decode("ascii")


@dataclass(frozen=True)
class FrameGrid:
    """Frames over the product of several controls' grids, first control slowest."""

    axes: tuple[tuple[str, tuple[float, ...]], ...]
    frames: tuple[Frame, ...]

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(name for name, _ in self.axes)

    def frame(self, **at: float) -> Frame:
        """The frame at ``name=value`` for every control, e.g. ``frame(kappa=0.01, alpha=0.1)``."""
        if set(at) != set(self.names):
            raise ValueError(f"give a value for each of {list(self.names)}, got {sorted(at)}")
        index = 0
        for name, grid in self.axes:
            v = float(at[name])
            if v not in grid:
                raise ValueError(f"{name} = {v:g} is not on the grid {list(grid)}")
            index = index * len(grid) + grid.index(v)
        return self.frames[index]


def _check_grid(name: str, grid, slider) -> tuple[float, ...]:
    try:
        values = tuple(float(v) for v in grid)
    except (TypeError, ValueError):
        raise ValueError(f"grid of {name} must be a sequence of numbers, got {grid!r}") from None
    if not 1 <= len(values) <= 12:
        raise ValueError(f"grid of {name} must have 1 to 12 values, got {len(values)}")
    if any(not math.isfinite(v) for v in values):
        raise ValueError(f"grid of {name} must be finite, got {list(values)}")
    if len(set(values)) != len(values):
        raise ValueError(f"grid of {name} repeats a value: {list(values)}")
    lo, hi = float(slider.min), float(slider.max)
    step = getattr(slider, "step", None)
    for v in values:
        if not lo <= v <= hi:
            raise ValueError(
                f"grid value {name} = {v:g} is outside the control's range [{lo:g}, {hi:g}]"
            )
        # a value the live slider cannot take would make a frame no reader can reproduce
        if step and abs(round((v - lo) / step) * step + lo - v) > 1e-9 * max(step, abs(v)):
            raise ValueError(
                f"grid value {name} = {v:g} is not on the control's step {step:g} from {lo:g}"
            )
    return values


def _with_palette(png: bytes, n_colors: int | None) -> bytes:
    if n_colors is None:
        return png
    from PIL import Image

    image = Image.open(io.BytesIO(png)).convert("RGB")
    out = io.BytesIO()
    image.quantize(n_colors, method=Image.Quantize.MAXCOVERAGE).save(out, "PNG", optimize=True)
    return out.getvalue()


def palette_deviation(original: bytes, stored: bytes) -> tuple[int, float]:
    """How far a stored (palette) PNG is from the original: (max, mean) over pixels
    of the largest channel difference, in 0–255 steps. Both images must be the same size."""
    from PIL import Image

    a = np.asarray(Image.open(io.BytesIO(original)).convert("RGB"), dtype=np.int16)
    b = np.asarray(Image.open(io.BytesIO(stored)).convert("RGB"), dtype=np.int16)
    if a.shape != b.shape:
        raise ValueError(f"the images differ in size: {a.shape[:2]} and {b.shape[:2]}")
    d = np.abs(a - b).max(axis=2)
    return int(d.max()), float(d.mean())


def _check_colors(n_colors):
    if n_colors is not None and not (isinstance(n_colors, int) and 2 <= n_colors <= 256):
        raise ValueError(f"n_colors must be None or an integer in [2, 256], got {n_colors!r}")


def _controls(widget) -> dict:
    controls = getattr(widget, "controls", None)
    if not isinstance(controls, dict):
        raise ValueError("widget must have a dict of controls (a widget of pendulum.interactive)")
    return controls


def _snapshot(widget, value, what: str) -> Frame:
    if not widget.values or widget.values.get("error"):
        reason = (widget.values or {}).get("error") or "it drew nothing"
        raise ValueError(f"the widget drew no frame at {what}: {reason}")
    readout = str(widget.readout.value)
    message = getattr(widget, "message", None)
    if message is not None and str(message.value).strip():  # what the live widget shows too
        readout = str(message.value) + readout
    return Frame(value, bytes(widget.image.value), readout, dict(widget.values))


def record_frames(widget, control: str, grid, *, n_colors: int | None = None) -> list[Frame]:
    """Drive ``widget``'s control ``control`` over ``grid`` and keep each frame.

    Parameters
    ----------
    widget : ipywidgets.VBox or Explorer
        A widget of :mod:`pendulum.interactive` with ``controls``, ``image``,
        ``readout`` and ``values``.
    control : str
        The name of the control in ``widget.controls``.
    grid : sequence of float
        The control's values, 1 to 12 of them, inside the control's range.
    n_colors : int, optional
        Store each PNG with a palette of at most this many colours (2–256).

    Returns
    -------
    list of Frame
        In grid order; each frame's ``value`` is the control's value.
    """
    g = record_grid(widget, {control: grid}, n_colors=n_colors)
    return [Frame(f.value[0], f.png, f.readout, f.values) for f in g.frames]


def record_grid(widget, grid: Mapping[str, Sequence[float]], *, n_colors=None) -> FrameGrid:
    """Drive several controls of ``widget`` over the product of their grids.

    Parameters
    ----------
    widget : ipywidgets.VBox or Explorer
        As for :func:`record_frames`. If it has ``set(**values)`` (the
        Explorer), each grid point is one update; otherwise the controls are
        moved one after the other.
    grid : mapping of str to sequence of float
        For each control (1 to 3 of them), 1 to 12 values inside its range
        and on its step; at most :data:`MAX_FRAMES` frames in all.
    n_colors : int, optional
        Store each PNG with a palette of at most this many colours (2–256).

    Returns
    -------
    FrameGrid
        The frames in row-major order (the first control varies slowest).
    """
    controls = _controls(widget)
    _check_colors(n_colors)
    if not isinstance(grid, Mapping) or not 1 <= len(grid) <= 3:
        raise ValueError(f"grid must map 1 to 3 control names to values, got {grid!r}")
    unknown = [name for name in grid if name not in controls]
    if unknown:
        raise ValueError(f"control must be one of {sorted(controls)}, got {unknown[0]!r}")
    axes = tuple((name, _check_grid(name, values, controls[name])) for name, values in grid.items())
    count = math.prod(len(values) for _, values in axes)
    if count > MAX_FRAMES:
        raise ValueError(f"the grid has {count} frames; at most {MAX_FRAMES} keep the page light")
    names = [name for name, _ in axes]
    start = {name: controls[name].value for name in names}
    setter = getattr(widget, "set", None)

    def move(point):
        if callable(setter):
            setter(**point)
        else:
            for name, v in point.items():
                controls[name].value = v

    frames = []
    try:
        for combo in itertools.product(*(values for _, values in axes)):
            point = dict(zip(names, combo, strict=True))
            move(point)
            what = ", ".join(f"{n} = {v:g}" for n, v in point.items())
            for name, v in point.items():
                if float(controls[name].value) != v:  # the slider snapped: the frame would lie
                    raise ValueError(f"grid value {name} = {v:g} is not on the control's step")
            f = _snapshot(widget, combo, what)
            frames.append(Frame(combo, _with_palette(f.png, n_colors), f.readout, f.values))
    finally:
        move(start)
    return FrameGrid(axes, tuple(frames))


def _jsonable(x):
    """A widget number for the page's JSON: floats, None for non-finite, lists for arrays."""
    if x is None or isinstance(x, (str, bool)):
        return x
    if isinstance(x, (np.ndarray, list, tuple)):
        return [_jsonable(v) for v in np.asarray(x, dtype=float).ravel()]
    v = float(x)
    return v if math.isfinite(v) else None


def _as_mapping(arg, names, what, *, shared=False):
    if isinstance(arg, Mapping):
        missing = [n for n in names if n not in arg]
        if missing:
            raise ValueError(f"{what} must name every control {list(names)}; missing {missing}")
        return {n: arg[n] for n in names}
    if shared:  # one value for every control
        return dict.fromkeys(names, arg)
    if len(names) != 1:
        raise ValueError(f"{what} must be a mapping of {list(names)} for a grid of several")
    return {names[0]: arg}


def slider_html(
    frames,
    *,
    label,
    alt: str,
    start=0,
    fmt=".3f",
    script: str | None = None,
    fixed: str = "",
) -> SliderHTML:
    """The static slider over ``frames``: one range input per control, an image, the numbers.

    Parameters
    ----------
    frames : list of Frame or FrameGrid
        From :func:`record_frames` (one control) or :func:`record_grid`.
    label : str or mapping
        The control's name as shown (``"κ"``); for a grid, a mapping from
        each control's name to its label.
    alt : str
        The image's alt text; ``{value}`` (one control) or ``{name}`` for
        each control's name is replaced by the frame's value.
    start : int or mapping
        The frame shown first: its index (one control) or the value of each
        control (a grid).
    fmt : str or mapping
        Format of the controls' values.
    script : str, optional
        URL of ``frame-slider.js``, for a page that does not load it (the book
        loads it on every page).
    fixed : str
        What the static version keeps fixed, as a sentence (shown under the
        slider).
    """
    if isinstance(frames, FrameGrid):
        grid = frames
    else:
        frames = list(frames)
        if not frames:
            raise ValueError("frames must hold at least one frame, got 0")
        name = "value"
        grid = FrameGrid(
            ((name, tuple(float(f.value) for f in frames)),),
            tuple(Frame((float(f.value),), f.png, f.readout, f.values) for f in frames),
        )
        if not isinstance(start, int) or not 0 <= start < len(frames):
            raise ValueError(f"start must be an index in [0, {len(frames) - 1}], got {start!r}")
        start = {name: grid.axes[0][1][start]}
    names = grid.names
    labels = _as_mapping(label, names, "label")
    fmts = _as_mapping(fmt, names, "fmt", shared=True)
    starts = _as_mapping(start, names, "start")
    first_index = grid.frames.index(grid.frame(**starts))

    def fmt_at(f):
        return [format(v, fmts[n]) for n, v in zip(names, f.value, strict=True)]

    data = []
    for f in grid.frames:
        at = fmt_at(f)
        sub = {n: a for n, a in zip(names, at, strict=True)}
        text = alt.format(**({"value": at[0]} | sub)) if len(names) == 1 else alt.format(**sub)
        data.append(
            {
                "at": at,
                "src": f.src,
                "alt": text,
                "readout": f.readout,
                "values": {k: _jsonable(v) for k, v in f.values.items()},
            }
        )
    if len(names) == 1:  # one control: keep the frame's plain value beside "at"
        for d in data:
            d["value"] = d["at"][0]
    payload = json.dumps(data, ensure_ascii=False).replace("</", "<\\/")
    first = data[first_index]
    esc = html.escape
    inputs, stated = [], []
    for k, (n, values) in enumerate(grid.axes):
        lab = labels[n]
        shown = [format(v, fmts[n]) for v in values]
        i = values.index(float(starts[n]))
        inputs.append(
            f'<label>{esc(lab)} = <output class="frame-slider-value">{esc(first["at"][k])}'
            "</output> "
            f'<input type="range" min="0" max="{len(values) - 1}" step="1" value="{i}" '
            f'aria-label="{esc(lab)}" aria-valuetext="{esc(lab)} = {esc(first["at"][k])}">'
            "</label>"
        )
        stated.append(f"{esc(lab)} = {esc(', '.join(shown))}")
    grid_text = (
        f"Precomputed when the book was built, {len(data)} frames: " + "; ".join(stated) + "."
    )
    if len(names) > 1:
        grid_text += " Every combination is a frame."
    if fixed:
        grid_text += " " + esc(fixed)
    markup = (
        '<div class="frame-slider" data-frame-slider>'
        '<div class="frame-slider-control">' + "".join(inputs) + "</div>"
        f'<img class="frame-slider-image" src="{first["src"]}" alt="{esc(first["alt"])}">'
        f'<div class="frame-slider-readout" aria-live="polite">{first["readout"]}</div>'
        f'<p class="frame-slider-grid">{grid_text}</p>'
        f'<script type="application/json" class="frame-slider-data">{payload}</script>'
        + (f'<script src="{esc(script)}"></script>' if script else "")
        + "</div>"
    )
    return SliderHTML(markup, data)


class SliderHTML:
    """The slider's markup (``_repr_html_``) and its frames' data."""

    def __init__(self, markup: str, data: list):
        self.markup, self.data = markup, data

    def _repr_html_(self) -> str:
        return self.markup

    def __str__(self) -> str:
        return "\n".join(f"{', '.join(d['at'])}: {d['values']}" for d in self.data)
