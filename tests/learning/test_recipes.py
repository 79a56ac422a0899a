"""Layered recipes: a recipe names a ``base`` (a preset or another recipe) and writes only what it
changes; every shipped recipe resolves to the values it had as a flat file."""

from __future__ import annotations

import json
import tomllib
from pathlib import Path

import pytest

from tests.helpers import DATA
from traffic_dqn.cli import main
from traffic_dqn.config import ConfigError
from traffic_dqn.training.recipe import (
    MAX_BASE_DEPTH,
    RECIPE_DIR,
    load_recipe,
    resolve_layers,
    resolve_recipe_path,
)

RESOLVED = DATA / "recipes_resolved.json"


def test_every_shipped_recipe_resolves_to_its_recorded_values():
    recorded = json.loads(RESOLVED.read_text())
    names = sorted(p.stem for p in RECIPE_DIR.glob("*.toml"))
    assert names == sorted(recorded)
    for name in names:
        resolved = load_recipe(name).to_dict()
        # the JSON text, not only ==: an int that became a float (3 vs 3.0) is a change too
        as_recorded = json.dumps(recorded[name], sort_keys=True)
        assert json.dumps(resolved, sort_keys=True) == as_recorded, name


def _write(folder: Path, name: str, text: str) -> Path:
    path = folder / f"{name}.toml"
    path.write_text(text)
    return path


def test_a_layer_writes_only_what_it_changes_and_tables_merge_key_by_key(tmp_path):
    base = _write(tmp_path, "base", 'name = "base"\ntotal_ticks = 500\n'
                  '[env]\nbackend = "sand"\nmap = "task1"\n[env.eval]\nmax_ticks = 0\n'
                  'random_start = false\n[agent]\nhidden = [30, 30]\n[optim]\nlr = 0.002\n')
    top = _write(tmp_path, "top", 'name = "top"\nbase = "base.toml"\n'
                 '[env]\nmap = "task2"\n[env.eval]\nmax_ticks = 100\n[agent]\nhidden = [8]\n')
    recipe = load_recipe(top)
    assert recipe.name == "top" and recipe.total_ticks == 500
    assert recipe.env == {"backend": "sand", "map": "task2",
                          "eval": {"max_ticks": 100, "random_start": False}}
    assert recipe.agent.hidden == (8,)  # a list replaces the base's, it does not extend it
    assert recipe.optim.lr == 0.002
    assert load_recipe(base).env["map"] == "task1"
    data, sources = resolve_layers(top)
    assert "base" not in data
    assert sources[("env", "map")] == str(top) and sources[("optim", "lr")] == str(base)
    assert sources[("env", "eval", "random_start")] == str(base)


def test_a_recipe_on_a_preset_gets_the_preset_chain_and_overrides_apply_last():
    recipe = load_recipe("task3_default", ["loss.gamma=0.5"])
    assert recipe.preset == "default" and recipe.loss.target_update == "hard"
    assert recipe.loss.loss_function == "smooth_l1"  # written once, in presets/faithful.toml
    assert recipe.loss.gamma == 0.5
    _, sources = resolve_layers(resolve_recipe_path("complex_fast"))
    assert sources[("env", "map")] == "complex_fast.toml"
    assert sources[("loss", "gamma")] == "task3_fast.toml"
    assert sources[("buffer", "batch_size")] == "presets/fast.toml"
    assert sources[("agent", "softmax_beta")] == "presets/faithful.toml"


def test_the_name_is_never_inherited(tmp_path):
    _write(tmp_path, "base", 'name = "base"\ntotal_ticks = 5\n[env]\nbackend = "sand"\n'
           'map = "task1"\n')
    with pytest.raises(ConfigError, match="missing 'name'"):
        load_recipe(_write(tmp_path, "top", 'base = "base.toml"\n'))


def test_an_unknown_base_names_the_presets_and_recipes_with_a_close_match(tmp_path):
    typo = _write(tmp_path, "typo", 'name = "typo"\nbase = "fasst"\n')
    with pytest.raises(ConfigError) as err:
        load_recipe(typo)
    message = str(err.value)
    assert "base 'fasst' is not a preset" in message and "Did you mean 'fast'?" in message
    assert "Presets: default, faithful, fast;" in message and "task1_default" in message
    with pytest.raises(ConfigError, match="base = 3: give the name of a preset"):
        load_recipe(_write(tmp_path, "number", 'name = "n"\nbase = 3\n'))


def test_a_cycle_of_bases_names_the_chain(tmp_path):
    _write(tmp_path, "a", 'name = "a"\nbase = "b.toml"\n')
    _write(tmp_path, "b", 'name = "b"\nbase = "c.toml"\n')
    _write(tmp_path, "c", 'name = "c"\nbase = "a.toml"\n')
    chain = " -> ".join(str(tmp_path / f"{n}.toml") for n in "abca")
    with pytest.raises(ConfigError, match="cycle") as err:
        load_recipe(tmp_path / "a.toml")
    assert chain in str(err.value)
    with pytest.raises(ConfigError, match="cycle"):
        load_recipe(_write(tmp_path, "self", 'name = "s"\nbase = "self.toml"\n'))


def test_a_chain_deeper_than_the_limit_is_refused(tmp_path):
    for i in range(MAX_BASE_DEPTH):
        _write(tmp_path, f"layer{i}", f'name = "l{i}"\nbase = "layer{i + 1}.toml"\n')
    _write(tmp_path, f"layer{MAX_BASE_DEPTH}", 'name = "last"\ntotal_ticks = 5\n'
           '[env]\nbackend = "sand"\nmap = "task1"\n')
    assert load_recipe(tmp_path / "layer1.toml").total_ticks == 5  # MAX_BASE_DEPTH layers
    with pytest.raises(ConfigError, match=f"more than {MAX_BASE_DEPTH} layers") as err:
        load_recipe(tmp_path / "layer0.toml")
    assert "layer0.toml -> " in str(err.value) and f"layer{MAX_BASE_DEPTH}.toml" in str(err.value)


def test_unknown_keys_in_a_layer_are_still_rejected_with_the_valid_ones(tmp_path):
    top = _write(tmp_path, "top", 'name = "top"\nbase = "task1_default"\n[optim]\nlrr = 0.1\n')
    with pytest.raises(ConfigError, match=r"unknown key 'lrr'.*Did you mean 'lr'.*Valid keys: lr"):
        load_recipe(top)
    top = _write(tmp_path, "top", 'name = "top"\nbase = "middle.toml"\n')
    _write(tmp_path, "middle", 'name = "middle"\nbsae = "task1_default"\n')
    with pytest.raises(ConfigError, match=r"unknown key 'bsae' in middle.toml\. Did you mean "
                                          r"'base'\? Valid keys: base, name"):
        load_recipe(top)


@pytest.mark.parametrize("name", ["task1_faithful", "complex_fast", "sumo_grid_careful_fast"])
def test_show_prints_the_resolved_recipe_as_toml_with_each_value_source(name, capsys):
    assert main(["recipes", "--show", name]) == 0
    shown = capsys.readouterr().out
    assert tomllib.loads(shown) == load_recipe(name).to_dict()
    lines = {line.split("=")[0].strip(): line for line in shown.splitlines() if " = " in line}
    assert lines["name"].endswith(f"# {name}.toml")
    assert lines["loss_function"].endswith("# presets/faithful.toml")
    assert lines["tau"].endswith("# built-in default")
    assert all(" # " in line for line in lines.values())


def test_show_names_an_unknown_recipe(capsys):
    assert main(["recipes", "--show", "task9_fast"]) == 2
    assert "recipe 'task9_fast' not found" in capsys.readouterr().err
