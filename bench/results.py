"""Where a benchmark's figures go: one JSON file per script under ``docs/results/``.

Every ``bench/NAME.py`` takes ``--results PATH`` (default ``docs/results/NAME.json``) and writes

    {"bench": NAME, "command": "python bench/NAME.py ARGS", "rows": [...], "notes": ...,
     "measured": {"date": ..., "cores": ..., "load_before": ..., "load_after": ...,
                  "torch_cpu": ...}, ...}

atomically (a reader never sees half a file). ``rows`` are plain dicts, one per table row;
``python bench/tables.py`` turns them into the tables of ``docs/``. The command recorded is the
one that made the file, without its ``--results``. ``torch_cpu`` is the instruction set torch's
CPU kernels run on (``AVX2``, ``AVX512``, ``DEFAULT``...): their results differ in the last bits,
so a training's ticks to pass are exact only between machines that agree on it.
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import shlex
import sys
from pathlib import Path

from traffic_dqn.io import atomic_write_text

ROOT = Path(__file__).resolve().parents[1]
RESULTS_DIR = ROOT / "docs" / "results"
_LOAD_AT_START = os.getloadavg()[0]


def add_results_argument(parser: argparse.ArgumentParser, name: str,
                         per_study: bool = False) -> None:
    """``--results PATH``, by default ``docs/results/NAME.json``; ``per_study``: a script that
    runs studies leaves the default to :func:`study_results` (``--results`` is then None)."""
    if per_study:
        parser.add_argument("--results", type=Path,
                            help=f"write the figures here as JSON (default docs/results/"
                                 f"{name}.json for the script's own studies, "
                                 f"{name}_STUDY.json for another)")
    else:
        parser.add_argument("--results", type=Path, default=RESULTS_DIR / f"{name}.json",
                            help=f"write the figures here as JSON (default docs/results/"
                                 f"{name}.json)")


def study_results(name: str, studies: list[str], own: tuple[str, ...]) -> Path:
    """Where a script that runs studies writes by default: ``docs/results/NAME.json`` when every
    study (a name or a ``.toml`` path) is one of its ``own``, else ``NAME_STUDY[_STUDY...].json``,
    so that no other study's rows overwrite the script's own table."""
    names = [Path(study).stem for study in studies]
    if set(names) <= set(own):
        return RESULTS_DIR / f"{name}.json"
    return RESULTS_DIR / f"{name}_{'_'.join(names)}.json"


def command_line(name: str, argv: list[str]) -> str:
    """``python bench/NAME.py ARGS`` with ``--results`` and its value left out."""
    kept, skip = [], False
    for arg in argv:
        if skip:
            skip = False
        elif arg == "--results":
            skip = True
        elif not arg.startswith("--results="):
            kept.append(arg)
    return shlex.join(["python", f"bench/{name}.py", *kept])


def torch_cpu_capability() -> str | None:
    """The instruction set torch picked for its CPU kernels here (``ATEN_CPU_CAPABILITY`` may
    lower it); None where torch is not installed."""
    try:
        import torch
    except ImportError:
        return None
    return torch.backends.cpu.get_cpu_capability()


def write_results(path: Path, name: str, rows: list[dict], notes: str = "",
                  argv: list[str] | None = None, **extra) -> Path:
    """Write ``rows`` (and ``extra`` keys) as NAME's result file at ``path``; return ``path``."""
    result = {
        "bench": name,
        "command": command_line(name, sys.argv[1:] if argv is None else argv),
        "rows": rows,
        "notes": notes,
        "measured": {"date": datetime.date.today().isoformat(), "cores": os.cpu_count(),
                     "load_before": round(_LOAD_AT_START, 1),
                     "load_after": round(os.getloadavg()[0], 1),
                     "torch_cpu": torch_cpu_capability()},
        **extra,
    }
    atomic_write_text(path, json.dumps(result, indent=1, default=str) + "\n")
    print(f"results: {path}", file=sys.stderr)
    return path


def markdown_rows(table: str) -> list[dict]:
    """The rows of the first markdown table in ``table`` as dicts, header cell -> cell text."""
    lines = [line.strip() for line in table.splitlines()]
    start = next(i for i, line in enumerate(lines) if line.startswith("|"))
    header = [cell.strip() for cell in lines[start].strip("|").split("|")]
    rows = []
    for line in lines[start + 2:]:
        if not line.startswith("|"):
            break
        cells = [cell.strip() for cell in line.strip("|").split("|")]
        rows.append(dict(zip(header, cells, strict=True)))
    return rows
