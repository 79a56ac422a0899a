"""A package's public names, each imported from its module the first time it is used.

A world package names its public doors in its ``__init__.py`` without importing what they need
(numba, libsumo, highway-env): ``from traffic_dqn.sand_env import SandEnv`` imports
``traffic_dqn.sand_env.env``, and ``import traffic_dqn.sand_env`` alone imports nothing more.
"""

from __future__ import annotations

import importlib
import sys
from collections.abc import Callable
from typing import Any


def lazy_names(package: str, modules: dict[str, tuple[str, ...]]
               ) -> tuple[Callable[[str], Any], Callable[[], list[str]], list[str]]:
    """``(__getattr__, __dir__, __all__)`` for ``package``, whose public names are those of
    ``modules`` (its submodule's name -> the names taken from it)."""
    home = {name: module for module, names in modules.items() for name in names}

    def __getattr__(name: str) -> Any:  # a module's __getattr__ (PEP 562)
        if name not in home:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(f"{package}.{home[name]}"), name)
        setattr(sys.modules[package], name, value)  # the next use finds it without a call
        return value

    def __dir__() -> list[str]:
        return sorted(set(vars(sys.modules[package])) | set(home))

    return __getattr__, __dir__, list(home)
