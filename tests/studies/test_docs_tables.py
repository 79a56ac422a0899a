"""The docs hold no figure by hand: every measurement table in README.md and docs/ is what
``bench/tables.py`` makes from the committed result files, and every result file has the shape
``bench/results.py`` writes. Nothing in the repository names a path outside it."""

from __future__ import annotations

import importlib.util
import json
import re
import subprocess
import sys

import pytest

from tests.helpers import ROOT


def _bench_tables():
    spec = importlib.util.spec_from_file_location("bench_tables", ROOT / "bench" / "tables.py")
    module = sys.modules["bench_tables"] = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)  # registered first: its dataclass looks itself up there
    return module


tables = _bench_tables()


@pytest.mark.parametrize("doc", tables.doc_files(), ids=lambda p: p.name)
def test_the_docs_tables_are_the_result_files(doc):
    text = doc.read_text()
    assert tables.rebuild(text) == text, f"{doc.name} is out of date: run python bench/tables.py"


def test_every_marked_table_is_known_and_measurements_has_them_all():
    marked = [m[1] for doc in tables.doc_files() for m in tables.MARKED.findall(doc.read_text())]
    assert set(marked) <= set(tables.TABLES)
    measurements = (ROOT / "docs" / "measurements.md").read_text()
    assert {m[1] for m in tables.MARKED.findall(measurements)} == set(tables.TABLES)


def test_a_table_without_its_result_file_prints_no_figure(tmp_path):
    made = tables.render("sand_speed", results_dir=tmp_path)
    assert "|" not in made and "python bench/sand_speed.py" in made
    assert not re.search(r"\d", made.replace("sand_speed", ""))


def test_a_caption_names_the_cpu_kernels_its_ticks_are_exact_on(tmp_path):
    measured = {"date": "2026-12-21", "cores": 2, "load_before": 1.0, "load_after": 2.0}
    row = {"contender": "x", "steps_per_s_wall": 1.0, "over_bare_wall": 1.0,
           "steps_per_s_cpu": 1.0}
    for torch_cpu, caption in ((None, "2 cores, load"), ("AVX2", "2 cores (torch's CPU kernels: "
                                                        "AVX2), load")):
        result = {"bench": "sand_speed", "command": "python bench/sand_speed.py", "rows": [row],
                  "notes": "", "measured": {**measured, "torch_cpu": torch_cpu}}
        (tmp_path / "sand_speed.json").write_text(json.dumps(result))
        assert caption in tables.render("sand_speed", results_dir=tmp_path)


@pytest.mark.parametrize("path", sorted((ROOT / "docs" / "results").glob("*.json")),
                         ids=lambda p: p.name)
def test_every_result_file_has_the_shape_the_benchmarks_write(path):
    result = json.loads(path.read_text())
    bench = result["bench"]  # the script's name: the file's, or its prefix (one file a study)
    assert path.stem == bench or path.stem.startswith(f"{bench}_")
    assert result["command"].startswith(f"python bench/{bench}.py")
    assert (ROOT / "bench" / f"{bench}.py").is_file()
    assert isinstance(result["rows"], list) and result["rows"]
    assert isinstance(result["notes"], str)


OUTSIDE = re.compile(r"\.\./shared|/work\/|shared\/seed|\bSPEC\.md\b|\bNOTES\.md\b")


def test_nothing_in_the_repository_names_a_path_outside_it():
    files = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True,
                           check=True).stdout.split()
    named = []
    for name in files:
        path = ROOT / name
        if not path.is_file() or path.suffix in (".png", ".npy"):
            continue
        try:
            text = path.read_text()
        except UnicodeDecodeError:
            continue
        named += [f"{name}: {m[0]}" for m in OUTSIDE.finditer(text)]
    assert not named
