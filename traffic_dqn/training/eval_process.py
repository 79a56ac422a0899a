"""Greedy evaluations in a process of their own, for backends that allow one env per process.

libsumo runs one simulation per process, and the training cars may hold this process's (a
``SumoBatch`` driven by the in-process collector). :class:`EvaluationProcess` starts one spawned
process at its first evaluation and keeps it, with its env, for the run: each evaluation sends it
the Q-network and gets back what :func:`~traffic_dqn.training.evaluate.greedy_rollout` counted,
in an env made from the same spec (``spec.for_evaluation()``), from the same seed. A reset with a
seed drives the same whatever ran before in the env (SUMO's warm state, restored by ``load``), so
keeping the env changes no figure; it only saves the warm-up of every evaluation after the first.

TorchRL's own ``Evaluator`` (process backend) was not used: it collects through a TorchRL
``Collector`` (about 0.5 ms a tick) and reports its own metrics, not the counts ``eval.csv``
holds.
"""

from __future__ import annotations

import copy
import multiprocessing
import pickle

import torch

from traffic_dqn.backends import EnvSpec
from traffic_dqn.training.evaluate import EvalResult, greedy_rollout
from traffic_dqn.training.stopping import blocked_in_new_processes


class EvaluationProcess:
    """``evaluate(qnet)`` drives ``ticks`` greedy ticks of ``spec`` from ``seed`` in another
    process (started at the first call); :meth:`close` stops it."""

    def __init__(self, spec: EnvSpec, ticks: int, seed: int) -> None:
        self.spec, self.ticks, self.seed = spec, ticks, seed
        self._process = None
        self._pipe = None

    def evaluate(self, qnet: torch.nn.Module) -> EvalResult:
        if self._process is None:
            self._start()
        # plain pickle: torch's multiprocessing pickler would move every tensor to shared memory
        self._pipe.send_bytes(pickle.dumps(copy.deepcopy(qnet).to("cpu")))
        try:
            outcome, value = self._pipe.recv()
        except EOFError:
            code = self._process.exitcode
            self.close()
            raise RuntimeError(f"the evaluation process of {self.spec.label} died (exit code "
                               f"{code}); the run's files are saved, --resume continues it"
                               ) from None
        if outcome == "error":
            raise value
        return value

    def _start(self) -> None:
        context = multiprocessing.get_context("spawn")  # a fresh interpreter: no libsumo yet
        self._pipe, child_end = context.Pipe()
        # stopped by this process (close), not by a terminal's Ctrl-C to the process group
        with blocked_in_new_processes():
            self._process = context.Process(
                target=_serve, args=(child_end, self.spec, self.ticks, self.seed),
                name=f"evaluation:{self.spec.label}", daemon=True)
            self._process.start()
        child_end.close()

    def close(self) -> None:
        if self._process is None:
            return
        self._pipe.close()  # the process ends when its end of the pipe closes
        self._process.join(timeout=30)
        if self._process.is_alive():
            self._process.kill()
            self._process.join()
        self._process = self._pipe = None


def _serve(pipe, spec: EnvSpec, ticks: int, seed: int) -> None:
    """The evaluation process: one env for the run, a rollout per Q-network received."""
    env = None
    try:
        while True:
            try:
                qnet = pickle.loads(pipe.recv_bytes())
            except EOFError:
                return
            try:
                if env is None:
                    env = spec.make_gym()
                pipe.send(("ok", greedy_rollout(qnet, spec, ticks, seed=seed, env=env)))
            except Exception as err:  # noqa: BLE001 - handed to the trainer, which raises it
                try:
                    pipe.send(("error", err))
                except Exception:  # noqa: BLE001 - an error that does not pickle
                    pipe.send(("error", RuntimeError(f"{type(err).__name__}: {err}")))
    finally:
        if env is not None:
            env.close()
