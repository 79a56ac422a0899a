"""bench/traffic_reference.py: SUMO's own driver on our evaluation's trips gives the same counts
for the same seed, and writes them in the bench's JSON shape."""

from __future__ import annotations

import importlib.util
import json
import sys

import pytest

from tests.helpers import ROOT


def _bench():
    spec = importlib.util.spec_from_file_location("traffic_reference",
                                                  ROOT / "bench" / "traffic_reference.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # its dataclasses look their module up there
    spec.loader.exec_module(module)
    return module


def test_the_sumo_reference_counts_are_reproducible_for_a_seed(tmp_path, monkeypatch):
    monkeypatch.syspath_prepend(str(ROOT / "bench"))  # its result writer, bench/results.py
    bench = _bench()
    args = ["--sumo", "grid", "--highway", "--seeds", "4", "--episodes", "1", "--ticks", "400",
            "--vehicles", "40"]
    results = []
    for name in ("first.json", "again.json"):
        assert bench.main([*args, "--results", str(tmp_path / name)]) == 0
        results.append(json.loads((tmp_path / name).read_text()))
    first, again = results
    assert first["bench"] == "traffic_reference"
    assert first["command"] == "python bench/traffic_reference.py " + " ".join(args)
    (row,) = first["rows"]
    assert (row["backend"], row["scenario"], row["vehicles"]) == ("sumo", "grid", 40)
    (seed,) = row["per_seed"]
    assert seed["ticks"] == 400 and seed["lost"] == 0
    # SUMO drove the car: 400 ticks of 0.1 s at the speed it chose, at most the 50 km/h limit
    assert 0 < seed["metres"] <= 40 * 13.9 and seed["seconds_on_road"] == pytest.approx(40.0)
    assert again["rows"] == first["rows"]
