"""Experiments above the learner: many runs from one study file, transfers between backends,
and what their runs add up to.

=================  ===============================================================================
module             what it holds
=================  ===============================================================================
``study``          study files (``train/studies/*.toml``): their keys, arms and plan of runs
``sweep``          running a study's runs on local worker processes or Ray (``traffic-dqn
                   sweep``), their result files and the summary
``recipes``        the recipes that a transfer or a study's arm trains with (a brain's recipe for
                   another backend, a recipe's training on a sand world)
``transfer``       a brain driven zero-shot in another backend, and fine-tuned there
                   (``traffic-dqn transfer``)
``statistics``     the learning table and the arms' table, with bootstrap intervals
``compare``        reward curves of several runs in one figure (``traffic-dqn compare``)
=================  ===============================================================================

This floor sits on :mod:`traffic_dqn.training` (which knows no backend) and
:mod:`traffic_dqn.backends`; only :mod:`traffic_dqn.cli` and :mod:`traffic_dqn.app` sit above it.
"""
