"""pendulum — nonlinear coupling in an asymmetric pendulum.

The companion package of the course. Dimensionless throughout: time in
``1/omega_y``, lengths in the string length ``l``; :class:`Params` converts
to SI units.

>>> import pendulum
>>> traj = pendulum.simulate(kappa=0.01, x0=0.04, y0=0.08, t_max=8000)
>>> mod = pendulum.modulation(traj)        # numerics
>>> theory = pendulum.slowflow.predict(0.01, 0.04, 0.08)
>>> print(mod.table(theory))               # field by field
"""

from .batch import simulate_many
from .models import get_model, model_names
from .params import Params
from .records import Modulation, Trajectory
from .simulation import IntegrationError, available_backends, simulate
from .spectral import ModulationWarning, Peaks, Spectrum, modulation, modulation_of, peaks, spectrum

__all__ = [
    "Params",
    "Trajectory",
    "Modulation",
    "Peaks",
    "Spectrum",
    "IntegrationError",
    "ModulationWarning",
    "NoPhysicalRoot",
    "simulate",
    "simulate_many",
    "available_backends",
    "spectrum",
    "peaks",
    "modulation",
    "modulation_of",
    "get_model",
    "model_names",
]

__version__ = "0.1.0"

#: Submodules loaded on first use (``pendulum.multiscale.predict(...)``), so
#: that ``import pendulum`` stays fast (SymPy and matplotlib load lazily).
#: Every submodule is reachable under its own name: ``pendulum.simulation``
#: and ``pendulum.spectral`` are the modules, ``pendulum.simulate`` and
#: ``pendulum.spectrum`` the functions.
_LAZY = (
    "data",
    "labels",
    "paper",
    "progress",
    "lagrangian",
    "theory",
    "multiscale",
    "slowflow",
    "surfaces",
    "errata",
    "studies",
    "interactive",
    "exercises",
    "lab",
    "plots",
    "tables",
    "typeset",
    "cli",
    "models",
    "params",
    "records",
    "simulation",
    "spectral",
)

#: Names re-exported from a submodule that loads lazily (name -> modules tried in order).
_LAZY_NAMES = {"NoPhysicalRoot": ("theory", "multiscale")}


def __getattr__(name):
    import importlib

    if name in _LAZY:
        try:
            return importlib.import_module(f"{__name__}.{name}")
        except ModuleNotFoundError as exc:
            if exc.name != f"{__name__}.{name}":
                raise
    elif name in _LAZY_NAMES:
        for mod in _LAZY_NAMES[name]:
            try:
                value = getattr(importlib.import_module(f"{__name__}.{mod}"), name)
            except (ModuleNotFoundError, AttributeError):
                continue
            globals()[name] = value
            return value
    raise AttributeError(f"module 'pendulum' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_LAZY) | set(_LAZY_NAMES))
