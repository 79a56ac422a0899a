"""Ray, the optional extra: the one place that imports it.

``traffic-dqn sweep --ray`` runs each run of a study as a Ray task (``sweep.run_ray``), and
``collector.backend = "ray"`` runs one run's collector workers as Ray actors through TorchRL's
``RayCollector`` (:func:`make_ray_collector`). Without Ray installed both say which extra to
install.
"""

from __future__ import annotations

import os
from typing import Any

from traffic_dqn.config import ConfigError

RAY_MISSING = ("Ray is not installed: install the extra with  pip install 'traffic_dqn[ray]'  "
               "(Ray 2.61; from a checkout: .venv/bin/pip install -c constraints.txt -e '.[ray]')")


def import_ray():
    """The ``ray`` module, or a :class:`ConfigError` naming the extra to install."""
    try:
        import ray
    except ImportError:
        raise ConfigError(RAY_MISSING) from None
    return ray


def ray_init_config(num_cpus: int | None = None) -> dict[str, Any]:
    """``ray.init`` arguments: the cluster at ``RAY_ADDRESS`` if set, else a new local Ray
    (never a cluster that merely runs on this machine), quiet and without a dashboard."""
    address = os.environ.get("RAY_ADDRESS")
    if address:
        return {"address": address, "log_to_driver": False}
    return {"address": "local", "num_cpus": num_cpus, "include_dashboard": False,
            "log_to_driver": False}


def make_ray_collector(recipe, spec, policy):
    """``collector.workers`` Ray actors, each stepping ``collector.envs`` cars of ``spec``
    (seeds kept apart as with local workers); batches are gathered in step (``sync``), and the
    learner pushes the network's weights to every actor after each batch's learning."""
    import_ray()
    from torchrl.collectors import Collector
    from torchrl.collectors.distributed import RayCollector

    from traffic_dqn.training.envs import EnvFactory

    cfg = recipe.collector
    factories = [EnvFactory(spec, cfg.envs, recipe.seed + 1000 * w) for w in range(cfg.workers)]
    collector = RayCollector(
        factories, policy, collector_class=Collector, sync=True,
        frames_per_batch=cfg.frames_per_batch,
        total_frames=2**62,  # RayCollector has no "endless" (-1); the learner counts the ticks
        ray_init_config=ray_init_config(num_cpus=cfg.workers),
        remote_configs={"num_cpus": 1},  # TorchRL's default also asks for GPUs and 2 GB each
        collector_kwargs={"auto_register_policy_transforms": False, "track_traj_ids": False},
    )
    collector.update_policy_weights_()  # connects the weight channel before the first batch
    return collector
