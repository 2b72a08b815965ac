"""The paper's experiments (section V) as Monte Carlo studies: ``campus-mod experiment NAME``.

One module per study (``network``, ``single_link`` for ``visits`` and ``rates``, ``roc``,
``profile``), each defining an :class:`~campus_scenario.experiments.base.Experiment`; the
:mod:`~campus_scenario.experiments.studies` names them, and :mod:`.base` holds what they
share (one run -> rows through :mod:`campus_scenario.scenario_pipeline`, metrics, tables, figures).

Every experiment writes ``OUT/runs/`` (one file per run, resumable), ``OUT/results.csv``,
figures (PNG) and ``OUT/summary.md``; ``--quick`` shrinks runs and durations to CI size.
"""

from __future__ import annotations

from typing import Any

__all__ = ["experiment_command", "experiment_task", "get_experiment", "run_experiment"]


def __getattr__(name: str) -> Any:
    # the running machinery (pandas, the pipeline) loads only when used, so that the command
    # line can list the studies from the registry at once
    if name in __all__:
        from campus_scenario.experiments import core

        return getattr(core, name)
    raise AttributeError(f"module 'campus_scenario.experiments' has no attribute {name!r}")
