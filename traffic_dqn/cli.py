"""``traffic-dqn``: train, evaluate and compare driving agents.

    traffic-dqn train RECIPE [--set section.key=value ...] [--name NAME] [--resume]
    traffic-dqn evaluate BRAIN [--env BACKEND:WORLD] [--episodes N] [--ticks T] [--cars K]
                        [--video F] [--gui]
    traffic-dqn compare RUN [RUN ...] [-o curves.png]
    traffic-dqn app [--map NAME|FILE] [--brain FILE] [--recipe NAME] [--save-dir DIR]
    traffic-dqn transfer BRAIN --to SCENARIO [--finetune TICKS] [--recipe R] [--seed N]
    traffic-dqn sand-map [BACKEND:]SCENARIO -o FILE.png [--recipe-out FILE.toml]
    traffic-dqn sweep STUDY [--jobs N] [--ray [ADDRESS]] [--resume] [--set key=value ...]
    traffic-dqn recipes [--show NAME]

Every user mistake (a typo in a recipe, a missing map, a corrupt brain) and every file that cannot
be written (a full or read-only disk, a path that is a file) ends with one line saying what is
wrong and how to fix it, and exit status 2. SIGINT (Ctrl-C) and SIGTERM: see
:mod:`traffic_dqn.training.stopping` (a run saves and exits 0; before it starts, one line and
exit status 130 or 143).
"""

from __future__ import annotations

import argparse
import signal
import sys
from pathlib import Path

from traffic_dqn.config import MAX_DRIVE_TICKS, MAX_SEED, MAX_TICKS, ConfigError, check_name
from traffic_dqn.errors import TrafficDqnError
from traffic_dqn.io import check_writable, os_error_message
from traffic_dqn.training.run_folder import is_in_use
from traffic_dqn.training.stopping import install_stop_signals, uninstall_stop_signals

RUNS_DIR = Path("runs")


class _Parser(argparse.ArgumentParser):
    """argparse, but a bad command line is one line on stderr (exit 2), as every user error."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _integer(text: str) -> int:
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None


def _at_least(low: int, high: int | None = None):
    def parse(text: str) -> int:
        value = _integer(text)
        if value < low:
            raise argparse.ArgumentTypeError(f"{value} is below {low}: give {low} or more")
        if high is not None and value > high:
            raise argparse.ArgumentTypeError(f"{value:,} is over {high:,}: give at most {high:,}")
        return value

    parse.__name__ = f"integer >= {low}"
    return parse


#: the most episodes one greedy drive (evaluate, transfer) runs; their ticks: MAX_DRIVE_TICKS
MAX_EPISODES = 10_000
#: the most cars ``evaluate --cars`` drives at once (a backend may allow fewer: SUMO 64)
MAX_EVAL_CARS = 1024
#: the most sweep runs at once (each a process)
MAX_JOBS = 256


def _run_name(text: str) -> str:
    try:
        return check_name(text, "name")
    except ConfigError as err:
        raise argparse.ArgumentTypeError(str(err)) from None


def _check_drive_size(episodes: int, ticks: int) -> None:
    """A greedy drive keeps a byte per tick of every episode: refuse one that cannot fit."""
    if episodes * ticks > MAX_DRIVE_TICKS:
        raise ConfigError(f"--episodes {episodes:,} x --ticks {ticks:,} is "
                          f"{episodes * ticks:,} ticks, over the {MAX_DRIVE_TICKS:,} one drive "
                          f"may take: give fewer episodes or ticks")


def _seed(text: str) -> int:
    value = _integer(text)
    if not 0 <= value <= MAX_SEED:
        raise argparse.ArgumentTypeError(f"{value} is not a seed: give 0 to {MAX_SEED}")
    return value


def _free_run_dir(runs_dir: Path, name: str) -> Path:
    """``runs/NAME``, or ``runs/NAME-2``, ``-3``... so a new run never overwrites an old one
    (nor joins one that is starting)."""
    candidate, n = runs_dir / name, 1
    while ((candidate / "brain.pt").exists() or (candidate / "config.toml").exists()
           or is_in_use(candidate)):
        n += 1
        candidate = runs_dir / f"{name}-{n}"
    return candidate


def cmd_train(args: argparse.Namespace) -> int:
    from traffic_dqn.training.pictures import write_drive_picture
    from traffic_dqn.training.recipe import load_recipe
    from traffic_dqn.training.trainer import recipe_of_run, train

    overrides = list(args.set or [])
    if args.seed is not None:
        overrides.append(f"seed={args.seed}")
    if args.resume:
        run_dir = Path(args.recipe)
        if not (run_dir / "brain.pt").is_file():
            run_dir = args.runs_dir / (args.name or Path(args.recipe).stem)
        recipe = recipe_of_run(run_dir)
        if overrides:
            from traffic_dqn.training.recipe import apply_overrides, recipe_from_dict

            recipe = recipe_from_dict(apply_overrides(recipe.to_dict(), overrides))
    else:
        recipe = load_recipe(args.recipe, overrides)
        run_dir = (args.runs_dir / args.name) if args.name else _free_run_dir(
            args.runs_dir, recipe.name)
    print(f"run folder: {run_dir}")
    brain = train(recipe, run_dir, resume=args.resume)
    picture = write_drive_picture(brain, run_dir / "drive.png")
    print(f"brain: {brain}\ncurve: {run_dir / 'reward_curve.png'}"
          + (f"\ndrive: {picture}" if picture else ""))
    return 0


def cmd_evaluate(args: argparse.Namespace) -> int:
    from traffic_dqn.training.evaluate import (
        GreedyDriver,
        batch_rollout,
        check_video_path,
        greedy_rollout,
        write_video,
    )
    from traffic_dqn.training.pictures import qnet_from_brain

    _check_drive_size(args.episodes, args.ticks)
    if args.video:
        check_video_path(args.video)  # before the rollout, not after it
    qnet, brain, spec = qnet_from_brain(args.brain, args.env)
    if args.gui:
        spec = spec.with_gui()
    record_every = args.frame_every if args.video else 0
    if args.cars > 1:  # K cars in the backend's batch world, one picture of them all
        if args.gui:
            raise ConfigError("--gui drives one car: drop --cars, or --gui")
        result = batch_rollout(qnet, spec, args.cars, ticks=args.ticks, episodes=args.episodes,
                               seed=args.seed, record_every=record_every)
    elif args.video or args.gui:  # frames to record, or a GUI to drive: the Gymnasium env
        result = greedy_rollout(qnet, spec, ticks=args.ticks, episodes=args.episodes,
                                seed=args.seed, record_every=record_every)
    else:
        result = GreedyDriver(spec, args.episodes).drive(qnet, args.ticks, seed=args.seed)
    cars = f"{args.cars} cars at once (random starts), " if args.cars > 1 else ""
    print(f"brain {args.brain} (trained {brain['tick']:,} ticks on {brain.get('env', '?')}) "
          f"on {spec.label}, greedy, {cars}{args.episodes} episode(s) of up to {args.ticks:,} "
          f"ticks{' each' if args.cars > 1 else ''}:")
    print("\n".join(result.report_lines()))
    if args.video:
        print(f"video: {write_video(result.frames, args.video)}")
    return 0


def cmd_compare(args: argparse.Namespace) -> int:
    from traffic_dqn.studies.compare import compare_runs

    figure, table = compare_runs([Path(r) for r in args.runs], Path(args.output))
    print(f"figure: {figure}\nnumbers: {table}")
    return 0


def cmd_app(args: argparse.Namespace) -> int:
    from traffic_dqn.app import launch

    save_dir = args.save_dir or args.runs_dir / "app-saved"
    if args.screenshot:
        check_writable(args.screenshot, "--screenshot")  # before the session, not after it
    return launch(args.recipe, args.map, args.brain, save_dir, _free_run_dir(args.runs_dir, "app"),
                  list(args.set or []), fast=args.fast, ticks=args.ticks,
                  screenshot=args.screenshot)


def cmd_transfer(args: argparse.Namespace) -> int:
    from traffic_dqn.backends import short_label
    from traffic_dqn.studies.recipes import transfer_recipe
    from traffic_dqn.studies.transfer import evaluate_run, finetune, zero_shot
    from traffic_dqn.training.brain import brain_file, load_brain

    _check_drive_size(args.episodes, args.ticks)
    path = brain_file(args.brain)
    brain = load_brain(path)
    recipe = transfer_recipe(brain, args.to, args.recipe, list(args.set or []), args.seed,
                             args.finetune or None)
    shot = zero_shot(path, recipe, ticks=args.ticks, episodes=args.episodes, seed=recipe.seed)
    heading = recipe.env.get("heading_to")
    print(f"brain {args.brain} (trained {brain['tick']:,} ticks on "
          f"{short_label(brain.get('env', '?'))}) on {shot.spec.label}"
          + (f" (heading_to={heading})" if heading else "")
          + f", zero-shot, greedy, {args.episodes} episode(s) of up to {args.ticks:,} ticks:")
    print("\n".join(shot.result.report_lines(with_collisions=True)))
    if not args.finetune:
        return 0
    run_dir = (args.runs_dir / args.name) if args.name else _free_run_dir(args.runs_dir,
                                                                          recipe.name)
    print(f"fine-tuning {args.finetune:,} ticks with recipe {recipe.name!r} in {run_dir}")
    new_brain = finetune(shot, recipe, run_dir)
    after = evaluate_run(new_brain, recipe, ticks=args.ticks, episodes=args.episodes,
                         seed=recipe.seed)
    print("after fine-tuning, greedy, the same episode(s):")
    print("\n".join(after.report_lines(with_collisions=True)))
    print(f"brain: {new_brain}\norigin: {run_dir / 'origin.toml'}\n"
          f"curve: {run_dir / 'reward_curve.png'}")
    return 0


def cmd_sand_map(args: argparse.Namespace) -> int:
    from traffic_dqn.backends import get_backend
    from traffic_dqn.io import atomic_write_text
    from traffic_dqn.studies.recipes import parse_target, sand_map_backends, sand_map_recipe
    from traffic_dqn.training.recipe import to_toml

    check_writable(args.output, "-o")  # both before the map is made: nothing half written
    if args.recipe_out:
        check_writable(args.recipe_out, "--recipe-out")
    name, world = parse_target(args.scenario)
    backend = get_backend(name)
    if backend.sand_map is None:
        raise ConfigError(f"{args.scenario}: the worlds of backend {name!r} have no sand map; "
                          f"give a world of {' or '.join(sand_map_backends())} (e.g. sumo:grid)")
    found = backend.sand_map(world, {})
    base = args.recipe or backend.transfer_recipe
    path = found.save(args.output).resolve()
    width, height = found.sand.shape
    print(f"sand map of {name}:{found.scenario}: {width} x {height} cells at {found.cell_size} m "
          f"a cell, {100 * found.road_share:.1f} % road -> {path}")
    print(f"train on it with this [env] table (goals A and B and the start as in {name}):\n")
    print(to_toml({"env": found.env_table(path)}).strip())
    if args.recipe_out:
        recipe = sand_map_recipe(found, path, base)
        out = Path(args.recipe_out)
        atomic_write_text(out, f"# {recipe.name}: {base}'s training on the sand map of "
                          f"{found.scenario} (traffic-dqn sand-map)\n" + to_toml(recipe.to_dict()))
        print(f"\nrecipe: {out} ({base}'s training on this map); train it with\n"
              f"  traffic-dqn train {out}")
    else:
        print(f"\nor write a whole recipe with --recipe-out FILE.toml ({base}'s training "
              f"on this map, the transfer study's sand arm)")
    return 0


def cmd_sweep(args: argparse.Namespace) -> int:
    from traffic_dqn.studies.statistics import format_table
    from traffic_dqn.studies.study import load_study
    from traffic_dqn.studies.sweep import run_line, sweep

    study = load_study(args.study, list(args.set or []))
    out = args.runs_dir / study.name
    where = f"Ray at {args.ray}" if args.ray else "a local Ray" if args.ray == "" else (
        f"{args.jobs} local worker processes")
    runs = f"{study.run_count:,} run{'s' if study.run_count != 1 else ''}"
    print(f"study {study.name}: {runs} in {out}, on {where}")

    done = sweep(study, out, jobs=args.jobs, use_ray=args.ray is not None,
                 ray_address=args.ray or None, resume=args.resume,
                 report=lambda row: print(run_line(row), flush=True))
    print("\n" + format_table(done["rows"], study))
    print(f"\nsummary: {done['summary']}\nfigures: "
          + ", ".join(str(f) for f in done["figures"]))
    if done["interrupted"]:
        print(f"interrupted: {done['missing']} run(s) not finished; run the rest with "
              f"traffic-dqn sweep {args.study} --resume", file=sys.stderr)
        return 130
    return 0


def cmd_recipes(args: argparse.Namespace) -> int:
    from traffic_dqn.training.recipe import RECIPE_DIR, show_recipe

    if args.show:
        print(show_recipe(args.show), end="")
        return 0
    for path in sorted(RECIPE_DIR.glob("*.toml")):
        print(path.stem)
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="traffic-dqn", description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("train", help="train a recipe (a file, or a name from train/)")
    p.add_argument("recipe", help="recipe file or name; with --resume, the run folder")
    p.add_argument("--set", action="append", metavar="KEY=VALUE",
                   help="override a recipe key, e.g. --set optim.lr=0.0005 (repeatable)")
    p.add_argument("--seed", type=_seed, help="shorthand for --set seed=N")
    p.add_argument("--name", type=_run_name,
                   help="run folder name under --runs-dir (default: the recipe's)")
    p.add_argument("--runs-dir", type=Path, default=RUNS_DIR)
    p.add_argument("--resume", action="store_true",
                   help="continue the run from its brain.pt with the same tick count")
    p.set_defaults(func=cmd_train)

    p = sub.add_parser("evaluate", help="drive a brain greedily, learning off")
    p.add_argument("brain", help="a brain.pt file or a run folder")
    p.add_argument("--env", help="BACKEND:WORLD, e.g. sand:task2 (default: where it trained)")
    p.add_argument("--episodes", type=_at_least(1, MAX_EPISODES), default=1)
    p.add_argument("--ticks", type=_at_least(1, MAX_DRIVE_TICKS), default=5000,
                   help="ticks per episode at most")
    p.add_argument("--seed", type=_seed, default=0)
    p.add_argument("--cars", type=_at_least(1, MAX_EVAL_CARS), default=1,
                   help="drive this many cars at once in the backend's batch world, from "
                   "random starts (SUMO: K egos in one simulation; --video shows them all)")
    p.add_argument("--video", help="write the drive as .gif (or .mp4 with imageio-ffmpeg)")
    p.add_argument("--frame-every", type=_at_least(1, MAX_DRIVE_TICKS), default=4,
                   help="record every Nth tick")
    p.add_argument("--gui", action="store_true",
                   help="drive in the backend's own GUI, in real time (SUMO: sumo-gui, the "
                   "car magenta and followed; needs a display)")
    p.set_defaults(func=cmd_evaluate)

    p = sub.add_parser("compare", help="overlay the score curves of several runs")
    p.add_argument("runs", nargs="+", help="run folders (several seeds of one recipe: a band)")
    p.add_argument("-o", "--output", default="curves.png")
    p.set_defaults(func=cmd_compare)

    p = sub.add_parser("app", help="the interactive window: paint sand, watch the car learn")
    p.add_argument("--map", help="built-in map name or a .png/.npy/.toml map file "
                   "(default: the recipe's)")
    p.add_argument("--brain", help="start from this brain.pt")
    p.add_argument("--recipe", default="task1_faithful",
                   help="a sand recipe (default: %(default)s)")
    p.add_argument("--set", action="append", metavar="KEY=VALUE", help="override a recipe key")
    p.add_argument("--save-dir", type=Path,
                   help="where Save writes and Load reads brain.pt + map.png "
                   "(default: RUNS_DIR/app-saved)")
    p.add_argument("--runs-dir", type=Path, default=RUNS_DIR,
                   help="each session's run goes to RUNS_DIR/app, app-2, ...")
    p.add_argument("--fast", action="store_true", help="start as fast as it goes, not 60 ticks/s")
    p.add_argument("--ticks", type=_at_least(1, MAX_TICKS),
                   help="stop after N ticks, trained as fast as it goes")
    p.add_argument("--screenshot", help="write the window as a PNG when the app stops")
    p.set_defaults(func=cmd_app)

    p = sub.add_parser("transfer", help="drive a brain in another backend (zero-shot), "
                       "then optionally train it on there")
    p.add_argument("brain", help="a brain.pt file or a run folder")
    p.add_argument("--to", required=True, metavar="SCENARIO",
                   help="BACKEND:WORLD (sumo:grid, highway:highway, sand:task2) or a bare SUMO "
                   "scenario: a name, a scenario .toml or a .net.xml")
    p.add_argument("--finetune", type=_at_least(0, MAX_TICKS), default=0, metavar="TICKS",
                   help="then train this many ticks there, in a new run folder (default: 0)")
    p.add_argument("--recipe", help="the recipe to drive and train with (default by backend: "
                   "sumo_grid_default, highway_default, task1_default)")
    p.add_argument("--set", action="append", metavar="KEY=VALUE",
                   help="override a recipe key, e.g. --set env.heading_to=route (repeatable)")
    p.add_argument("--seed", type=_seed, help="the training seed and the first episode's seed")
    p.add_argument("--episodes", type=_at_least(1, MAX_EPISODES), default=1)
    p.add_argument("--ticks", type=_at_least(1, MAX_DRIVE_TICKS), default=5000,
                   help="ticks per episode at most")
    p.add_argument("--name", type=_run_name, help="run folder name under --runs-dir (default: "
                   "the recipe's name with _from_<source>)")
    p.add_argument("--runs-dir", type=Path, default=RUNS_DIR)
    p.set_defaults(func=cmd_transfer)

    p = sub.add_parser("sand-map", help="a SUMO network or a highway-env scenario as a sand map "
                       "(road = drivable area)")
    p.add_argument("scenario", help="a SUMO scenario: a name (grid), sumo:NAME, a scenario "
                   ".toml or a .net.xml; or highway:NAME (highway-env's roundabout, ...)")
    p.add_argument("-o", "--output", required=True, help="the map file to write (.png or .npy)")
    p.add_argument("--recipe-out", metavar="FILE.toml",
                   help="also write a recipe that trains on the map")
    p.add_argument("--recipe", help="the recipe whose training --recipe-out uses (default: the "
                   "backend's transfer recipe, sumo_grid_default or highway_default)")
    p.set_defaults(func=cmd_sand_map)

    p = sub.add_parser("sweep", help="run a study: recipes x seeds x override grid, locally "
                       "or on Ray, with a summary table and figures")
    p.add_argument("study", help="a study .toml file, or a name from train/studies/")
    p.add_argument("--jobs", type=_at_least(1, MAX_JOBS), default=2,
                   help="runs at once (default: %(default)s)")
    p.add_argument("--ray", nargs="?", const="", metavar="ADDRESS",
                   help="run each run as a Ray task: on the cluster at ADDRESS, or (no "
                   "address) on a local Ray started for the sweep (needs the extra 'ray')")
    p.add_argument("--resume", action="store_true", help="run only the missing or failed runs")
    p.add_argument("--set", action="append", metavar="KEY=VALUE",
                   help="override a study key, e.g. --set seeds=[0,1] (repeatable)")
    p.add_argument("--runs-dir", type=Path, default=RUNS_DIR)
    p.set_defaults(func=cmd_sweep)

    p = sub.add_parser("recipes", help="list the recipes in train/")
    p.add_argument("--show", metavar="NAME",
                   help="print the recipe NAME (or a .toml path) resolved through its bases, "
                        "as TOML, each value's source file in a comment")
    p.set_defaults(func=cmd_recipes)
    return parser


def main(argv: list[str] | None = None, *, exiting: bool = False) -> int:
    """Run one command; its exit status. ``exiting``: the process ends when this returns (the
    ``traffic-dqn`` program), so a stop signal's handling need not hand the signal back."""
    stop = install_stop_signals()  # first: a Ctrl-C while torch imports is one line too
    try:
        args = build_parser().parse_args(argv)
        try:
            return args.func(args)
        except KeyboardInterrupt:
            return _interrupted(args.command, stop.raised or stop.requested or signal.SIGINT)
        except TrafficDqnError as err:
            print(f"traffic-dqn {args.command}: error: {err}", file=sys.stderr)
            return 2
        except OSError as err:
            print(f"traffic-dqn {args.command}: error: {os_error_message(err)}", file=sys.stderr)
            return 2
    finally:
        uninstall_stop_signals(exiting=exiting)


def _interrupted(command: str, signum: signal.Signals) -> int:
    print(f"traffic-dqn {command}: interrupted by {signum.name} before training started "
          "(nothing to save)" if command == "train" else
          f"traffic-dqn {command}: interrupted by {signum.name}", file=sys.stderr)
    return 128 + signum


def entry() -> None:
    """The ``traffic-dqn`` program."""
    sys.exit(main(exiting=True))


if __name__ == "__main__":
    entry()
