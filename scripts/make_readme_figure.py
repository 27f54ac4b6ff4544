"""Draw the README's picture: the pattern the bob traces over two modulation periods.

    python scripts/make_readme_figure.py [docs/pattern.png]

The paper's example: kappa = 0.01, released from rest at x0 = 0.1, y0 = 0.2
(dimensionless, lengths in units of the string length). The modulation period T
is measured from a long run with ``pendulum.modulation``; the figure shows the
trajectory over 0 <= t <= 2T, the interval of the paper's evolution figure,
drawn by ``pendulum.plots.trajectory``.
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
from PIL import Image  # noqa: E402

import pendulum  # noqa: E402
import pendulum.plots  # noqa: E402

KAPPA, X0, Y0 = 0.01, 0.1, 0.2


def main(out: str = "docs/pattern.png") -> Path:
    period = pendulum.modulation(pendulum.simulate(KAPPA, X0, Y0, t_max=8000.0)).period
    traj = pendulum.simulate(KAPPA, X0, Y0, t_max=2 * period, n=40_000)

    title = (
        f"$\\kappa = {KAPPA}$, $(x_0, y_0) = ({X0}, {Y0})$, "
        f"$0 \\leq t \\leq 2T$, $T = {period:.0f}$"
    )
    fig, ax = plt.subplots(figsize=(5, 5.4), dpi=100)
    pendulum.plots.path(traj, ax=ax, lw=0.35, label="pendulum.simulate", title=title)
    fig.tight_layout()
    path = Path(out)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    # A 64-colour palette keeps the antialiased mesh of lines well under 200 kB.
    with Image.open(path) as img:
        img.convert("RGB").quantize(colors=64, method=Image.Quantize.FASTOCTREE).save(
            path, optimize=True
        )
    print(f"{path}: {path.stat().st_size / 1024:.0f} kB, T = {period:.1f} ({traj.backend})")
    return path


if __name__ == "__main__":
    main(*sys.argv[1:])
