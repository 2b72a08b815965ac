"""The association rules by name: DF in each reading of eq. 1, MLF with and without a gate.

:data:`ASSOCIATIONS` maps a name (``association.method`` in a scenario, the candidates of
:mod:`fusion.comparison`) to a factory that builds the rule from an
:class:`fusion.config.AssociationConfig`. The built-ins are registered by reference, so this
module imports none of them and the config reads the names for its choices without an import
cycle. A new rule is one factory and one registration line::

    from fusion.association_rules import ASSOCIATIONS

    ASSOCIATIONS.register("df_tight", lambda a: DistributedFusion(a.df_sigma_rad2, 0.1))

The readings (:mod:`fusion.association`'s docstring):

========================  ==========  ===================  ======================
name                      distance    hits                 gate
========================  ==========  ===================  ======================
``df``                    width       raw ``h`` per pair   ``df_gate_rad`` (speed)
``df_shared``             width       ``h / sum_box h``    ``df_gate_rad``
``df_centre``             centre      raw                  ``df_gate_rad``
``df_centre_shared``      centre      ``h / sum_box h``    ``df_gate_rad``
``mlf``                   width       1 to the best        ``mlf_gate_rad``
``mlf_nogate``            width       1 to the best        none (the paper's MLF)
========================  ==========  ===================  ======================

Each reading's hits add up over a track's life as ``association.hit_decay_s`` says (a raw sum
by default, :class:`fusion.tracker.HitTracker`).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

from campus_core.registry import Registry

if TYPE_CHECKING:
    from fusion.association import Associator
    from fusion.config import AssociationConfig, FusionPerceptionConfig

#: A rule factory: the association config in, an associator out.
AssociationFactory = Callable[["AssociationConfig"], "Associator"]

#: Association rule name -> factory; ``AssociationConfig.method`` chooses from these names.
ASSOCIATIONS: Registry[AssociationFactory] = Registry("association rule", group="associations")
ASSOCIATIONS.register("df", "fusion.association_factories:df",
                      summary="DF (eq. 1), width-aware edge distance, raw partial hits")
ASSOCIATIONS.register("mlf", "fusion.association_factories:mlf",
                      summary="MLF, best-aligned cluster within mlf_gate_rad")
ASSOCIATIONS.register("mlf_nogate", "fusion.association_factories:mlf_nogate",
                      summary="MLF as the paper states it: the best-aligned cluster, no gate")
ASSOCIATIONS.register("df_shared", "fusion.association_factories:df_shared",
                      summary="DF, width-aware distance, each box's hit shared h / sum h")
ASSOCIATIONS.register("df_centre", "fusion.association_factories:df_centre",
                      summary="DF, box edges against the cluster centre, raw partial hits")
ASSOCIATIONS.register("df_centre_shared", "fusion.association_factories:df_centre_shared",
                      summary="DF, box edges against the cluster centre, hits shared per box")

#: The rules every fusion perception accumulates side by side (run outputs' ``hits_<name>``
#: columns); the confirming ``association.method`` is added when it is not one of them.
SIDE_BY_SIDE = ("df", "mlf")


def build_associators(config: FusionPerceptionConfig) -> dict[str, Associator]:
    """The rules of :data:`SIDE_BY_SIDE` and ``config.association.method``, built from
    ``config.association``, in that order."""
    a = config.association
    names = [*SIDE_BY_SIDE, *([a.method] if a.method not in SIDE_BY_SIDE else [])]
    return {n: ASSOCIATIONS.get(n)(a) for n in names}
