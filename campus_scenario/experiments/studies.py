"""The studies ``campus-mod experiment`` knows: name -> where it is defined.

Kept free of imports so that the command line can list the studies without loading them.
Each entry is ``module:ATTRIBUTE``, an :class:`campus_scenario.experiments.base.Experiment`.
"""

from __future__ import annotations

STUDIES: dict[str, str] = {
    "network": "campus_scenario.experiments.network_study:EXPERIMENT",
    "visits": "campus_scenario.experiments.single_link:VISITS_EXPERIMENT",
    "rates": "campus_scenario.experiments.single_link:RATES_EXPERIMENT",
    "roc": "campus_scenario.experiments.roc:EXPERIMENT",
    "profile": "campus_scenario.experiments.profile_study:EXPERIMENT",
    "policy": "campus_scenario.experiments.policy_study:EXPERIMENT",
    "pedestrian-models": "campus_scenario.experiments.pedmodel_study:EXPERIMENT",
}
