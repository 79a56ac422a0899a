"""Layered recipes: a recipe names a ``base`` (a preset or another recipe) and writes only what it
changes; every shipped recipe resolves to the values it had as a flat file."""

from __future__ import annotations

import json
from pathlib import Path

from traffic_dqn.training.recipe import RECIPE_DIR, load_recipe

RESOLVED = Path(__file__).parent / "data" / "recipes_resolved.json"


def test_every_shipped_recipe_resolves_to_its_recorded_values():
    recorded = json.loads(RESOLVED.read_text())
    names = sorted(p.stem for p in RECIPE_DIR.glob("*.toml"))
    assert names == sorted(recorded)
    for name in names:
        resolved = load_recipe(name).to_dict()
        # the JSON text, not only ==: an int that became a float (3 vs 3.0) is a change too
        as_recorded = json.dumps(recorded[name], sort_keys=True)
        assert json.dumps(resolved, sort_keys=True) == as_recorded, name
