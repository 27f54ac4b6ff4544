"""Precomputed frames of a live widget, for the static book (no kernel, no network).

A live widget of :mod:`pendulum.widgets` redraws its figure when a control moves.
On the static HTML page no kernel runs, so :func:`record_frames` drives the widget
itself over a small grid of one control at build time and keeps, for each grid
point, the PNG the widget drew, its readout and its numbers (``widget.values``).
:func:`slider_html` turns the frames into an ``<input type=range>`` + ``<img>`` +
numbers line that ``book/_ext/static/frame-slider.js`` (the book's own script)
swaps with no request: every frame is a ``data:`` URI in the page.

The widget is passed in (duck-typed: ``controls``, ``image``, ``readout``,
``values``), so this workflow module imports nothing from the presentation layer,
and the frames are exactly the live widget's pictures and numbers.
"""

from __future__ import annotations

import base64
import html
import json
from dataclasses import dataclass, field

#: The κ grid of chapter 3's static normal-mode figure (on the live slider's 0.005 step).
NORMAL_MODE_KAPPAS = (0.01, 0.02, 0.03, 0.05, 0.07, 0.1, 0.125, 0.15, 0.175, 0.2)

#: Where the chapters find the book's slider script (``book/_ext/static``).
SCRIPT = "../_static/frame-slider.js"


@dataclass(frozen=True)
class Frame:
    """One precomputed frame: the control's value, the widget's PNG and numbers."""

    value: float
    png: bytes
    readout: str
    values: dict = field(default_factory=dict)

    @property
    def src(self) -> str:
        """The PNG as a ``data:`` URI."""
        return "data:image/png;base64," + base64.b64encode(self.png).decode("ascii")


def record_frames(widget, control: str, grid) -> list[Frame]:
    """Drive ``widget``'s control ``control`` over ``grid`` and keep each frame.

    Parameters
    ----------
    widget : ipywidgets.VBox
        A widget of :mod:`pendulum.widgets` with ``controls``, ``image``,
        ``readout`` and ``values``.
    control : str
        The name of the control in ``widget.controls``.
    grid : sequence of float
        The control's values, 1 to 12 of them, inside the control's range.

    Returns
    -------
    list of Frame
        In grid order.
    """
    controls = getattr(widget, "controls", None)
    if not isinstance(controls, dict) or control not in controls:
        names = sorted(controls) if isinstance(controls, dict) else []
        raise ValueError(f"control must be one of {names}, got {control!r}")
    grid = [float(v) for v in grid]
    if not 1 <= len(grid) <= 12:
        raise ValueError(f"grid must have 1 to 12 values, got {len(grid)}")
    slider = controls[control]
    lo, hi = float(slider.min), float(slider.max)
    for v in grid:
        if not lo <= v <= hi:
            raise ValueError(f"grid value {v:g} is outside the control's range [{lo:g}, {hi:g}]")
    start = slider.value
    frames = []
    try:
        for v in grid:
            slider.value = v
            if float(slider.value) != v:  # the slider would snap: the frame would lie
                raise ValueError(f"grid value {v:g} is not on the control's step")
            if not widget.values:
                raise ValueError(f"the widget drew no frame at {control} = {v:g}")
            frames.append(
                Frame(v, bytes(widget.image.value), str(widget.readout.value), dict(widget.values))
            )
    finally:
        slider.value = start
    return frames


def _number(x):
    return x if isinstance(x, str) else float(x)


def slider_html(
    frames, *, label: str, alt: str, start: int = 0, fmt: str = ".3f", script: str = SCRIPT
) -> SliderHTML:
    """The static slider over ``frames``: a range input, an image and the numbers line.

    Parameters
    ----------
    frames : list of Frame
    label : str
        The control's name as shown (``"κ"``).
    alt : str
        The image's alt text; ``{value}`` is replaced by each frame's value.
    start : int
        Index of the frame shown first.
    fmt : str
        Format of the control's value.
    script : str
        URL of ``frame-slider.js`` relative to the page.
    """
    frames = list(frames)
    if not frames:
        raise ValueError("frames must hold at least one frame, got 0")
    if not 0 <= start < len(frames):
        raise ValueError(f"start must be in [0, {len(frames) - 1}], got {start}")
    data = [
        {
            "value": format(f.value, fmt),
            "src": f.src,
            "alt": alt.format(value=format(f.value, fmt)),
            "readout": f.readout,
            "values": {k: _number(v) for k, v in f.values.items()},
        }
        for f in frames
    ]
    payload = json.dumps(data, ensure_ascii=False).replace("</", "<\\/")
    first = data[start]
    grid = ", ".join(d["value"] for d in data)
    esc = html.escape
    markup = (
        '<div class="frame-slider" data-frame-slider>'
        '<div class="frame-slider-control">'
        f'<label>{esc(label)} = <output class="frame-slider-value">{esc(first["value"])}'
        "</output> "
        f'<input type="range" min="0" max="{len(data) - 1}" step="1" value="{start}" '
        f'aria-label="{esc(label)}" aria-valuetext="{esc(label)} = {esc(first["value"])}">'
        "</label></div>"
        f'<img class="frame-slider-image" src="{first["src"]}" alt="{esc(first["alt"])}">'
        f'<div class="frame-slider-readout" aria-live="polite">{first["readout"]}</div>'
        f'<p class="frame-slider-grid">Precomputed when the book was built, {len(data)} frames: '
        f"{esc(label)} = {esc(grid)}.</p>"
        f'<script type="application/json" class="frame-slider-data">{payload}</script>'
        f'<script src="{esc(script)}"></script>'
        "</div>"
    )
    return SliderHTML(markup, data)


class SliderHTML:
    """The slider's markup (``_repr_html_``) and its frames' data."""

    def __init__(self, markup: str, data: list):
        self.markup, self.data = markup, data

    def _repr_html_(self) -> str:
        return self.markup

    def __str__(self) -> str:
        return "\n".join(f"{d['value']}: {d['values']}" for d in self.data)
