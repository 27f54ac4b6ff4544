"""The two result types that every layer of the package shares.

:class:`Trajectory` is what :func:`pendulum.simulate` returns.
:class:`Modulation` is what *every* measurement or prediction of the motion
returns: numerical spectra (:func:`pendulum.modulation`), the paper's
formulas (:func:`pendulum.multiscale.predict`), the resonant slow flow
(:func:`pendulum.slowflow.predict`) and measured data
(:func:`pendulum.lab.analyse`). Numbers and theory therefore compare
field by field.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields
from typing import Any

import numpy as np

from ._checks import check_finite_array
from .labels import FIELD_SYMBOLS

__all__ = ["Trajectory", "Modulation", "MODULATION_FIELDS", "CLOCK_RTOL"]

#: A record is evenly sampled when no sample time is further than this
#: fraction of the mean step from the even grid ``linspace(t[0], t[-1], n)``.
#: Far above the rounding of ``linspace`` (about 1e-16 t/dt) and far below any
#: clock error that matters to a spectrum (a timing error ``e dt`` moves a
#: line's phase by ``ω e dt``, below 1e-6 rad here).
CLOCK_RTOL = 1e-6

#: The sampled arrays of a :class:`Trajectory`.
_ARRAYS = ("t", "x", "y", "vx", "vy", "X", "vX", "dissipated")


#: Field names of :class:`Modulation` that hold the paper's quantities.
MODULATION_FIELDS = (
    "sigma_x",
    "sigma_x_side",
    "sigma_y",
    "sigma_y_side",
    "delta_sigma",
    "zeta_x",
    "zeta_y",
    "period",
)

_SYMBOLS = FIELD_SYMBOLS  # the one table: pendulum.labels


@dataclass(frozen=True, kw_only=True)
class Modulation:
    """Spectral description of the amplitude-modulated motion.

    Built by keyword only: ``Modulation(sigma_x=..., sigma_y=..., ...,
    source="numerics")``.

    All frequencies are angular and dimensionless (units of ``omega_y``);
    the period is in units of ``1/omega_y``. Use
    :meth:`pendulum.Params.seconds` to convert.

    Attributes
    ----------
    sigma_x, sigma_y : float or None
        Frequencies of the main (strongest) spectral line of x and of y.
    sigma_x_side, sigma_y_side : float or None
        Frequencies of the secondary lines, the paper's ``σ_x′ = 2σ_y − σ_x``
        and ``σ_y′ = 2σ_x − σ_y``. ``None`` when there is no modulation.
    delta_sigma : float or None
        ``σ_y − σ_x`` (signed). The average precession rate.
    zeta_x, zeta_y : float or None
        Signed modulation depths: side-line amplitude over main-line
        amplitude, negative when the two lines are in antiphase at ``t = 0``.
        For release from rest this sign is that of the paper's formula
        ``ζ_x = (1 − κ) b² / (2b² − a² − 4κ)``. Zero when there is no
        modulation.
    period : float or None
        Amplitude-modulation period ``T = π / |Δσ|`` (``eq:T``); ``None`` when
        there is no modulation (``Δσ = 0`` within tolerance).
    source : str
        Who produced the record: ``"numerics"``, ``"multiscale"``,
        ``"slowflow"``, ``"experiment"``.
    meta : dict
        Inputs and diagnostics (parameters, amplitudes, line amplitudes...).
    """

    sigma_x: float | None
    sigma_x_side: float | None
    sigma_y: float | None
    sigma_y_side: float | None
    delta_sigma: float | None
    zeta_x: float | None
    zeta_y: float | None
    period: float | None
    source: str = "numerics"
    meta: dict[str, Any] = field(default_factory=dict, compare=False)

    @property
    def has_modulation(self) -> bool:
        """True when a finite modulation period exists."""
        return self.period is not None

    def as_dict(self) -> dict[str, float | None]:
        """The paper's quantities as a plain dict (no ``source``/``meta``)."""
        return {k: getattr(self, k) for k in MODULATION_FIELDS}

    def relative_error(self, reference: Modulation) -> dict[str, float | None]:
        """Field-by-field ``(self - reference) / |reference|``.

        ``None`` where either value is missing or the reference is zero.
        """
        out: dict[str, float | None] = {}
        for k in MODULATION_FIELDS:
            a, b = getattr(self, k), getattr(reference, k)
            out[k] = None if a is None or b is None or b == 0 else (a - b) / abs(b)
        return out

    def table(self, *others: Modulation, digits: int = 6) -> str:
        """A plain-text table comparing this record with others, by field."""
        cols = [self, *others]
        head = f"{'quantity':<10}" + "".join(f"{m.source:>16}" for m in cols)
        lines = [head, "-" * len(head)]
        for k in MODULATION_FIELDS:
            row = f"{_SYMBOLS[k]:<10}"
            for m in cols:
                v = getattr(m, k)
                row += f"{'—':>16}" if v is None else f"{v:>16.{digits}g}"
            lines.append(row)
        return "\n".join(lines)

    def __str__(self) -> str:  # pragma: no cover - formatting only
        return self.table()


@dataclass(frozen=True, eq=False)
class Trajectory:
    """A sampled solution of one of the models.

    Attributes
    ----------
    t, x, y, vx, vy : ndarray
        Sample times and the bob's coordinates and velocities relative to
        the rod's end (dimensionless).
    X, vX : ndarray or None
        Rod-end deflection and velocity (``rod`` and ``exact`` only).
    model : str
        The model's name.
    kappa, gamma : float
        Parameters it ran with.
    x0, y0, vx0, vy0 : float
        The initial conditions.
    backend : str
        ``"heyoka"`` or ``"scipy"``.
    tol : float
        Integrator tolerance used.
    damping : float
        Viscous damping rate it ran with (0: conservative).
    dissipated : ndarray or None
        Energy the damping has taken out since ``t[0]`` (damped runs of
        :func:`pendulum.simulate`), so that ``energy() + dissipated`` is
        conserved; ``None`` otherwise.

    Notes
    -----
    **One clock.** ``t`` may be any increasing sequence (a theory evaluated
    at chosen times, a window of a record). What assumes even sampling
    checks it: :attr:`dt`, :meth:`check_clock`, :func:`pendulum.modulation`
    and :func:`pendulum.spectrum` refuse a record whose sample times stray
    from the even grid by more than :data:`CLOCK_RTOL` of the mean step, and
    say to :meth:`resample` it; nothing resamples silently.
    :attr:`evenly_sampled` tells which a record is.

    Raises
    ------
    ValueError
        On construction, if the arrays are not one-dimensional, of one
        length of at least two samples, finite (the message names the array
        and the first bad index), or if ``t`` is not increasing.
    """

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    vx: np.ndarray
    vy: np.ndarray
    X: np.ndarray | None
    vX: np.ndarray | None
    model: str
    kappa: float
    gamma: float
    x0: float
    y0: float
    vx0: float
    vy0: float
    backend: str
    tol: float
    damping: float = 0.0
    dissipated: np.ndarray | None = None

    def __post_init__(self):
        n = None
        for name in _ARRAYS:
            a = getattr(self, name)
            if a is None:
                if name in ("X", "vX", "dissipated"):
                    continue
                raise ValueError(f"Trajectory.{name} must be an array; got None")
            a = np.asarray(a)
            if a.ndim != 1:
                raise ValueError(f"Trajectory.{name} must be one-dimensional; got shape {a.shape}")
            if n is None:
                n = len(a)
                if n < 2:
                    raise ValueError(
                        f"a Trajectory needs at least 2 samples; got {n} (t has {n} entries)"
                    )
            elif len(a) != n:
                raise ValueError(
                    f"Trajectory.{name} has {len(a)} samples but t has {n}: all arrays "
                    "must have the same length"
                )
            check_finite_array(f"Trajectory.{name}", a)
        if not np.all(np.diff(self.t) > 0):
            k = int(np.flatnonzero(np.diff(self.t) <= 0)[0]) + 1
            raise ValueError(
                f"Trajectory.t must be strictly increasing; t[{k}] = {float(self.t[k]):g} "
                f"follows t[{k - 1}] = {float(self.t[k - 1]):g}"
            )

    @property
    def mean_dt(self) -> float:
        """Mean sampling interval ``(t[-1] - t[0]) / (n - 1)``, even sampling or not."""
        return float(self.t[-1] - self.t[0]) / (len(self.t) - 1)

    @property
    def clock_deviation(self) -> float:
        """Largest distance of a sample time from the even grid, in units of :attr:`mean_dt`."""
        t = np.asarray(self.t, dtype=float)
        grid = np.linspace(t[0], t[-1], len(t))
        return float(np.max(np.abs(t - grid))) / self.mean_dt

    @property
    def evenly_sampled(self) -> bool:
        """True when every sample time is within :data:`CLOCK_RTOL` steps of the even grid."""
        return self.clock_deviation <= CLOCK_RTOL

    def check_clock(self, *, what: str = "this analysis") -> None:
        """Raise unless the record is evenly sampled (:attr:`evenly_sampled`).

        Raises
        ------
        ValueError
            Naming ``what`` needs even sampling, how uneven ``t`` is, and
            pointing to :meth:`resample`.
        """
        dev = self.clock_deviation
        if not dev <= CLOCK_RTOL:
            steps = np.diff(np.asarray(self.t, dtype=float))
            raise ValueError(
                f"{what} needs evenly sampled times, but Trajectory.t is uneven: steps from "
                f"{steps.min():.4g} to {steps.max():.4g}, a sample {dev:.3g} mean steps off the "
                f"even grid (tolerance CLOCK_RTOL = {CLOCK_RTOL:g}). Resample it first, e.g. "
                f"traj.resample({self.mean_dt:.4g}), or compute it on an even grid "
                "(numpy.linspace)"
            )

    @property
    def dt(self) -> float:
        """Sampling interval, for an evenly sampled record.

        Raises
        ------
        ValueError
            If the record is not evenly sampled (see :meth:`check_clock`);
            :attr:`mean_dt` is the mean step of any record.
        """
        self.check_clock(what="Trajectory.dt")
        return float(self.t[1] - self.t[0])

    def resample(self, dt: float) -> Trajectory:
        """The record on the even grid ``t[0], t[0] + dt, ...`` (within the record).

        Every array is interpolated by a cubic spline through the samples
        (``scipy.interpolate.CubicSpline``): accurate where the record holds
        many samples per swing (its error falls like ``(ω dt_old)**4``), so
        resample records of at least about 10 samples per swing.

        Parameters
        ----------
        dt : float
            The new sampling interval, ``0 < dt <= t[-1] - t[0]``.
        """
        from scipy.interpolate import CubicSpline

        from ._checks import check_finite, plain

        dt = check_finite("dt", dt)
        span = float(self.t[-1] - self.t[0])
        if not 0 < dt <= span:
            raise ValueError(f"dt must satisfy 0 < dt <= t[-1] - t[0] = {span:g}; got {plain(dt)}")
        n = int(math.floor(span / dt * (1 + 1e-12))) + 1
        grid = float(self.t[0]) + dt * np.arange(n)
        kw = {f.name: getattr(self, f.name) for f in fields(self)}
        for k in _ARRAYS:
            if kw[k] is not None:
                kw[k] = grid if k == "t" else CubicSpline(self.t, kw[k])(grid)
        return Trajectory(**kw)

    @property
    def t_max(self) -> float:
        """Length of the record."""
        return float(self.t[-1])

    @property
    def params(self) -> dict[str, Any]:
        """The parameters and initial conditions it ran with."""
        return {
            "model": self.model,
            "kappa": self.kappa,
            "gamma": self.gamma,
            "x0": self.x0,
            "y0": self.y0,
            "vx0": self.vx0,
            "vy0": self.vy0,
            "t_max": self.t_max,
            "n": len(self.t),
            "backend": self.backend,
            "tol": self.tol,
            "damping": self.damping,
        }

    def state(self) -> list[np.ndarray]:
        """State arrays in the variable order of the model that was integrated.

        With ``kappa = 0`` the ``rod`` and ``exact`` models have a rigid
        support: ``X`` is identically zero and is not part of the state.
        """
        from .models import get_model

        if self.X is None or not get_model(self.model, kappa=self.kappa).has_rod:
            return [self.x, self.y, self.vx, self.vy]
        return [self.x, self.y, self.X, self.vx, self.vy, self.vX]

    def energy(self) -> np.ndarray:
        """The model's conserved energy at each sample."""
        from .models import get_model

        return get_model(self.model, kappa=self.kappa).energy(self.state(), self.kappa, self.gamma)

    def energy_drift(self) -> float:
        """Maximum relative deviation of the energy from its initial value.

        For a damped run the energy plus the :attr:`dissipated` work is the
        conserved quantity; its deviation is what is returned.
        """
        e = self.energy()
        if self.dissipated is not None:
            e = e + self.dissipated
        change = float(np.max(np.abs(e - e[0])))
        return change / abs(e[0]) if e[0] != 0 else change

    def angular_momentum(self) -> np.ndarray:
        """``x vy − y vx`` (about the rod's end)."""
        return self.x * self.vy - self.y * self.vx

    def window(self, t_start: float, t_stop: float) -> Trajectory:
        """The part of the record with ``t_start <= t <= t_stop``.

        Raises
        ------
        ValueError
            If the window holds fewer than two samples of the record.
        """
        from ._checks import check_finite

        t_start, t_stop = check_finite("t_start", t_start), check_finite("t_stop", t_stop)
        m = (self.t >= t_start) & (self.t <= t_stop)
        count = int(np.count_nonzero(m))
        if count < 2:
            raise ValueError(
                f"the window [{t_start:g}, {t_stop:g}] holds {count} sample(s) of the record "
                f"[{float(self.t[0]):g}, {self.t_max:g}] (dt = {self.mean_dt:g}); a Trajectory "
                "needs at least 2: choose t_start < t_stop inside the record"
            )
        kw = {f.name: getattr(self, f.name) for f in fields(self)}
        for k in _ARRAYS:
            if kw[k] is not None:
                kw[k] = kw[k][m]
        return Trajectory(**kw)

    def to_csv(self, path) -> None:
        """Write ``t, x, y, vx, vy[, X, vX]`` as CSV with a header line."""
        cols = {"t": self.t, "x": self.x, "y": self.y, "vx": self.vx, "vy": self.vy}
        if self.X is not None:
            cols.update(X=self.X, vX=self.vX)
        data = np.column_stack(list(cols.values()))
        np.savetxt(path, data, delimiter=",", header=",".join(cols), comments="")

    def __repr__(self) -> str:
        return (
            f"Trajectory(model={self.model!r}, kappa={self.kappa:g}, x0={self.x0:g}, "
            f"y0={self.y0:g}, t_max={self.t_max:g}, n={len(self.t)}, backend={self.backend!r})"
        )
