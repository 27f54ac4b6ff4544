"""The widgets' shared toolkit: ipywidgets (if installed), sliders, messages, Voilà.

The course's interactive figures (ipywidgets + matplotlib) live beside this module:
:mod:`~pendulum.interactive.explorer_widget` (:class:`Explorer`),
:mod:`~pendulum.interactive.normal_modes` (:func:`normal_mode_widget`) and
:mod:`~pendulum.interactive.validity` (:func:`validity_widget`). Presentation only:
every number shown is computed by :mod:`pendulum.interactive.explorer`.

The figures are static matplotlib figures rendered to PNG into an
:class:`ipywidgets.Image` that is updated in place, so they work identically
in JupyterLab, in Voilà and in a headless browser. Sliders use
``continuous_update=False``: one update per release of the mouse.
"""

from __future__ import annotations

import html
import os

from ..plots.explorer import FONT

try:
    import ipywidgets as ipw

    _WIDGETS_ERROR: str | None = None
except Exception as exc:  # pragma: no cover - exercised without ipywidgets
    ipw = None
    _WIDGETS_ERROR = f"{type(exc).__name__}: {exc}"

__all__ = ["FONT", "ipw", "require_widgets", "in_voila", "slider", "error_html"]


def require_widgets() -> None:
    """Raise ImportError, saying how to install it, when ipywidgets is missing."""
    if ipw is None:
        raise ImportError(
            f"pendulum.interactive needs ipywidgets ({_WIDGETS_ERROR}); "
            "install it with `pip install 'ipywidgets>=8.1,<9'`"
        )


def in_voila() -> bool:
    """True inside a kernel started by Voilà (it sets ``VOILA_*`` variables)."""
    return any(k.startswith("VOILA_") for k in os.environ)


def slider(cls, name, value, lo, hi, step, desc, *, fmt=None, width="330px"):
    """An ipywidgets slider ``cls`` in the course's look, with the CSS class ``pendulum-<name>``."""
    kw = dict(
        value=value,
        min=lo,
        max=hi,
        step=step,
        description=desc,
        continuous_update=False,
        style={"description_width": "110px"},
        layout=ipw.Layout(width=width),
    )
    if fmt:
        kw["readout_format"] = fmt
    s = cls(**kw)
    s.add_class(f"pendulum-{name}")
    return s


def error_html(text: str) -> str:
    """A chapter widget's error message (shown instead of a traceback)."""
    return (
        "<div style='background:#fde8e8;padding:6px' class='pendulum-error'>"
        f"{html.escape(text)}</div>"
    )
