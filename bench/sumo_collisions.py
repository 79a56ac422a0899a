"""Why do SUMO egos collide? Drive a brain greedily, as the transfer study scores it, and classify
every contact (issue 13: scratch collides 17.4 times per 1,000 ticks on the grid).

The brain drives ``[env.eval]`` of its run's recipe (one ego from the scenario's start, 60
vehicles unless ``--set``), ``--episodes`` episodes of ``--ticks`` ticks seeded ``seed + k``
(the run's seed by default): the study's ``[score]``, the same contacts. A contact
(``info["collisions"]`` counts it once) is classified by the vehicle the ego's footprint
overlaps (the nearest, if several), in the ego's frame (ahead / behind, heading difference),
and by whether SUMO had the ego on a lane (SUMO's drivers see it only there):

    ego rear-ends     the vehicle is ahead of the ego's centre, heading within 45 deg of it
    rear-ended        the vehicle is behind, heading within 45 deg: it drove into the ego
    head-on           headings differ by more than 135 deg
    ego hits side     headings cross (45-135 deg) and the vehicle is ahead of the ego's centre
    side hit          headings cross and the vehicle is beside / behind: it drove into the ego
    at start          the contact begins on the episode's first tick
    re-contact        with the same vehicle as a contact that ended under 30 ticks before

For each kind: how often the ego was off every lane, on a junction, what its sensors read the
tick before (their vehicle part: the share minus the off-road share of the same window), the
largest vehicle share the front sensor saw in the 5 ticks before, and the vehicle's speed.

    python bench/sumo_collisions.py /tmp/sc/sumo_grid_fast            # a run folder or brain.pt
    python bench/sumo_collisions.py RUN --episodes 10 --ticks 1000 --set env.vehicles=60
    python bench/sumo_collisions.py --study sumo_collisions --jobs 2   # the levers, then each
                                                                       # arm's contacts by kind

``--study`` runs the study (``train/studies/sumo_collisions.toml``: the transfer study's scratch
arm and variants of it) through ``traffic-dqn sweep``, prints its arms table, then drives every
run's brain as above and prints, per arm, the mean contacts, goals and off-road share over its
seeds and the kinds of all its contacts together.
"""

from __future__ import annotations

import argparse
import math
import sys
from collections import Counter, defaultdict
from pathlib import Path

import numpy as np
from results import add_results_argument, study_results, write_results

from traffic_dqn.backends import parse_env_table
from traffic_dqn.config import ConfigError
from traffic_dqn.training.brain import brain_file, load
from traffic_dqn.training.evaluate import GreedyPolicy
from traffic_dqn.training.recipe import load_recipe

RECONTACT_TICKS = 30
LOOKBACK = 5
KINDS = ("ego rear-ends", "rear-ended", "head-on", "ego hits side", "side hit", "at start")


def vehicle_shares(env, obs: np.ndarray) -> np.ndarray:
    """The part of each sensor's obstacle share that is vehicles (the share minus off-road)."""
    window = env.driving.sensor_window
    half = window // 2
    shares = []
    for i, (x, y) in enumerate(env.car.sensor_points):
        if obs[i] >= 1.0 and not (0 <= x - half and x + half <= env.world_width
                                  and 0 <= y - half and y + half <= env.world_height):
            shares.append(0.0)
            continue
        road = env.roadmap.off_road_count(int(x) - half, int(y) - half, window)
        shares.append(obs[i] - road / window**2)
    return np.array(shares)


def vehicle_half(env) -> tuple[float, float]:
    """Half the length and width of a background vehicle, in cells."""
    length, width = env.sim.background_size_m
    return length / 2 / env.config.cell_size, width / 2 / env.config.cell_size


def touched(env) -> list[tuple[str, tuple[float, float, float]]]:
    """The background vehicles the ego's footprint overlaps now: (id, footprint: centre x, y in
    cells, heading in radians), from SUMO's report around the ego (its context subscription)."""
    from traffic_dqn.sumo_env.geometry import footprints, rectangles_touch

    sumo, car = env.sim.sumo, env.car
    tc = sumo.constants
    vl, vw = vehicle_half(env)
    mine = (car.x, car.y, math.radians(car.heading), *env._car_half)
    nearby = {vid: values for vid, values in
              sumo.vehicle.getContextSubscriptionResults(env.ego).items() if vid != env.ego}
    rows = np.array([(*values[tc.VAR_POSITION], values[tc.VAR_ANGLE])
                     for values in nearby.values()], dtype=np.float64).reshape(-1, 3)
    # the sensing's own conversion: SUMO reports the front bumper and its angle
    centres = footprints(rows, *env.roadmap.origin, env.roadmap.cell_size, vl)
    return [(vid, tuple(footprint)) for vid, footprint in zip(nearby, centres.tolist(), strict=True)
            if rectangles_touch(mine, (*footprint, vl, vw))]


def classify(env, footprint: tuple[float, float, float]) -> str:
    car = env.car
    h = math.radians(car.heading)
    dx, dy = footprint[0] - car.x, footprint[1] - car.y
    forward = dx * math.cos(h) + dy * math.sin(h)
    turn = (math.degrees(footprint[2]) - car.heading + 180.0) % 360.0 - 180.0
    if abs(turn) < 45:
        return "ego rear-ends" if forward > 0 else "rear-ended"
    if abs(turn) > 135:
        return "head-on"
    # crossing: the one whose front is in the other's side drove into it
    return "ego hits side" if forward > vehicle_half(env)[1] + 1 else "side hit"


def drive(run: Path, episodes: int, ticks: int, seed: int | None,
          overrides: list[str]) -> tuple[list[dict], dict]:
    recipe = load_recipe(run / "config.toml" if run.is_dir() else run.parent / "config.toml",
                         overrides)
    seed = recipe.seed if seed is None else seed  # the study scores a run from its own seed
    spec = parse_env_table(recipe.env).for_evaluation()
    gym_env = spec.make_gym()
    env = gym_env.unwrapped
    sumo = env.sim.sumo
    qnet, _ = load(brain_file(run), gym_env.observation_space.shape[0],
                   int(gym_env.action_space.n), spec.label)
    policy = GreedyPolicy(qnet)
    contacts: list[dict] = []
    total = {"ticks": 0, "goals": 0, "collisions": 0, "off_road_ticks": 0}
    try:
        for episode in range(episodes):
            obs, info = gym_env.reset(seed=seed + episode)
            history: list[tuple[np.ndarray, np.ndarray, int]] = []  # obs, vehicle shares, action
            ended: dict[str, int] = {}  # vehicle -> tick its last contact ended
            touching: set[str] = set()
            last = 0
            for t in range(1, ticks + 1):
                action = int(policy(obs))
                history.append((obs, vehicle_shares(env, obs), action))
                obs, _, terminated, truncated, info = gym_env.step(action)
                total["ticks"] += 1
                total["goals"] += bool(info["goal_reached"])
                now = {vid: fp for vid, fp in touched(env)}
                for vid in touching - set(now):
                    ended[vid] = t
                if info["collisions"] > last:
                    vid, fp = min(now.items(), key=lambda kv: math.hypot(
                        kv[1][0] - env.car.x, kv[1][1] - env.car.y)) if now else ("?", None)
                    lane = sumo.vehicle.getLaneID(env.ego)
                    kind = "at start" if t == 1 else classify(env, fp) if fp else "unknown"
                    seen_before = [h[1] for h in history[-LOOKBACK:]]
                    contacts.append({
                        "kind": kind,
                        "recontact": vid in ended and t - ended[vid] < RECONTACT_TICKS,
                        "off_lane": lane == "",
                        "junction": lane.startswith(":"),
                        "ego_off_road": env.roadmap.off_road(env.car.x, env.car.y),
                        "shares_before": history[-1][1],
                        "front_max_before": max(s[0] for s in seen_before),
                        "any_max_before": max(s.max() for s in seen_before),
                        "vehicle_speed": sumo.vehicle.getSpeed(vid) if vid != "?" else math.nan,
                        "actions_before": [h[2] for h in history[-LOOKBACK:]],
                    })
                total["off_road_ticks"] += env.roadmap.off_road(env.car.x, env.car.y)
                touching = set(now)
                last = info["collisions"]
                if terminated or truncated:
                    break
            total["collisions"] += last
    finally:
        gym_env.close()
    return contacts, total


def report(contacts: list[dict], total: dict) -> dict:
    """Print the contacts by kind; return the totals and a row per kind for the result file."""
    per_1k = 1000 / max(total["ticks"], 1)
    summary = {**total, "collisions_per_1k": total["collisions"] * per_1k,
               "goals_per_1k": total["goals"] * per_1k, "kinds": []}
    print(f"{total['ticks']} ticks: {total['collisions']} contacts "
          f"({total['collisions'] * per_1k:.1f} / 1,000 ticks), {total['goals']} goals "
          f"({total['goals'] * per_1k:.2f} / 1,000), ego centre off-road "
          f"{100 * total['off_road_ticks'] / max(total['ticks'], 1):.1f} % of ticks")
    by_kind = defaultdict(list)
    for c in contacts:
        by_kind[c["kind"]].append(c)
    print(f"\n{'kind':<15} {'n':>4} {'share':>6} {'re-contact':>10} {'ego off lane':>12} "
          f"{'on junction':>11} {'front veh.':>10} {'any veh.':>8} {'front max5':>10} "
          f"{'any max5':>8} {'veh. m/s':>8}")
    for kind in (*KINDS, "unknown"):
        rows = by_kind.get(kind, [])
        if not rows:
            continue
        n = len(rows)

        def share(key, rows=rows):
            return f"{100 * sum(r[key] for r in rows) / len(rows):.0f} %"

        def med(values):
            return f"{np.nanmedian(values):.2f}"

        print(f"{kind:<15} {n:>4} {100 * n / len(contacts):>5.0f}% {share('recontact'):>10} "
              f"{share('off_lane'):>12} {share('junction'):>11} "
              f"{med([r['shares_before'][0] for r in rows]):>10} "
              f"{med([r['shares_before'].max() for r in rows]):>8} "
              f"{med([r['front_max_before'] for r in rows]):>10} "
              f"{med([r['any_max_before'] for r in rows]):>8} "
              f"{med([r['vehicle_speed'] for r in rows]):>8}")
        summary["kinds"].append({
            "kind": kind, "contacts": n, "share": n / len(contacts),
            **{key: sum(r[key] for r in rows) / n
               for key in ("recontact", "off_lane", "junction")}})
    blind = sum(r["any_max_before"] <= 0.0 for r in contacts)
    print(f"\nsensor columns: medians of the vehicle part of the obstacle share, the tick before "
          f"the contact (front, the largest of three) and the largest over the {LOOKBACK} ticks "
          f"before. Contacts no sensor saw coming (vehicle share 0 in all three for "
          f"{LOOKBACK} ticks): {blind} of {len(contacts)}")
    actions = Counter(a for r in contacts for a in r["actions_before"])
    print(f"actions in the {LOOKBACK} ticks before contacts (0 straight, 1 left, 2 right): "
          f"{dict(sorted(actions.items()))}")
    summary["unseen"] = blind
    return summary


def study_levers(name: str, overrides: list[str], jobs: int, out: Path | None,
                 resume: bool) -> list[dict]:
    """Run the study, print its table, then every arm's contacts by kind (its seeds pooled);
    return a row per arm."""
    from traffic_dqn.studies.statistics import format_table
    from traffic_dqn.studies.study import load_study
    from traffic_dqn.studies.sweep import run_line, sweep

    study = load_study(name, overrides)
    if study.score is None:
        raise ConfigError(f"study {study.name!r} has no [score] (episodes, ticks): add one, so "
                          "that every run's brain is driven as the contacts are counted")
    out = out or Path(__file__).resolve().parents[1] / "runs" / study.name
    done = sweep(study, out, jobs=jobs, resume=resume,
                 report=lambda row: print(run_line(row), flush=True))
    print("\n" + format_table(done["rows"], study, done["missing_runs"]))
    by_arm: dict[str, list[dict]] = defaultdict(list)
    arm_rows = []
    for row in done["rows"]:
        if row["status"] != "failed":
            by_arm[row["arm"]].append(row)
    for arm, rows in by_arm.items():
        contacts, totals = [], []
        for row in sorted(rows, key=lambda r: r["seed"]):
            found, total = drive(out / row["run"], study.score.episodes, study.score.ticks,
                                 row["seed"], [])
            contacts += found
            totals.append(total)
        pooled = {key: sum(t[key] for t in totals) for key in totals[0]}
        print(f"\n### arm {arm}: {len(rows)} seeds")
        arm_rows.append({"arm": arm, "seeds": len(rows), **report(contacts, pooled)})
    return arm_rows


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("brain", type=Path, nargs="?", help="a run folder or its brain.pt")
    parser.add_argument("--episodes", type=int, default=10)
    parser.add_argument("--ticks", type=int, default=1000)
    parser.add_argument("--seed", type=int, help="episode k is seeded seed + k (default: the "
                        "run's seed, as the study scores it)")
    parser.add_argument("--set", action="append", default=[], dest="overrides",
                        help="a recipe override, e.g. env.vehicles=60; with --study a study "
                        "override, e.g. seeds=[0,1]")
    parser.add_argument("--study", help="run this study, then classify every run's contacts")
    parser.add_argument("--jobs", type=int, default=2, help="--study: runs in parallel")
    parser.add_argument("--out", type=Path, help="--study: the runs' folder (runs/<name>)")
    parser.add_argument("--resume", action="store_true", help="--study: only missing runs")
    add_results_argument(parser, "sumo_collisions", per_study=True)
    args = parser.parse_args()
    if (args.brain is None) == (args.study is None):
        parser.error("give a brain (a run folder) or --study, not both")
    if args.results is None:
        args.results = study_results("sumo_collisions", [args.study] if args.study else [],
                                     ("sumo_collisions",))
    try:
        if args.study:
            rows = study_levers(args.study, args.overrides, args.jobs, args.out, args.resume)
            notes = f"study {args.study}: each arm's brains driven as its [score] drives them"
        else:
            rows = [report(*drive(args.brain, args.episodes, args.ticks, args.seed,
                                  args.overrides))]
            notes = f"{args.episodes} episodes of {args.ticks} ticks of one brain"
        write_results(args.results, "sumo_collisions", rows, notes=notes)
    except ConfigError as err:
        print(f"sumo_collisions: error: {err}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
