"""Raster helpers of the widgets: figures without pyplot, fast PNG, cached panels.

Used by the widgets of :mod:`pendulum.interactive` (presentation layer); nothing here knows
about pendulums.
"""

from __future__ import annotations

import struct
import zlib

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

__all__ = ["new_figure", "encode_png", "png", "LayeredFigure"]


def new_figure(figsize, dpi):
    fig = Figure(figsize=figsize, dpi=dpi)
    FigureCanvasAgg(fig)
    return fig


def _png_chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def encode_png(canvas) -> bytes:
    """The canvas as an 8-bit RGB PNG: no row filters, fastest deflate.

    About twice as fast as Pillow's encoder at its fastest setting, and no
    larger for figures like these (mostly white, flat colours).
    """
    rgb = np.asarray(canvas.buffer_rgba())[..., :3]
    h, w, _ = rgb.shape
    rows = np.zeros((h, 3 * w + 1), dtype=np.uint8)  # a leading 0 per row: filter "None"
    rows[:, 1:] = rgb.reshape(h, 3 * w)
    header = struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)  # 8 bits, truecolour RGB
    return (
        b"\x89PNG\r\n\x1a\n"
        + _png_chunk(b"IHDR", header)
        + _png_chunk(b"IDAT", zlib.compress(rows.tobytes(), 1))
        + _png_chunk(b"IEND", b"")
    )


def png(fig) -> bytes:
    """Draw ``fig`` and encode it as PNG."""
    fig.canvas.draw()
    return encode_png(fig.canvas)


class LayeredFigure:
    """Fast redraws of a figure whose panels change limits rarely.

    Each panel (an Axes and the figure region holding it, its labels and its
    legend) is drawn once without its dynamic artists and kept as a bitmap;
    it is redrawn only when its ``key()`` changes. On every render the cached
    panels are pasted back and the dynamic artists drawn over them. The
    result is pixel-identical to a full draw as long as the regions hold
    their panels (the layout is fixed) and dynamic artists lie on top.
    """

    def __init__(self, fig, panels, dynamic):
        self.fig = fig
        self.panels = [
            {"ax": ax, "frac": frac, "key": key, "cached": None, "region": None}
            for ax, frac, key in panels
        ]
        self.dynamic = dynamic
        self.redraws = 0

    def _bbox(self, frac):
        from matplotlib.transforms import Bbox

        w, h = self.fig.canvas.get_width_height()
        x0, y0, x1, y1 = frac
        return Bbox.from_extents(x0 * w, y0 * h, x1 * w, y1 * h)

    def render(self) -> bytes:
        canvas = self.fig.canvas
        r = canvas.get_renderer()
        r.clear()
        self.fig.patch.draw(r)
        shown = [a for a in self.dynamic if a.get_visible()]
        for p in self.panels:
            key = (canvas.get_width_height(), p["key"]())
            if key == p["cached"]:
                canvas.restore_region(p["region"])
                continue
            for a in shown:
                a.set_visible(False)
            try:
                p["ax"].draw(r)
            finally:
                for a in shown:
                    a.set_visible(True)
            p["region"] = canvas.copy_from_bbox(self._bbox(p["frac"]))
            p["cached"] = key
            self.redraws += 1
        for a in shown:
            a.draw(r)
        return encode_png(canvas)
