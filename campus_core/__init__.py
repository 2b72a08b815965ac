"""What every package of the project shares and nothing else provides: named registries of
the components a user adds (:mod:`campus_core.registry`) and declarative config fields with
one validator (:mod:`campus_core.fields`).

It imports no other package of the project (and nothing beyond the standard library), so
``sumo_net``, ``fusion``, ``observer`` and ``campus_scenario`` may all import it without
breaking the one-way dependencies between them.
"""

from campus_core.fields import Interval, check_fields, param, spec_of
from campus_core.registry import PluginError, Registry, UnknownNameError

__all__ = ["Interval", "PluginError", "Registry", "UnknownNameError", "check_fields", "param",
           "spec_of"]
