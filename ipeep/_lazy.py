"""Packages whose public names are imported on first use, so that ``ipeep --help`` does not load scipy,
matplotlib and every model before it prints a line."""

from __future__ import annotations

import sys
from collections.abc import Callable
from importlib import import_module
from typing import Any


def lazy_exports(package: str, modules: dict[str, tuple[str, ...]]) \
        -> tuple[Callable[[str], Any], Callable[[], list[str]], list[str]]:
    """``__getattr__``, ``__dir__`` and ``__all__`` for ``package``, exporting each submodule's names.

    Parameters
    ----------
    package : str
        The package's ``__name__``.
    modules : dict
        Submodule name (relative, or absolute from ``ipeep.``: a lower package's names offered here too) -> the
        public names it provides.
    """
    where = {name: module for module, names in modules.items() for name in names}

    def __getattr__(name: str) -> Any:
        if name not in where:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        module = where[name]
        value = getattr(import_module(module if module.startswith("ipeep.") else f"{package}.{module}"), name)
        setattr(sys.modules[package], name, value)  # later lookups are ordinary attribute reads
        return value

    def __dir__() -> list[str]:
        return sorted(set(where) | set(vars(sys.modules[package])))

    # A name its own submodule bears (economics.sensitivity) is bound now: importing the submodule later would
    # otherwise set the package attribute to the module and hide the function.
    for name, module in where.items():
        if name == module:
            __getattr__(name)
    return __getattr__, __dir__, sorted(where)
