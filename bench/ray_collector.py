"""Car-ticks per second of ``collector.backend = "ray"`` (TorchRL's ``RayCollector``, workers as
Ray actors) beside the local ``MultiSyncCollector`` (workers as processes), in one run.

For each backend and worker count it builds the recipe's collector (one car per worker unless
``--envs``), collects ``--batches`` batches of ``--ticks`` ticks per car after two warm-up batches,
and pushes the policy's weights to the workers after every batch, as training does (learning
itself is left out: this times collection). One worker on the local backend steps its car in
this process (``Collector``), as ``train`` does.

    python bench/ray_collector.py                                  # SUMO grid, 1 2 4 workers
    python bench/ray_collector.py --recipe task1_default --ticks 64 --batches 50
"""

from __future__ import annotations

import argparse
import dataclasses
import time

import torch
from results import add_results_argument, write_results


def car_ticks_per_second(recipe, batches: int) -> float:
    from traffic_dqn.backends import parse_env_table
    from traffic_dqn.training.agent import make_actor, make_exploring_policy, make_qnet
    from traffic_dqn.training.envs import DrivingBatchEnv
    from traffic_dqn.training.trainer import make_collector

    spec = parse_env_table(recipe.env)
    cfg = recipe.collector
    here = cfg.backend == "local" and cfg.workers == 1
    env = DrivingBatchEnv(spec, cfg.envs if here else 1, recipe.seed)
    n_inputs = env.observation_spec["observation"].shape[-1]
    action_spec = env.action_spec_unbatched
    if not here:
        env.close()  # the workers build their own (libsumo: one simulation per process)
    qnet = make_qnet(n_inputs, int(action_spec.n), recipe.agent.hidden)
    policy, _ = make_exploring_policy(qnet, make_actor(qnet, action_spec), action_spec,
                                      recipe.agent)
    collector = make_collector(recipe, spec, policy, env if here else None)
    try:
        batches_of = iter(collector)
        for _ in range(2):  # warm-up: worker start, first resets
            next(batches_of)
        ticks, started = 0, time.perf_counter()
        for _ in range(batches):
            ticks += next(batches_of).numel()
            if not here:
                collector.update_policy_weights_()
        return ticks / (time.perf_counter() - started)
    finally:
        collector.shutdown()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--recipe", default="sumo_grid_default")
    parser.add_argument("--workers", type=int, nargs="+", default=[1, 2, 4])
    parser.add_argument("--envs", type=int, default=1, help="cars per worker")
    parser.add_argument("--ticks", type=int, default=16, help="ticks per car in a batch")
    parser.add_argument("--batches", type=int, default=20)
    parser.add_argument("--set", action="append", default=[], help="recipe override")
    add_results_argument(parser, "ray_collector")
    args = parser.parse_args()

    from traffic_dqn.training.distributed import import_ray, ray_init_config
    from traffic_dqn.training.recipe import load_recipe

    torch.set_num_threads(1)
    ray = import_ray()
    ray.init(**ray_init_config(num_cpus=max(args.workers)))  # one Ray for every measurement
    base = load_recipe(args.recipe, args.set)
    print(f"{args.recipe}: {args.envs} car(s) per worker, {args.ticks} ticks per car a batch, "
          f"{args.batches} batches, weights pushed every batch")
    print(f"{'workers':>7s} {'local car-ticks/s':>18s} {'ray car-ticks/s':>16s} {'ray/local':>9s}")
    rows = []
    try:
        for workers in args.workers:
            rates = {}
            for backend in ("local", "ray"):
                collector = dataclasses.replace(
                    base.collector, envs=args.envs, workers=workers, backend=backend,
                    frames_per_batch=args.envs * workers * args.ticks)
                rates[backend] = car_ticks_per_second(
                    dataclasses.replace(base, collector=collector), args.batches)
            print(f"{workers:>7d} {rates['local']:>18,.0f} {rates['ray']:>16,.0f} "
                  f"{rates['ray'] / rates['local']:>9.2f}", flush=True)
            rows.append({"recipe": args.recipe, "workers": workers, "cars_per_worker": args.envs,
                         "local_car_ticks_per_s": rates["local"],
                         "ray_car_ticks_per_s": rates["ray"],
                         "ray_over_local": rates["ray"] / rates["local"]})
    finally:
        ray.shutdown()
    write_results(args.results, "ray_collector", rows,
                  notes=f"{args.ticks} ticks per car a batch, {args.batches} batches, weights "
                  "pushed every batch; collection only, no learning; same run")


if __name__ == "__main__":
    main()
