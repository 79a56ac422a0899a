"""Transfer: a brain trained in one backend, driven in another, then optionally trained on there.

    traffic-dqn transfer runs/sand_grid/brain.pt --to sumo:grid --finetune 5000

1. **Zero-shot**: the brain drives the target (greedy, learning off) and the counts of
   ``evaluate`` are printed, collisions included.
2. **Fine-tune** (optional): a new run under ``runs/`` trains the brain on in the target with the
   shared :func:`~traffic_dqn.training.trainer.train` (``init_brain``: the network is the brain's,
   the optimizer, memory and counters start afresh). The new brain records ``origin`` (the source
   brain's path, the env it trained in, its tick count), and ``origin.toml`` in the run folder
   says the same, with the zero-shot counts.

The target's recipe (``--recipe``; by default ``sumo_grid_default``, ``highway_default`` or
``task1_default`` by backend) gives the env's keys and the training; its world is replaced by the
target's and its hidden layers by the brain's. A brain whose input or output size differs from
the target's is refused (:class:`~traffic_dqn.training.brain.BrainError`).

Heading input: the sand env's heading error points, by default, straight at the goal; the SUMO
env's at a waypoint on the road route (``heading_to="route"``); both take ``heading_to`` =
``"goal"`` or ``"route"``. A brain is driven in a backend with that choice with the value it
learnt with (:func:`learnt_heading`: its recipe's, else its backend's default; ``"goal"`` from a
backend without the choice, highway), unless the target recipe or ``--set env.heading_to=...``
says otherwise: the input then means what it meant when it learnt.
"""

from __future__ import annotations

import dataclasses
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from traffic_dqn.backends import BACKENDS, EnvSpec, get_backend, parse_env_table
from traffic_dqn.config import ConfigError
from traffic_dqn.driving import DrivingConfig
from traffic_dqn.io import atomic_write_text
from traffic_dqn.training.brain import brain_file, load
from traffic_dqn.training.evaluate import EvalResult, GreedyDriver
from traffic_dqn.training.recipe import Recipe, load_recipe, recipe_from_dict, to_toml

if TYPE_CHECKING:
    from traffic_dqn.sumo_env.sand_map import ScenarioSandMap

def parse_target(text: str) -> tuple[str, str]:
    """``BACKEND:WORLD`` (``sumo:grid``, ``sand:task2``), or a bare SUMO scenario: a built-in
    name, a scenario ``.toml`` or a ``.net.xml`` path."""
    backend, sep, world = str(text).partition(":")
    if sep and backend in BACKENDS:
        if not world:
            raise ConfigError(f"--to {text!r}: name the world after the colon, e.g. sumo:grid")
        return backend, world
    return "sumo", str(text)


def short_label(label: str) -> str:
    """An env label with a file path shortened to the file's name (``sand:grid.png``)."""
    backend, sep, world = label.partition(":")
    if sep and ("/" in world or os.sep in world):
        return f"{backend}:{Path(world).name}"
    return label


def transfer_recipe(brain: dict[str, Any], target: str, recipe: str | os.PathLike | None = None,
                    overrides: list[str] = (), seed: int | None = None,
                    ticks: int | None = None) -> Recipe:
    """The recipe that drives and trains ``brain`` in ``target`` (see the module docstring)."""
    name, world = parse_target(target)
    backend = get_backend(name)
    base = load_recipe(recipe or backend.transfer_recipe, list(overrides))
    recipe_backend = parse_env_table(base.env).backend
    if recipe_backend != name:
        raise ConfigError(
            f"recipe {base.name!r} trains on backend {recipe_backend!r}, but --to {target!r} is "
            f"{name!r}: give a recipe for {name!r} (e.g. {backend.transfer_recipe})"
        )
    data = base.to_dict()
    env = {k: v for k, v in data["env"].items() if k not in ("backend", backend.world_key)}
    source = str(brain.get("env", "")).partition(":")[0]  # the backend it trained in
    choice, learnt = backend.heading_choice, learnt_heading(brain)
    if choice and choice not in env and learnt:
        env[choice] = learnt
    data["env"] = {"backend": name, backend.world_key: world, **env}
    data["agent"] = {**data["agent"], "hidden": list(brain["hidden"])}
    if seed is not None:
        data["seed"] = seed
    if ticks is not None:
        data["total_ticks"] = ticks
    source_world = Path(str(brain.get("env", "unknown")).partition(":")[2] or "unknown").stem
    data["name"] = f"{base.name}_from_{source or 'brain'}_{source_world}"
    return recipe_from_dict(data, where=f"transfer recipe (from {base.name})")


def learnt_heading(brain: dict[str, Any]) -> str | None:
    """What ``brain``'s heading input pointed at while it learnt (``"goal"`` or ``"route"``):
    its recipe's heading key, else its backend's default; ``None`` from an unknown backend."""
    source = str(brain.get("env", "")).partition(":")[0]
    if source not in BACKENDS:
        return None
    key = BACKENDS[source].heading_choice
    if key is None:
        return "goal"  # the straight line to the goal is all such a backend has
    defaults = {f.name: f.default
                for f in dataclasses.fields(BACKENDS[source].env_class.config_class)}
    return str(brain.get("recipe", {}).get("env", {}).get(key, defaults[key]))


@dataclass
class ZeroShot:
    """What the brain did in the target before any training there."""

    brain_path: Path
    brain: dict[str, Any] = field(repr=False)
    spec: EnvSpec
    result: EvalResult

    def origin(self) -> dict[str, Any]:
        """The ``origin`` a fine-tuned run records: where its network came from."""
        return origin_of(self.brain, str(self.brain_path.resolve()))


def origin_of(brain: dict[str, Any], where: str) -> dict[str, Any]:
    """The ``origin`` a run started from ``brain`` records; ``where``: the brain's file or run."""
    return {"brain": where, "env": brain.get("env", "?"), "tick": int(brain["tick"]),
            "recipe": str(brain.get("recipe", {}).get("name", "?"))}


def zero_shot(brain_path: str | os.PathLike, recipe: Recipe, ticks: int = 5000,
              episodes: int = 1, seed: int = 0) -> ZeroShot:
    """Drive the brain greedily in the recipe's env; a brain of the wrong size is a BrainError."""
    path = brain_file(brain_path)
    spec = parse_env_table(recipe.env).for_evaluation()  # [env.eval] keys apply, as in evaluate
    env = spec.make_gym()  # one env for the check and the drive (SUMO: one per process)
    try:
        n_inputs, n_actions = env.observation_space.shape[0], int(env.action_space.n)
        qnet, brain = load(path, n_inputs, n_actions, spec.label)
        result = GreedyDriver(spec, episodes, env=env).drive(qnet, ticks, seed=seed)
    finally:
        env.close()
    return ZeroShot(path, brain, spec, result)


def evaluate_run(brain_path: str | os.PathLike, recipe: Recipe, ticks: int = 5000,
                 episodes: int = 1, seed: int = 0) -> EvalResult:
    """A run's brain driven greedily in ``recipe``'s env (the fine-tuned brain, afterwards)."""
    return zero_shot(brain_path, recipe, ticks, episodes, seed).result


def evaluate_fresh(brain_path: str | os.PathLike, recipe: Recipe, ticks: int = 5000,
                   episodes: int = 1, seed: int = 0) -> EvalResult:
    """:func:`evaluate_run` in a new process where the env runs one per process (libsumo: one
    simulation per process, and the caller may hold one, a training run's env, or be about to);
    here otherwise, where a new process would only add seconds of imports."""
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    if not parse_env_table(recipe.env).declared.one_per_process:
        return evaluate_run(brain_path, recipe, ticks, episodes, seed)
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(1, mp_context=context) as pool:
        return pool.submit(_evaluate_job, str(brain_path), recipe.to_dict(), ticks, episodes,
                           seed).result()


def _evaluate_job(brain_path: str, recipe_data: dict, ticks: int, episodes: int,
                  seed: int) -> EvalResult:
    import torch

    torch.set_num_threads(1)
    return evaluate_run(brain_path, recipe_from_dict(recipe_data), ticks, episodes, seed)


def write_origin(run_dir: str | os.PathLike, shot: ZeroShot) -> Path:
    """``origin.toml``: the source brain and its zero-shot counts in the target."""
    r = shot.result
    data = {**shot.origin(), "target": shot.spec.label,
            "zero_shot": {"ticks": r.ticks, "goals_reached": r.goals_reached,
                          "ticks_on_obstacle": r.ticks_on_obstacle,
                          "ticks_at_border": r.ticks_at_border, "collisions": r.collisions,
                          "ticks_touching": r.ticks_touching,
                          "mean_reward": round(r.mean_reward, 6)}}
    path = Path(run_dir) / "origin.toml"
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(path, "# where this run's network came from (traffic-dqn transfer)\n"
                      + to_toml(data))
    return path


def finetune(shot: ZeroShot, recipe: Recipe, run_dir: str | os.PathLike) -> Path:
    """Train the zero-shot brain on in ``recipe``'s env into ``run_dir``; the new brain's path."""
    from traffic_dqn.training.trainer import train

    if (Path(run_dir) / "brain.pt").exists():
        raise ConfigError(f"{run_dir} already holds a run: choose another name (--name)")
    write_origin(run_dir, shot)
    return train(recipe, run_dir, init_brain=shot.brain_path, origin=shot.origin())


def sand_map_recipe(found: ScenarioSandMap, map_path: str | os.PathLike,
                    base: str | os.PathLike = "sumo_grid_default",
                    overrides: list[str] = ()) -> Recipe:
    """``base``'s training on a scenario's sand map saved at ``map_path``: the recipe's world
    gives way to the map with the scenario's goals and start (:func:`sand_world_recipe`). With
    the SUMO recipe as ``base`` the sand car learns as it would in SUMO, only without traffic
    (the transfer study's sand arm)."""
    recipe = sand_world_recipe(load_recipe(base, list(overrides)),
                               found.env_table(Path(map_path).resolve()))
    if any(item.partition("=")[0].strip() == "name" for item in overrides):
        return recipe
    return dataclasses.replace(recipe, name=f"{recipe.name}_on_{Path(map_path).stem}")


def sand_world_recipe(base: Recipe, world: dict[str, Any]) -> Recipe:
    """``base``'s training in the sand world ``world`` (an ``[env]`` table: ``backend = "sand"``,
    ``map`` and the map's own keys): the recipe's car and reward keys (but ``reward_collision``:
    sand has no vehicles), ``random_start`` and the heading input it names (``heading_to``,
    ``route_lookahead``: the sand map's keys of the same meaning) stay (in ``[env.eval]`` too),
    and cars spread one per worker process share one process."""
    data = base.to_dict()
    keep = ({f.name for f in dataclasses.fields(DrivingConfig)} - {"reward_collision"}
            | {"random_start", "heading_to", "route_lookahead"})
    env = {k: v for k, v in data["env"].items() if k in keep}
    evaluation = {k: v for k, v in data["env"].get("eval", {}).items() if k in keep}
    data["env"] = {**world, **env, **({"eval": evaluation} if evaluation else {})}
    collector = data["collector"]
    if collector["workers"] > 1 and collector["envs"] == 1:
        # a car per worker process is SUMO's need (one simulation per process); sand cars share
        collector.update(envs=collector["workers"], workers=1)
    return recipe_from_dict(data, where=f"sand world recipe (from {base.name})")


#: ``world`` of a study's arm: the recipe's own, or a sand world in its place
SCENARIO_SAND_MAP = "sand-map"


def arm_world_recipe(recipe: Recipe, world: str, folder: str | os.PathLike) -> Recipe:
    """The recipe an arm of a study runs: ``world`` ``""`` keeps the recipe's own world;
    ``"sand-map"`` puts the sand map of the recipe's SUMO scenario in its place (saved in
    ``folder`` as ``SCENARIO_sand.png``); ``"sand:MAP"`` the sand map ``MAP`` (a built-in map,
    ``random``, ``random:N`` or a file). The car and reward keys stay either way."""
    if not world:
        return recipe
    if world.startswith("sand:"):
        return sand_world_recipe(recipe, {"backend": "sand", "map": world.partition(":")[2]})
    if world != SCENARIO_SAND_MAP:
        raise ConfigError(f"world = {world!r}: give \"\" (the recipe's own), "
                          f"\"{SCENARIO_SAND_MAP}\" (its SUMO scenario's sand map) or \"sand:MAP\"")
    from traffic_dqn.sumo_env.sand_map import scenario_sand_map

    spec = parse_env_table(recipe.env)
    if spec.backend != "sumo":
        raise ConfigError(f"world = \"{SCENARIO_SAND_MAP}\" needs a SUMO recipe, but "
                          f"{recipe.name!r} runs on {spec.backend!r}")
    sizing = {k: spec.kwargs[k] for k in ("cell_size", "margin_m") if k in spec.kwargs}
    found = scenario_sand_map(spec.world, **sizing)
    path = found.save(Path(folder) / f"{Path(spec.world).stem.removesuffix('.net')}_sand.png")
    return sand_world_recipe(recipe, found.env_table(path.resolve()))


# --- a study's arms, side by side ---------------------------------------------------------------

BOOTSTRAP_RESAMPLES = 10_000
PLATEAU_SHARE = 0.2  # the last fifth of a run: where a plateaued score is flat


def bootstrap_mean(values: list[float], confidence: float = 0.95,
                   seed: int = 0) -> tuple[float, float, float]:
    """The mean of ``values`` (one per seed) and its percentile bootstrap interval: seeds drawn
    with replacement ``BOOTSTRAP_RESAMPLES`` times (a fixed generator: the table repeats)."""
    import numpy as np

    data = np.asarray(values, dtype=float)
    if data.size == 0:
        return float("nan"), float("nan"), float("nan")
    draws = np.random.default_rng(seed).choice(data, (BOOTSTRAP_RESAMPLES, data.size))
    low, high = np.quantile(draws.mean(1), [(1 - confidence) / 2, (1 + confidence) / 2])
    return float(data.mean()), float(low), float(high)


def last_share_change(curve: list[list[float]], share: float = PLATEAU_SHARE) -> float | None:
    """How much the training score moved over the last ``share`` of a run's ticks: the slope of
    a least-squares line through those points times their span (None: under 3 points)."""
    import numpy as np

    ticks = np.array([t for t, _ in curve], dtype=float)
    scores = np.array([s for _, s in curve], dtype=float)
    if ticks.size == 0:
        return None
    last = ticks >= ticks[-1] - share * ticks[-1]
    if last.sum() < 3:
        return None
    slope = np.polyfit(ticks[last], scores[last], 1)[0]
    return float(slope * (ticks[last][-1] - ticks[last][0]))


def first_tick_reaching(curves: list[list[list[float]]], target: float,
                        window: int) -> int | None:
    """The first tick (from ``window``, the score's window full) at which the mean across seeds
    of the training score reaches ``target``; None if it never does."""
    import numpy as np

    end = min(c[-1][0] for c in curves)
    ticks = sorted({t for c in curves for t, _ in c if window <= t <= end})
    for tick in ticks:
        mean = np.mean([np.interp(tick, [t for t, _ in c], [s for _, s in c]) for c in curves])
        if mean >= target - 1e-12:
            return int(tick)
    return None


def _interval(values: list[float], digits: int, signed: bool = False) -> str:
    if not values:
        return "-"
    mean, low, high = bootstrap_mean(values)
    sign = "+" if signed else ""
    return f"{mean:{sign}.{digits}f} [{low:{sign}.{digits}f}, {high:{sign}.{digits}f}]"


def arm_summaries(rows: list[dict[str, Any]], study) -> list[dict[str, Any]]:
    """Per group and arm, in the study's order: its runs' figures and the derived ones.

    ``reference``: the group's first arm trained from scratch in the recipe's own world; an
    arm that trains on from another's brain (``start_from``) gets ``reached_at``, the ticks
    after which its mean training score first reached the reference's final one."""
    import statistics

    groups: dict[str, dict[str, list[dict[str, Any]]]] = {}
    for row in rows:
        if row["status"] != "failed":
            groups.setdefault(row["group"], {}).setdefault(row["arm"], []).append(row)
    scratch = next((name for name, arm in study.arms.items()
                    if not arm.parent and not arm.world), None)
    out = []
    for group, arms in groups.items():
        ref = arms.get(scratch, [])
        ref_curves = [r["curve"] for r in ref if r.get("curve")]
        target = statistics.mean(c[-1][1] for c in ref_curves) if ref_curves else None
        ref_ticks = statistics.median(r["ticks"] for r in ref) if ref else None
        for name, arm in study.arms.items():
            members = arms.get(name, [])
            if not members:
                continue
            curves = [r["curve"] for r in members if r.get("curve")]
            entry = {"group": group, "arm": name, "runs": len(members), "members": members,
                     "env": members[0].get("env", "?"), "ticks": members[0]["ticks"],
                     "final_training_score": [c[-1][1] for c in curves],
                     "last_share_change": [v for c in curves
                                           if (v := last_share_change(c)) is not None],
                     "reference": scratch, "reference_final": target,
                     "reference_ticks": ref_ticks, "reached_at": None}
            for key in ("greedy_score", "greedy_goals_per_1k", "greedy_collisions_per_1k"):
                entry[key] = [r[key] for r in members if r.get(key) is not None]
            if arm.start_from and curves and target is not None:
                window = members[0].get("score_window", 0)
                entry["reached_at"] = first_tick_reaching(curves, target, window)
            out.append(entry)
    return out


def arms_table(rows: list[dict[str, Any]], study) -> str:
    """A study's arms as Markdown: means over seeds with 95 % bootstrap intervals."""
    lines = [
        "| group | arm | trained in | ticks trained | greedy score | goals / 1,000 ticks "
        "| collisions / 1,000 ticks | training score, final | its change over the last 20 % "
        "| ticks to the reference's final training score |",
        "|---|---|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for entry in arm_summaries(rows, study):
        arm = study.arms[entry["arm"]]
        trained = ("- (drives " + arm.drive + "'s brain)" if arm.drive else
                   entry["env"] + (f", from {arm.start_from}" if arm.start_from else ""))
        reach = "-"
        if arm.start_from and entry["reference_final"] is not None:
            at = entry["reached_at"]
            reach = (f"not within {entry['ticks']:,}" if at is None else
                     f"{at:,} ({at / max(entry['reference_ticks'], 1):.0%} of "
                     f"{entry['reference']}'s)")
        lines.append(
            f"| {entry['group']} | {entry['arm']} ({entry['runs']}) | {trained} "
            f"| {entry['ticks']:,} | {_interval(entry['greedy_score'], 3, True)} "
            f"| {_interval(entry['greedy_goals_per_1k'], 2)} "
            f"| {_interval(entry['greedy_collisions_per_1k'], 2)} "
            f"| {_interval(entry['final_training_score'], 3, True)} "
            f"| {_interval(entry['last_share_change'], 3, True)} | {reach} |")
    score = study.score
    lines.append(
        "\nMeans over seeds (runs in brackets after the arm), [95 % bootstrap interval]. "
        + (f"Greedy: each run's brain driven with learning off, {score.episodes} episodes of up "
           f"to {score.ticks:,} ticks (episode i seeded with the run's seed + i), in a fresh "
           f"process, in the env of its arm; collisions: distinct contacts with other vehicles. "
           if score else "")
        + "Training score: the paper's score (the mean of the last logger.score_window rewards "
        "while training, exploration on), the figure's curves; its change over the last 20 % "
        "of the ticks is "
        "a least-squares line's (a plateau: an interval around 0). The last column: the first "
        "tick at which a fine-tuned arm's mean training score reached the reference arm's "
        "final one (the first arm trained from scratch in the recipe's own world).")
    return "\n".join(lines)
