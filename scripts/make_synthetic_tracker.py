"""Make the book's worked dataset: a SYNTHETIC Tracker export of a filmed pendulum.

    python scripts/make_synthetic_tracker.py [pendulum/data/synthetic_tracker.txt]

Not a measurement. The bob's motion comes from the package's most complete
model (``model="exact"``: the 3-D rod with the exact spherical geometry) with
linear damping, seen the way a phone camera and Tracker would see it: 30
frames per second, about 1 mm of tracking noise, positions rounded to 0.5 mm
pixels, a few dropped frames, a camera turned by a small angle and an offset
origin. The settings (the truth an analysis should recover) are written into
the file's first lines as JSON, after a line saying that the data are
synthetic.
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

from pendulum.lab import synthetic_measurement, write_tracker

#: The truth. Lengths in m, times in s, angles in rad; kappa, gamma, damping,
#: x0, y0 dimensionless as in the paper (x0, y0 in units of the length).
SETTINGS = dict(
    kappa=0.05,
    x0=0.05,
    y0=0.10,
    length=1.0,
    duration_s=300.0,
    fps=30.0,
    noise=1e-3,
    damping=3e-4,
    seed=2018,
    g=9.81,
    pixel=5e-4,
    offset=(0.012, -0.437),
    rotate=math.radians(2.0),
    start_s=1.5,
    dropped=0.01,
    model="exact",
    gamma=0.1,
)


def make(path, **changes) -> Path:
    """Write the dataset with ``SETTINGS`` updated by ``changes``; return the path."""
    settings = {**SETTINGS, **changes}
    m = synthetic_measurement(**settings)
    truth = {**settings, "offset": list(settings["offset"])}
    comments = [
        "SYNTHETIC DATA - not a measurement: simulated by scripts/make_synthetic_tracker.py",
        "(pendulum.lab.synthetic_measurement, exact model with damping) and written",
        "in Tracker's text layout. The camera frame is turned by 'rotate' (rad) from the rod's.",
        "truth: " + json.dumps(truth, sort_keys=True),
    ]
    path = Path(path)
    write_tracker(path, m.t, m.x, m.y, name="mass A", comments=comments)
    return path


def truth(path) -> dict:
    """The settings stored in a dataset's ``# truth:`` line."""
    with open(path, encoding="utf-8") as fh:
        for line in fh:
            if line.startswith("# truth: "):
                return json.loads(line[len("# truth: ") :])
    raise ValueError(f"{path} has no '# truth:' line")


if __name__ == "__main__":
    out = make(sys.argv[1] if len(sys.argv) > 1 else "pendulum/data/synthetic_tracker.txt")
    print(f"wrote {out} ({out.stat().st_size / 1024:.0f} kB)")
