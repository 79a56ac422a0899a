"""bench/sumo_collisions.py counts the contacts the transfer study's score counts, and sorts every
one of them into a kind."""

from __future__ import annotations

import json
import re

import pytest

from tests.helpers import run_python
from traffic_dqn.studies.transfer import evaluate_fresh
from traffic_dqn.training.recipe import load_recipe

pytestmark = pytest.mark.slow


def test_the_contacts_are_the_studys_and_every_one_has_a_kind(tmp_path):
    run_python("-m", "traffic_dqn.cli", "train", "sumo_grid_fast", "--name", "run", "--seed", "2",
               "--runs-dir", str(tmp_path),
               *(arg for key in ("logger.progress=false", "env.warmup_s=5", "collector.envs=8",
                                 "collector.frames_per_batch=32", "total_ticks=2048",
                                 "buffer.learning_starts=500", "logger.eval_every=100000")
                 for arg in ("--set", key)))
    run = tmp_path / "run"
    dense = "env.vehicles=200"  # a barely trained car leaves the road; in dense traffic it
    # still touches some vehicles
    out = run_python("bench/sumo_collisions.py", str(run), "--episodes", "3", "--ticks", "1000",
                     "--set", dense, "--results", str(tmp_path / "collisions.json"))
    ticks, contacts = map(int, re.match(r"(\d+) ticks: (\d+) contacts", out).groups())
    scored = evaluate_fresh(run / "brain.pt", load_recipe(run / "config.toml", [dense]),
                            ticks=1000, episodes=3, seed=2)  # the sweep's [score]: run's seed
    assert (ticks, contacts) == (scored.ticks, scored.collisions)
    assert contacts > 0
    rows = [line.split() for line in out.splitlines()
            if re.match(r"(ego rear-ends|rear-ended|head-on|ego hits side|side hit|at start|"
                        r"unknown) +\d", line)]
    counts = [int(next(w for w in row if w.isdigit())) for row in rows]
    assert sum(counts) == contacts
    (result,) = json.loads((tmp_path / "collisions.json").read_text())["rows"]
    assert result["collisions"] == contacts
    assert sum(kind["contacts"] for kind in result["kinds"]) == contacts
