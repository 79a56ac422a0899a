"""The world packages' faces (each names its public doors in a table, imported on first use), the
app going through the sand world's face, and no import circle anywhere in the package."""

from __future__ import annotations

import ast
import importlib
import subprocess
import sys
import typing
from pathlib import Path

import pytest

from tests.helpers import PACKAGE, table
from traffic_dqn.driving import HeadingTo

WORLDS = ["traffic_dqn.sand_env", "traffic_dqn.sumo_env", "traffic_dqn.highway"]
#: what a world's face must not import by itself: compiled kernels, simulators, the learner
HEAVY = ("numba", "libsumo", "traci", "highway_env", "pettingzoo", "torch")


def module_names() -> dict[str, Path]:
    """Every module of the package by its dotted name (a package by its own)."""
    names = {}
    for path in PACKAGE.rglob("*.py"):
        parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
        names[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = path
    return names


def imports_of(path: Path, modules: dict[str, Path]) -> set[str]:
    """The package's modules that ``path`` imports, at the top or inside a function (not those
    under ``if TYPE_CHECKING:``, which never run)."""
    tree = ast.parse(path.read_text())
    typing_only = {id(inner) for node in ast.walk(tree)
                   if isinstance(node, ast.If) and getattr(node.test, "id", "") == "TYPE_CHECKING"
                   for inner in ast.walk(node)}
    found = set()
    for node in ast.walk(tree):
        if id(node) in typing_only:
            continue
        if isinstance(node, ast.ImportFrom) and node.module in modules:
            submodules = {f"{node.module}.{alias.name}" for alias in node.names} & set(modules)
            found |= submodules or {node.module}
        elif isinstance(node, ast.Import):
            found |= {alias.name for alias in node.names if alias.name in modules}
    return found


@pytest.mark.parametrize("package", WORLDS)
def test_a_world_package_names_its_doors_in_a_table_and_imports_them_on_first_use(package):
    code = (f"import sys, {package}; print(sorted(m for m in sys.modules if m in {HEAVY!r} "
            f"or m.startswith('{package}.')))")
    loaded = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            check=True).stdout.strip()
    assert loaded == "[]", f"import {package} imported {loaded}"
    face = importlib.import_module(package)
    documented = [name for cell, _ in table(face.__doc__, "name", "what it is")
                  for name in cell.split(", ")]
    assert sorted(documented) == sorted(face.__all__) == sorted(set(face.__all__))
    if package == "traffic_dqn.highway":
        pytest.importorskip("highway_env", reason="highway-env is the optional extra 'highway'")
    for name in face.__all__:
        assert getattr(face, name) is vars(face)[name]  # found once, then kept
    assert set(face.__all__) <= set(dir(face))
    with pytest.raises(AttributeError, match="has no attribute 'SandCar'"):
        face.SandCar  # noqa: B018 - the attribute lookup is the test


def test_the_app_uses_the_sand_world_through_its_face():
    modules = module_names()
    for path in (PACKAGE / "app").glob("*.py"):
        inner = {m for m in imports_of(path, modules) if m.startswith("traffic_dqn.sand_env.")}
        assert not inner, f"{path.name} reaches into {sorted(inner)}: import from the face"


def test_no_module_imports_one_that_imports_it_back():
    modules = module_names()
    graph = {name: imports_of(path, modules) - {name} for name, path in modules.items()}
    for start in graph:
        reached, todo = set(), list(graph[start])
        while todo:
            name = todo.pop()
            if name not in reached:
                reached.add(name)
                todo += graph[name]
        assert start not in reached, f"{start} imports itself back through {sorted(reached)}"


def test_heading_to_is_one_literal_on_every_backend_that_offers_it():
    from traffic_dqn.backends import BACKENDS
    from traffic_dqn.config import ConfigError

    offering = [b for b in BACKENDS.values() if b.heading_choice == "heading_to"]
    assert {b.name for b in offering} == {"sand", "sumo"}
    for backend in offering:
        assert typing.get_type_hints(backend.env_class.config_class)["heading_to"] == HeadingTo
        with pytest.raises(ConfigError, match=r"\[env\]\.heading_to = 'waypoint' is not one of "
                                              r"'goal', 'route'"):
            backend.check_env_keys({"heading_to": "waypoint"}, "[env]")
    assert HeadingTo.__args__ == ("goal", "route")
