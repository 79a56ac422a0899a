"""Pictures of a brain driving: the car's trace over its map, for a run's ``drive.png``."""

from __future__ import annotations

import os
from pathlib import Path

from traffic_dqn.backends import BACKENDS, EnvSpec, env_spec_from_label, parse_env_table
from traffic_dqn.training.brain import BrainError, brain_file, load, load_brain
from traffic_dqn.training.evaluate import greedy_rollout


def brain_env_spec(brain: dict, env: str | None) -> EnvSpec:
    """The env a brain trained in (as its recipe evaluates it), or ``BACKEND:WORLD`` instead."""
    if env is not None:
        return env_spec_from_label(env)
    if "recipe" not in brain:
        raise BrainError("the brain does not record the env it trained in: pass "
                         f"--env BACKEND:WORLD (backends: {', '.join(BACKENDS)})")
    return parse_env_table(brain["recipe"]["env"]).for_evaluation()


def qnet_from_brain(path: str | os.PathLike, env: str | None = None):
    """(qnet, brain, env spec) for evaluating a saved brain, checked against the env."""
    path = brain_file(path)
    spec = brain_env_spec(load_brain(path), env)
    qnet, brain = load(path, *spec.sizes(), spec.label)
    return qnet, brain, spec


def write_drive_picture(brain_path: str | os.PathLike, out: str | os.PathLike,
                        ticks: int = 3000, seed: int = 0) -> Path | None:
    """Drive the brain greedily and save the map with the car's trace; None (nothing written)
    where its backend declares no map picture (``map_picture``, :mod:`traffic_dqn.backends`)."""
    qnet, _, spec = qnet_from_brain(brain_path)
    if not spec.declared.map_picture:
        return None
    env = spec.make_gym()
    try:
        world = env.unwrapped
        from traffic_dqn.render import FrameRenderer, save_frame

        result = greedy_rollout(qnet, spec, ticks=ticks, seed=seed, env=env, trace=True)
        renderer = FrameRenderer()
        save_frame(renderer.draw(world.frame(result.trace, whole_world=True)), out)
        renderer.close()
        return Path(out)
    finally:
        env.close()
