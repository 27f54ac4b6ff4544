"""The package's one progress-bar helper (tqdm-based).

:func:`progress_bar` is what :func:`pendulum.simulate_many` and the studies
show while a sweep runs; :func:`track` wraps an iterable in the same bar.
Both do nothing when ``enabled`` is false or tqdm does not import, so callers
never branch on it.

>>> from pendulum.progress import progress_bar
>>> with progress_bar(3, enabled=False, desc="simulating") as bar:
...     for _ in range(3):
...         bar.update(1)
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from typing import Any

__all__ = ["progress_bar", "track"]


class _NoBar:
    """A stand-in with tqdm's interface that shows nothing."""

    def update(self, k: int = 1) -> None:
        pass

    def close(self) -> None:
        pass

    def __enter__(self) -> _NoBar:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def progress_bar(
    total: int | None, *, enabled: bool = True, desc: str | None = None, unit: str = "run"
) -> Any:
    """A progress bar over ``total`` steps: ``bar.update(k)``, ``bar.close()``.

    Parameters
    ----------
    total : int or None
        Number of steps (``None``: unknown).
    enabled : bool
        ``False`` returns a bar that shows nothing.
    desc : str, optional
        Label shown before the bar, e.g. ``"simulating"``.
    unit : str
        Name of one step.

    Returns
    -------
    tqdm.auto.tqdm or a silent stand-in
        Usable as a context manager either way.
    """
    if not enabled:
        return _NoBar()
    try:
        from tqdm.auto import tqdm
    except ImportError:  # pragma: no cover - tqdm ships with the test environment
        return _NoBar()
    return tqdm(total=total, desc=desc, unit=unit)


def track(
    items: Iterable,
    *,
    enabled: bool = True,
    desc: str | None = None,
    unit: str = "run",
    total: int | None = None,
) -> Iterator:
    """Yield ``items`` while a :func:`progress_bar` counts them."""
    if total is None:
        try:
            total = len(items)  # type: ignore[arg-type]
        except TypeError:
            total = None
    with progress_bar(total, enabled=enabled, desc=desc, unit=unit) as bar:
        for item in items:
            yield item
            bar.update(1)
