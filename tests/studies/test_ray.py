"""Real Ray on this machine: a two-node cluster on 127.0.0.1 runs sweeps, and a run collects
through Ray actors. Slow (Ray's start costs 10-60 s here); the cluster is stopped in all cases."""

from __future__ import annotations

import csv
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest
import torch

pytest.importorskip("ray")  # the extra 'ray'; setup.sh installs it, so CI runs these

from tests.helpers import ROOT, is_alive
from traffic_dqn.studies.study import load_study  # noqa: E402
from traffic_dqn.studies.sweep import sweep  # noqa: E402

pytestmark = pytest.mark.slow
RAY = Path(sys.executable).parent / "ray"
TINY = ["total_ticks=600", "logger.eval_every=200", "logger.eval_ticks=300",
        "logger.progress=false", "logger.save_every=1000000000", "buffer.learning_starts=50"]
DETERMINISTIC_FILES = ("eval.csv", "config.toml")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _start_node(args: list[str], log: Path) -> subprocess.Popen:
    """``ray start --block``: the node lives as long as this process (its own session, so the
    finalizer can stop all it started by process group)."""
    env = {**os.environ, "RAY_USAGE_STATS_ENABLED": "0"}
    return subprocess.Popen([str(RAY), "start", "--block", "--disable-usage-stats",
                             "--node-ip-address=127.0.0.1", "--num-cpus=1",
                             "--object-store-memory=100000000", *args],
                            stdout=log.open("w"), stderr=subprocess.STDOUT, env=env,
                            start_new_session=True)


def _stop_node(proc: subprocess.Popen) -> None:
    for sig, wait in ((signal.SIGTERM, 30), (signal.SIGKILL, 10)):
        try:
            os.killpg(proc.pid, sig)
        except ProcessLookupError:
            return
        try:
            proc.wait(timeout=wait)
        except subprocess.TimeoutExpired:
            continue
    try:
        os.killpg(proc.pid, signal.SIGKILL)  # anything the node left in its group
    except ProcessLookupError:
        pass


def _wait_for_nodes(address: str, nodes: int, timeout: float) -> None:
    import ray

    ray.init(address=address, log_to_driver=False)
    try:
        deadline = time.monotonic() + timeout
        while sum(n["Alive"] for n in ray.nodes()) < nodes:
            if time.monotonic() > deadline:
                raise AssertionError(f"the Ray cluster at {address} has not got {nodes} nodes")
            time.sleep(0.5)
    finally:
        ray.shutdown()


@pytest.fixture(scope="module")
def cluster():
    """A head and one worker node on 127.0.0.1, one CPU each, no dashboard."""
    logs = Path(tempfile.mkdtemp(prefix="traffic_dqn_ray_"))
    # Ray 2.61 runs with token authentication: every node and the driver read one token,
    # ~/.ray/auth_token, made here if missing (as a local ray.init() makes it); without it the
    # head refuses to start ("no authentication token was found")
    subprocess.run([str(RAY), "get-auth-token", "--generate"], check=True, capture_output=True)
    port = _free_port()
    address = f"127.0.0.1:{port}"
    nodes = [_start_node(["--head", f"--port={port}", "--include-dashboard=false"],
                         logs / "head.log")]
    try:
        time.sleep(2)
        nodes.append(_start_node([f"--address={address}"], logs / "worker.log"))
        _wait_for_nodes(address, 2, timeout=180)
        yield address
    finally:
        for node in reversed(nodes):
            _stop_node(node)


def _study(tmp_path: Path, ticks: int = 600):
    from traffic_dqn.training.recipe import to_toml

    path = tmp_path / "study.toml"
    path.write_text(to_toml({"name": "pair", "recipes": ["task1_faithful", "task1_default"],
                             "seeds": [0, 1], "set": [*TINY, f"total_ticks={ticks}"]}))
    return load_study(path)


@pytest.fixture(scope="module")
def local_runs(tmp_path_factory):
    """The 2 recipes x 2 seeds sweep on the local worker pool: what Ray must reproduce."""
    tmp = tmp_path_factory.mktemp("local")
    done = sweep(_study(tmp), tmp / "runs", jobs=2)
    assert all(r["status"] != "failed" for r in done["rows"])
    return tmp / "runs"


def _same_runs(local: Path, other: Path) -> None:
    """Bit for bit: evaluations, recipe, network weights and every non-timing metric."""
    runs = sorted(p.name for p in local.iterdir() if p.is_dir())
    assert runs == sorted(p.name for p in other.iterdir() if p.is_dir())
    assert len(runs) == 4
    for run in runs:
        for name in DETERMINISTIC_FILES:
            assert (local / run / name).read_bytes() == (other / run / name).read_bytes(), name
        a, b = (_read(local / run / "metrics.csv"), _read(other / run / "metrics.csv"))
        timing = [c for c in a[0] if c.startswith("time/") and c != "time/sim_seconds"]
        assert [{k: v for k, v in r.items() if k not in timing} for r in a] == \
            [{k: v for k, v in r.items() if k not in timing} for r in b]
        qa = torch.load(local / run / "brain.pt", weights_only=False)["qnet"]
        qb = torch.load(other / run / "brain.pt", weights_only=False)["qnet"]
        assert all(torch.equal(qa[k], qb[k]) for k in qa)
    for name in ("summary.csv",):
        keys = ("run", "status", "passed_at", "score_mark_at", "final_score", "ticks")
        assert [[r[k] for k in keys] for r in _read(local / name)] == \
            [[r[k] for k in keys] for r in _read(other / name)]


def _read(path: Path) -> list[dict]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_a_sweep_on_the_cluster_equals_the_local_pool_bit_for_bit(cluster, local_runs,
                                                                   tmp_path):
    done = sweep(_study(tmp_path), tmp_path / "runs", ray_address=cluster, use_ray=True)
    assert [r["status"] != "failed" for r in done["rows"]] == [True] * 4
    _same_runs(local_runs, tmp_path / "runs")
    assert len(done["figures"]) == 2


def _task_processes() -> list[int]:
    """Ray worker processes executing a sweep run (Ray titles them ``ray::run_task``)."""
    found = []
    for proc in Path("/proc").iterdir():
        if proc.name.isdigit():
            try:
                if (proc / "cmdline").read_bytes().startswith(b"ray::run_task"):
                    found.append(int(proc.name))
            except OSError:
                pass
    return found


def test_a_killed_ray_worker_is_retried_and_the_sweep_finishes(cluster, local_runs, tmp_path):
    from traffic_dqn.training.recipe import to_toml

    study = tmp_path / "study.toml"
    study.write_text(to_toml({"name": "pair", "recipes": ["task1_faithful", "task1_default"],
                              "seeds": [0, 1], "set": TINY}))
    proc = subprocess.Popen([sys.executable, "-m", "traffic_dqn.cli", "sweep", str(study),
                             "--ray", cluster, "--runs-dir", str(tmp_path)], cwd=ROOT,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 180
        while not _task_processes():
            assert time.monotonic() < deadline and proc.poll() is None, "no run started"
            time.sleep(0.2)
        time.sleep(2)  # mid-run
        victim = _task_processes()[0]
        os.kill(victim, signal.SIGKILL)
        out, err = proc.communicate(timeout=600)
    finally:
        proc.kill()
    assert proc.returncode == 0, err
    _same_runs(local_runs, tmp_path / "pair")  # the retried run gives the same figures


def test_ray_collector_actors_drive_with_the_weights_pushed_after_each_batch(cluster,
                                                                            monkeypatch):
    from traffic_dqn.backends import parse_env_table
    from traffic_dqn.training.agent import make_actor, make_exploring_policy, make_qnet
    from traffic_dqn.training.distributed import make_ray_collector
    from traffic_dqn.training.envs import DrivingBatchEnv
    from traffic_dqn.training.recipe import load_recipe

    monkeypatch.setenv("RAY_ADDRESS", cluster)
    recipe = load_recipe("task1_default", ["collector.envs=2", "collector.workers=2",
                                           "collector.frames_per_batch=16",
                                           "collector.backend=ray"])
    spec = parse_env_table(recipe.env)
    probe = DrivingBatchEnv(spec, 1, 0)
    action_spec = probe.action_spec_unbatched
    probe.close()
    qnet = make_qnet(5, 3, recipe.agent.hidden)
    policy, _ = make_exploring_policy(qnet, make_actor(qnet, action_spec), action_spec,
                                      recipe.agent)
    collector = make_ray_collector(recipe, spec, policy)
    try:
        batches = iter(collector)
        for preferred in (0, 2, 1):  # softmax(100 Q) with one Q 10 above the others: certain
            last = qnet[-1]  # the output layer
            with torch.no_grad():
                last.weight.zero_()
                last.bias.zero_()
                last.bias[preferred] = 10.0
            collector.update_policy_weights_()
            batch = next(batches)
            assert batch.numel() == 16
            assert (batch["action"] == preferred).all(), preferred
    finally:
        collector.shutdown()


def test_a_short_sumo_run_collects_through_two_ray_actors_and_saves(cluster, monkeypatch,
                                                                    tmp_path):
    from traffic_dqn.training.brain import load_brain
    from traffic_dqn.training.metrics import read_csv
    from traffic_dqn.training.recipe import load_recipe
    from traffic_dqn.training.trainer import train

    monkeypatch.setenv("RAY_ADDRESS", cluster)
    recipe = load_recipe("sumo_grid_default", [
        "collector.backend=ray", "collector.workers=2", "total_ticks=300",
        "buffer.learning_starts=50", "logger.progress=false", "env.vehicles=20"])
    brain_path = train(recipe, tmp_path / "run")
    brain = load_brain(brain_path)
    assert brain["tick"] >= 300 and brain["progress"]["updates"] > 0
    assert brain["recipe"]["collector"]["backend"] == "ray"
    rows = read_csv(tmp_path / "run" / "metrics.csv")
    assert rows[-1]["tick"] == brain["tick"] and rows[-1]["time/sim_seconds"] > 0


def _descendants(pid: int) -> set[int]:
    """Every process below ``pid`` now (children of children: Ray's gcs, raylet and workers)."""
    found, todo = set(), [pid]
    while todo:
        parent = todo.pop()
        for task in Path(f"/proc/{parent}/task").glob("*"):
            try:
                children = [int(c) for c in (task / "children").read_text().split()]
            except OSError:
                continue
            todo += [c for c in children if c not in found]
            found.update(children)
    return found


def test_ctrl_c_on_a_ray_sweep_keeps_finished_runs_lists_the_missing_and_stops_ray(tmp_path):
    from traffic_dqn.training.recipe import to_toml

    study = tmp_path / "study.toml"
    study.write_text(to_toml({"name": "stop", "recipes": ["task1_faithful"], "seeds": [0, 1, 2],
                              "set": [*TINY, "total_ticks=800"]}))
    runs = tmp_path / "runs"
    env = {k: v for k, v in os.environ.items() if k != "RAY_ADDRESS"}  # a local Ray, ours
    command = [sys.executable, "-m", "traffic_dqn.cli", "sweep", str(study), "--ray",
               "--jobs", "1", "--runs-dir", str(runs)]
    proc = subprocess.Popen(command, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, env=env)
    try:
        deadline = time.monotonic() + 300
        while not (runs / "stop" / "task1_faithful_s0" / "result.json").is_file():
            assert time.monotonic() < deadline and proc.poll() is None, "no run finished"
            time.sleep(0.2)
        ray_processes = _descendants(proc.pid)
        assert ray_processes, "the local Ray runs no process under the sweep"
        proc.send_signal(signal.SIGINT)
        interrupted = time.monotonic()
        out, err = proc.communicate(timeout=120)
        stop_seconds = time.monotonic() - interrupted
    finally:
        proc.kill()
    assert proc.returncode == 130, err
    assert stop_seconds < 60  # the sweep and its Ray stop promptly, not after the runs
    deadline = time.monotonic() + 30  # Ray's own processes exit as the driver shuts it down
    while any(is_alive(p) for p in ray_processes) and time.monotonic() < deadline:
        time.sleep(0.5)
    assert not [p for p in ray_processes if is_alive(p)], "Ray processes outlived the sweep"

    with open(runs / "stop" / "summary.csv", newline="") as f:
        rows = {r["run"]: r["status"] for r in csv.DictReader(f)}
    assert list(rows) == [f"task1_faithful_s{s}" for s in range(3)]
    assert rows["task1_faithful_s0"] != "missing" and "missing" in rows.values()
    missing = [run for run, status in rows.items() if status == "missing"]
    assert f"missing (not run: the sweep was stopped): {', '.join(missing)}" in (
        runs / "stop" / "summary.md").read_text()
    first = (runs / "stop" / "task1_faithful_s0" / "result.json").read_text()

    proc = subprocess.run([*command, "--resume"], cwd=ROOT, capture_output=True, text=True,
                          env=env, timeout=600)
    assert proc.returncode == 0, proc.stderr
    with open(runs / "stop" / "summary.csv", newline="") as f:
        assert [r["status"] != "missing" for r in csv.DictReader(f)] == [True] * 3
    assert (runs / "stop" / "task1_faithful_s0" / "result.json").read_text() == first


def test_dependent_arms_on_ray_get_their_parents_brain_from_the_driver(tmp_path):
    """A study with arms on a local Ray gives the local pool's figures: the fine-tuned and the
    driven runs got the parent's brain as bytes from the driver."""
    from traffic_dqn.training.recipe import to_toml

    path = tmp_path / "arms.toml"
    path.write_text(to_toml({
        "name": "arms", "recipes": ["task1_faithful"], "seeds": [0],
        "set": [*TINY, "total_ticks=300", "logger.eval_every=1000000"],
        "score": {"episodes": 2, "ticks": 100},
        "arms": {"scratch": {}, "tuned": {"start_from": "scratch", "world": "sand:task2",
                                          "set": ["total_ticks=200"]},
                 "shot": {"drive": "tuned"}}}))
    study = load_study(path)
    local = sweep(study, tmp_path / "local", jobs=2)
    on_ray = sweep(study, tmp_path / "ray", jobs=2, use_ray=True)
    keys = ("run", "status", "ticks", "final_score", "greedy_score", "greedy_goals_per_1k")
    assert [[r.get(k) for k in keys] for r in on_ray["rows"]] == [
        [r.get(k) for k in keys] for r in local["rows"]]
    assert {r["arm"]: r["status"] for r in on_ray["rows"]} == {
        "scratch": "not passed", "tuned": "not passed", "shot": "driven"}
