"""The package's floors: no module imports from a floor above its own, and the learner
(``traffic_dqn/training/``) names no backend and imports no world.

Read from the source (every import, also those made inside functions), so the test fails the
moment an arrow points back up.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

import traffic_dqn
from traffic_dqn.backends import BACKENDS

PACKAGE = Path(traffic_dqn.__file__).parent

#: each room of the package and its floor: a module may import only from lower floors or its own
FLOORS = {
    "errors": 0, "io": 1, "lazy_names": 1, "config": 1, "grid": 2, "render": 2,
    "driving": 3, "batch_world": 3, "following": 3,
    "sand_env": 4, "sumo_env": 5, "highway": 5,  # a SUMO network's sand map is a sand map
    "backends": 6, "training": 7, "studies": 8, "app": 9, "cli": 10,
}
WORLDS = ("sand_env", "sumo_env", "highway")


def _room(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if parts[0] == "traffic_dqn" and len(parts) > 1 else None


def _source_files() -> list[Path]:
    return sorted(PACKAGE.rglob("*.py"))


def _room_of_file(path: Path) -> str:
    relative = path.relative_to(PACKAGE)
    return relative.parts[0] if len(relative.parts) > 1 else relative.stem


def _imported_rooms(path: Path) -> list[tuple[int, str]]:
    found = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            found.append((node.lineno, node.module))
        elif isinstance(node, ast.Import):
            found += [(node.lineno, alias.name) for alias in node.names]
    return [(line, room) for line, module in found if (room := _room(module)) is not None]


def test_every_room_has_a_floor():
    rooms = {_room_of_file(p) for p in _source_files()} - {"__init__"}
    assert rooms == set(FLOORS), "a new module or package: give it a floor in FLOORS"


@pytest.mark.parametrize("path", _source_files(), ids=lambda p: str(p.relative_to(PACKAGE)))
def test_no_import_points_up_a_floor(path):
    room = _room_of_file(path)
    if room == "__init__":  # the package's own face registers the envs by name only
        return
    upward = [f"line {line}: {other} (floor {FLOORS[other]})"
              for line, other in _imported_rooms(path)
              if other != room and FLOORS[other] >= FLOORS[room]]
    assert not upward, f"{room} (floor {FLOORS[room]}) imports from above or beside: {upward}"


def _string_literals(tree: ast.Module) -> list[ast.Constant]:
    docstrings = {
        id(node.body[0].value) for node in ast.walk(tree)
        if isinstance(node, ast.Module | ast.ClassDef | ast.FunctionDef | ast.AsyncFunctionDef)
        and node.body and isinstance(node.body[0], ast.Expr)
        and isinstance(node.body[0].value, ast.Constant)
    }
    return [node for node in ast.walk(tree)
            if isinstance(node, ast.Constant) and isinstance(node.value, str)
            and id(node) not in docstrings]


def test_the_learner_names_no_backend_and_imports_no_world():
    names = re.compile(r"\b(" + "|".join(BACKENDS) + r")\b")
    found = []
    for path in sorted((PACKAGE / "training").glob("*.py")):
        tree = ast.parse(path.read_text())
        found += [f"{path.name}:{node.lineno}: {node.value!r}"
                  for node in _string_literals(tree) if names.search(node.value)]
        found += [f"{path.name}:{line}: imports {room}"
                  for line, room in _imported_rooms(path) if room in (*WORLDS, "studies")]
    assert not found, "training/ must know no backend by name:\n" + "\n".join(found)
