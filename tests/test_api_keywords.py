"""Options are keyword-only: the API reads the same in every module (CONTRIBUTING's glossary).

A public function's own arguments (the problem: a trajectory, a κ, a release) come first
and have no default; every option, anything with a default, is keyword-only. So
``plots.sweep(table, quantity="zeta_x", ax=ax)`` is the only way to pass an option, and
a call cannot silently bind a number to the wrong option when a signature grows.
"""

import dataclasses
import importlib
import inspect
import pkgutil

import pytest

import pendulum

#: Modules that need an optional dependency to import (skipped where it is missing).
_OPTIONAL = {"av": "video", "ipywidgets": "widgets"}


def _modules():
    names = ["pendulum"]
    for info in pkgutil.walk_packages(pendulum.__path__, "pendulum."):
        if any(part.startswith("_") for part in info.name.split(".")[1:]):
            continue
        names.append(info.name)
    return sorted(names)


def _public_functions(module):
    for name, obj in vars(module).items():
        if name.startswith("_"):
            continue
        if inspect.isfunction(obj) and obj.__module__ == module.__name__:
            yield name, obj
        elif inspect.isclass(obj) and obj.__module__ == module.__name__:
            for meth_name, meth in vars(obj).items():
                if meth_name.startswith("_") and meth_name != "__init__":
                    continue
                if meth_name == "__init__" and dataclasses.is_dataclass(obj):
                    continue  # a record's fields are its data, not options
                func = meth.__func__ if isinstance(meth, classmethod | staticmethod) else meth
                if inspect.isfunction(func):
                    yield f"{name}.{meth_name}", func


def _positional_options(func):
    try:
        sig = inspect.signature(func)
    except (TypeError, ValueError):
        return []
    return [
        p.name
        for p in sig.parameters.values()
        if p.kind is p.POSITIONAL_OR_KEYWORD and p.default is not p.empty
    ]


@pytest.mark.parametrize("modname", _modules())
def test_options_are_keyword_only(modname):
    try:
        module = importlib.import_module(modname)
    except ModuleNotFoundError as exc:
        if exc.name in _OPTIONAL:
            pytest.skip(f"{modname} needs {exc.name}")
        raise
    offenders = {
        name: opts
        for name, func in _public_functions(module)
        if (opts := _positional_options(func))
    }
    assert not offenders, (
        f"{modname}: options that can be passed by position (put them after a '*'): {offenders}"
    )


def test_the_check_can_fail():
    def f(traj, ax=None):  # an option that binds by position
        return traj, ax

    def g(traj, *, ax=None):
        return traj, ax

    assert _positional_options(f) == ["ax"]
    assert _positional_options(g) == []
