"""The training recipes: ``train/`` in the repository (the user's layout), installed with the
package as ``traffic_dqn.recipes``, so that ``traffic-dqn train NAME`` works after a plain
``pip install``."""
