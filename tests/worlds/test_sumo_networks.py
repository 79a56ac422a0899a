"""The built-in networks rebuild from their sources into exactly the files checked in."""

from __future__ import annotations

import importlib.util

from traffic_dqn.sumo_env.scenario import networks_dir


def test_rebuilding_twice_gives_the_checked_in_files():
    spec = importlib.util.spec_from_file_location("networks_build", networks_dir() / "build.py")
    build = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(build)
    for name in build.NETWORKS:
        first, second = build.build(name), build.build(name)
        assert first == second, f"{name}: two builds differ"
        assert first == (networks_dir() / name / f"{name}.net.xml").read_text(), (
            f"{name}.net.xml is out of date: run python networks/build.py"
        )
