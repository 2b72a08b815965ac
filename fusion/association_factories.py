"""Factories of the registered association rules (:data:`fusion.association_rules.ASSOCIATIONS`):
each builds one reading of eq. 1 from an :class:`fusion.config.AssociationConfig`."""

from __future__ import annotations

from fusion.association import DistributedFusion, MaximumLikelihoodFusion
from fusion.config import AssociationConfig


def df(a: AssociationConfig) -> DistributedFusion:
    """DF, width-aware distance, raw partial hits (the reading used before the others)."""
    return DistributedFusion(a.df_sigma_rad2, a.df_gate_rad)


def df_shared(a: AssociationConfig) -> DistributedFusion:
    """DF, width-aware distance, each box's hit shared among its clusters."""
    return DistributedFusion(a.df_sigma_rad2, a.df_gate_rad, share=True)


def df_centre(a: AssociationConfig) -> DistributedFusion:
    """DF, each box vector against the cluster centre's bearing, raw partial hits."""
    return DistributedFusion(a.df_sigma_rad2, a.df_gate_rad, distance="centre")


def df_centre_shared(a: AssociationConfig) -> DistributedFusion:
    """DF, box vectors against the centre's bearing, hits shared per box."""
    return DistributedFusion(a.df_sigma_rad2, a.df_gate_rad, distance="centre", share=True)


def mlf(a: AssociationConfig) -> MaximumLikelihoodFusion:
    """MLF within ``mlf_gate_rad``."""
    return MaximumLikelihoodFusion(a.mlf_gate_rad)


def mlf_nogate(a: AssociationConfig) -> MaximumLikelihoodFusion:
    """MLF as the paper states it: the best-aligned cluster, no gate."""
    return MaximumLikelihoodFusion(float("inf"))
