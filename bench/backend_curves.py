"""One brain's reward curves on sand, in SUMO and in highway-env, in one figure (the user's
workflow: train on a sand map, transfer the brain, compare the curves across backends).

Three runs, one after the other, through the ``traffic-dqn`` program (each in its own process:
libsumo runs one simulation per process):

1. ``train task1_fast`` on the sand map (seed 0);
2. ``transfer`` of its brain to SUMO's grid under ``sumo_grid_traffic``, fine-tuned there;
3. ``transfer`` of the same brain to highway-env's highway under ``highway_highway_traffic``,
   fine-tuned there;

then ``compare`` of the three runs: ``docs/results/backend_curves.png`` and its data,
``backend_curves.csv`` (each curve is the paper's score, the mean reward of the last
``logger.score_window`` ticks, against the run's own ticks; a fine-tuned curve starts where the
brain arrived).

    python bench/backend_curves.py                      # the figure in docs/results/
    python bench/backend_curves.py --sumo-ticks 2000 --highway-ticks 500 --out /tmp/curves
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
QUIET = ["--set", "logger.progress=false"]


def traffic_dqn(*args: str) -> None:
    program = [sys.executable, "-c", "import sys; from traffic_dqn.cli import entry; "
               "sys.argv[0] = 'traffic-dqn'; entry()"]
    subprocess.run([*program, *args], check=True)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sand-ticks", type=int, default=50_000)
    parser.add_argument("--sumo-ticks", type=int, default=30_000, help="fine-tuning in SUMO")
    parser.add_argument("--highway-ticks", type=int, default=5_000,
                        help="fine-tuning in highway-env")
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "results",
                        help="the figure and its data go here, as backend_curves.png / .csv")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        runs = Path(tmp)
        traffic_dqn("train", "task1_fast", "--seed", "0", "--set",
                    f"total_ticks={args.sand_ticks}", *QUIET, "--runs-dir", str(runs),
                    "--name", "sand_task1")
        brain = str(runs / "sand_task1")
        traffic_dqn("transfer", brain, "--to", "sumo:grid", "--recipe", "sumo_grid_traffic",
                    "--finetune", str(args.sumo_ticks), "--ticks", "1000", "--seed", "0",
                    *QUIET, "--runs-dir", str(runs), "--name", "sumo_grid")
        traffic_dqn("transfer", brain, "--to", "highway:highway", "--recipe",
                    "highway_highway_traffic", "--finetune", str(args.highway_ticks),
                    "--ticks", "450", "--seed", "0", *QUIET, "--runs-dir", str(runs),
                    "--name", "highway")
        figure = runs / "backend_curves.png"
        traffic_dqn("compare", brain, str(runs / "sumo_grid"), str(runs / "highway"), "-o",
                    str(figure))
        args.out.mkdir(parents=True, exist_ok=True)
        for made in (figure, figure.with_suffix(".csv")):
            shutil.copy(made, args.out / made.name)
            print(f"wrote {args.out / made.name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
