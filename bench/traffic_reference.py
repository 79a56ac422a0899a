"""The reference drivers of issue 22: SUMO's own driver and highway-env's own ego, on the trips,
seeds and traffic our evaluations drive, counted as our evaluations count.

SUMO (the grid, the roundabout and the intersection, 60 background vehicles unless ``--vehicles``)
    Episode k of seed s is ``Sumo-v0``'s ``reset(seed=s + k)`` (the transfer study's score:
    the same warm traffic, the same jitter, the car at the scenario's start, goal A). Then SUMO
    drives the car: the ego vehicle (our car's size, SUMO's default car-following and
    lane-change models, Krauss and LC2013) is routed by SUMO to the edge near A from which the
    env's own route planner (``RouteGuide.best_route``) reaches it cheapest, and at each goal
    (within ``flip_distance``, as our car) on to the other one: A -> B -> A ...
highway-env (highway, roundabout, intersection)
    Episode k of seed s is ``Highway-v0``'s ``reset(seed=s + k)``; highway-env's own ego of that
    episode, as an ``IDMVehicle`` (IDM car-following, MOBIL lane changes, its planned route),
    drives in the car's place for the scenario's ``max_ticks``. Its roads do not lead back from
    A, so it drives one way: its goals are the trips to A (on the highway A lies beyond the
    episode) and its distance along the road per 1,000 ticks stands in for goals.

Counted per 1,000 ticks: goals and collisions (a contact, however many ticks it lasts, counts
once, whoever caused it: in SUMO the env's own footprint test against every vehicle near the
car, in highway-env highway-env's collision test); the mean speed while on the road (SUMO: while
the vehicle is in the network) and the distance driven. Each figure is a mean over seeds with a
95 % percentile bootstrap interval (as the transfer study's tables). The result is written to
``docs/results/traffic_reference.json``.

    python bench/traffic_reference.py                      # seeds 0-4, 10 episodes of 1,000 ticks
    python bench/traffic_reference.py --sumo grid --highway --seeds 0 --episodes 1 --ticks 300
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import asdict, dataclass

import numpy as np

SUMO_SCENARIOS = ("grid", "roundabout", "intersection")
HIGHWAY_SCENARIOS = ("highway", "roundabout", "intersection")
REFERENCE = "reference"  # SUMO's driver's vehicle id


@dataclass
class Drive:
    """What one reference driver did in one episode (or summed over a seed's episodes)."""

    ticks: int = 0
    goals: int = 0
    collisions: int = 0  # distinct contacts
    metres: float = 0.0
    seconds_on_road: float = 0.0
    lost: int = 0  # episodes in which the simulation took the vehicle away before the end

    def add(self, other: Drive) -> None:
        for key, value in asdict(other).items():
            setattr(self, key, getattr(self, key) + value)

    def rates(self) -> dict[str, float]:
        per = 1000.0 / max(self.ticks, 1)
        return {"goals_per_1000": self.goals * per, "collisions_per_1000": self.collisions * per,
                "metres_per_1000": self.metres * per,
                "mean_speed_mps": self.metres / max(self.seconds_on_road, 1e-12)}


# --- SUMO's own driver ---------------------------------------------------------------------------
def _road_edge(sumo, vehicle: str) -> str:
    """The normal edge ``vehicle`` is on, or on a junction the one it enters next."""
    lane = sumo.vehicle.getLaneID(vehicle)
    if lane.startswith(":"):
        route = sumo.vehicle.getRoute(vehicle)
        return route[min(sumo.vehicle.getRouteIndex(vehicle) + 1, len(route) - 1)]
    return lane.rsplit("_", 1)[0]


def _head_for(env, sumo, vehicle: str, goal: tuple[float, float]) -> None:
    """Route ``vehicle`` (SUMO's own routing) to the edge near ``goal`` that the env's planner
    reaches cheapest from where it is."""
    best = env.guide.best_route(_road_edge(sumo, vehicle), goal)
    if best is not None:
        sumo.vehicle.changeTarget(vehicle, best[1][-1])


def sumo_episode(env, seed: int, ticks: int) -> Drive:
    """Episode ``seed`` of ``env`` (a ``SumoEnv``) driven by SUMO's own driver.

    The reset puts our car at the start (SUMO steps once with it there); it then makes way for
    SUMO's driver, a fresh vehicle of the car's type on the same lane at the same place (SUMO
    inserts it when that place is free: until then it is not on the road), routed to goal A.
    A fresh vehicle, because one placed by ``moveToXY`` keeps the route of its placement."""
    from traffic_dqn.sumo_env.geometry import touches
    from traffic_dqn.sumo_env.simulation import EGO

    env.reset(seed=seed)  # the evaluation's traffic, the car at its start
    sim, sumo = env.sim, env.sim.sumo
    lane, position = sumo.vehicle.getLaneID(EGO), sumo.vehicle.getLanePosition(EGO)
    goal = env.goal_a
    best = env.guide.best_route(lane.rsplit("_", 1)[0], goal)
    sumo.vehicle.unsubscribeContext(EGO, sumo.constants.CMD_GET_VEHICLE_VARIABLE,
                                    sim._context_range)
    sumo.vehicle.remove(EGO)
    sim._present.discard(EGO)
    sumo.route.add(REFERENCE, best[1] if best else [lane.rsplit("_", 1)[0]])
    sumo.vehicle.add(REFERENCE, REFERENCE, typeID=EGO, depart="now",
                     departLane=lane.rsplit("_", 1)[1], departPos=repr(position),
                     departSpeed="max")
    half_length = env._car_half[0]
    no_egos = np.empty((0, 3))
    drive, touching, entered = Drive(), False, False
    vehicle = sumo.vehicle
    for _ in range(ticks):
        sim.step(drive.ticks + 1)
        drive.ticks += 1
        present = vehicle.getIDList()
        if REFERENCE not in present:
            if entered:  # arrived or teleported away: the trip ends
                drive.lost = 1
                break
            continue  # not inserted yet: its place is taken
        entered = True
        drive.metres += vehicle.getSpeed(REFERENCE) * sim.step_length
        drive.seconds_on_road += sim.step_length
        front_x, front_y = vehicle.getPosition(REFERENCE)
        heading = math.radians(90.0 - vehicle.getAngle(REFERENCE))
        x, y = env.roadmap.to_cells(front_x, front_y)
        x, y = x - half_length * math.cos(heading), y - half_length * math.sin(heading)
        rows = np.array([(*vehicle.getPosition(v), vehicle.getAngle(v))
                         for v in present if v != REFERENCE]).reshape(-1, 3)
        touch = bool(touches(x, y, heading, env._footprints(rows), env._vehicle_half,
                             no_egos, env._car_half))
        drive.collisions += touch and not touching
        touching = touch
        if math.hypot(goal[0] - x, goal[1] - y) < env.driving.flip_distance:
            drive.goals += 1
            goal = env.goal_b if goal == env.goal_a else env.goal_a
            _head_for(env, sumo, REFERENCE, goal)
    return drive


def drives_per_seed(env, episode, seeds: list[int], episodes: int, ticks) -> list[Drive]:
    """One :class:`Drive` per seed: ``episode(env, seed + k, ticks)`` summed over ``episodes``
    episodes; ``env`` is closed afterwards."""
    try:
        found = []
        for seed in seeds:
            total = Drive()
            for k in range(episodes):
                total.add(episode(env, seed + k, ticks))
            found.append(total)
        return found
    finally:
        env.close()


def sumo_reference(scenario: str, seeds: list[int], episodes: int, ticks: int,
                   vehicles: int) -> list[Drive]:
    """One :class:`Drive` per seed, its ``episodes`` episodes summed."""
    from traffic_dqn.sumo_env.env import SumoEnv

    return drives_per_seed(SumoEnv(scenario, vehicles=vehicles, heading_to="goal"), sumo_episode,
                           seeds, episodes, ticks)


# --- highway-env's own ego -----------------------------------------------------------------------
def highway_episode(env, seed: int, ticks: int | None) -> Drive:
    """Episode ``seed`` of ``env`` (a ``HighwayEnv``) driven by highway-env's own ego under its
    IDM / MOBIL controller, for ``ticks`` ticks (None: the scenario's ``max_ticks``)."""
    from highway_env.vehicle.behavior import IDMVehicle

    env.reset(seed=seed)  # the evaluation's traffic; the car took highway-env's ego's place
    driver = IDMVehicle.create_from(env.highway_ego)
    vehicles = env.road.vehicles
    vehicles[vehicles.index(env.ego)] = driver
    env.highway.controlled_vehicles = [driver]
    goal = np.array(env.to_metres(*env.goal_a))
    flip_m = env.driving.flip_distance * env.metres_per_cell
    drive, touching = Drive(), False
    for tick in range(1, (ticks or env.driving.max_ticks) + 1):
        touch = env.step_traffic(driver, tick)
        drive.ticks += 1
        drive.metres += driver.speed * env.seconds_per_tick
        drive.seconds_on_road += env.seconds_per_tick
        drive.collisions += touch and not touching
        touching = touch
        if goal is not None and np.hypot(*(driver.position - goal)) < flip_m:
            drive.goals += 1
            goal = None  # its roads lead on, not back: one trip
    return drive


def highway_reference(scenario: str, seeds: list[int], episodes: int,
                      ticks: int | None) -> list[Drive]:
    from traffic_dqn.highway.env import HighwayEnv

    return drives_per_seed(HighwayEnv(scenario), highway_episode, seeds, episodes, ticks)


# --- the table ---------------------------------------------------------------------------------
def summary_row(backend: str, scenario: str, seeds: list[int], drives: list[Drive],
                **setting) -> dict:
    from traffic_dqn.studies.statistics import bootstrap_mean

    rates = [drive.rates() for drive in drives]
    row = {"backend": backend, "scenario": scenario, **setting, "seeds": seeds}
    for key in rates[0]:
        mean, low, high = bootstrap_mean([r[key] for r in rates])
        row[key] = {"mean": round(mean, 4), "low": round(low, 4), "high": round(high, 4)}
    row["per_seed"] = [{"seed": s, **asdict(d)} for s, d in zip(seeds, drives, strict=True)]
    return row


def print_row(row: dict) -> None:
    def figure(key, digits):
        f = row[key]
        return f"{f['mean']:.{digits}f} [{f['low']:.{digits}f}, {f['high']:.{digits}f}]"

    ticks = sum(seed["ticks"] for seed in row["per_seed"])
    lost = sum(seed["lost"] for seed in row["per_seed"])
    print(f"| {row['backend']}:{row['scenario']} | {figure('goals_per_1000', 2)} | "
          f"{figure('collisions_per_1000', 2)} | {figure('mean_speed_mps', 2)} | "
          f"{figure('metres_per_1000', 0)} | {ticks:,} | {lost} |", flush=True)


NOTES = ("Means over seeds with 95 % bootstrap intervals; every contact counted once, those the "
         "traffic causes included. highway-env's roads do not lead back from A: its goals are "
         "one-way trips to A, and metres per 1,000 ticks stand in for goals on the highway.")


def main(argv: list[str] | None = None) -> int:
    from results import add_results_argument, write_results

    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sumo", nargs="*", default=list(SUMO_SCENARIOS),
                        choices=SUMO_SCENARIOS, help="SUMO scenarios (none: skip SUMO)")
    parser.add_argument("--highway", nargs="*", default=list(HIGHWAY_SCENARIOS),
                        choices=HIGHWAY_SCENARIOS, help="highway-env scenarios (none: skip)")
    parser.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2, 3, 4])
    parser.add_argument("--episodes", type=int, default=10, help="episodes a seed")
    parser.add_argument("--ticks", type=int, default=1000,
                        help="ticks an episode in SUMO (highway-env: its max_ticks)")
    parser.add_argument("--highway-ticks", type=int, default=None,
                        help="ticks an episode in highway-env (default: the scenario's max_ticks)")
    parser.add_argument("--vehicles", type=int, default=60, help="SUMO background vehicles")
    add_results_argument(parser, "traffic_reference")
    args = parser.parse_args(argv)
    if args.episodes < 1 or args.ticks < 1 or (args.highway_ticks or 1) < 1:
        parser.error("--episodes, --ticks and --highway-ticks must be >= 1")

    print("| reference | goals / 1,000 ticks | collisions / 1,000 ticks | mean speed m/s | "
          "metres / 1,000 ticks | ticks | trips cut short |")
    print("|---|---|---|---|---|---|---|")
    rows = []
    for scenario in args.sumo:
        drives = sumo_reference(scenario, args.seeds, args.episodes, args.ticks, args.vehicles)
        rows.append(summary_row("sumo", scenario, args.seeds, drives, vehicles=args.vehicles,
                                episodes=args.episodes, ticks=args.ticks,
                                driver="SUMO's default models (Krauss, LC2013)"))
        print_row(rows[-1])
    for scenario in args.highway:
        drives = highway_reference(scenario, args.seeds, args.episodes, args.highway_ticks)
        rows.append(summary_row("highway", scenario, args.seeds, drives,
                                episodes=args.episodes, ticks=args.highway_ticks,
                                driver="highway-env's IDMVehicle (IDM, MOBIL), one way to A"))
        print_row(rows[-1])
    write_results(args.results, "traffic_reference", rows, argv=argv, notes=NOTES)
    return 0


if __name__ == "__main__":
    sys.exit(main())
