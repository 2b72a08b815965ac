"""The demand's time profile: piecewise-constant factors on every route's rate over a run.

Both ways of putting walkers into SUMO read it: the plain world's personFlows
(:func:`campus_scenario.demand.write_routes_file`, one flow per piece) and the realistic
walkers drawn one by one (:func:`campus_scenario.crowd.draw_crowd`).
"""

from __future__ import annotations

from campus_scenario.config import DemandConfig


def profile_pieces(demand: DemandConfig, duration_s: float) -> list[tuple[float, float, float]]:
    """``(begin_s, end_s, factor)`` of the time profile clipped to the run.

    Parameters
    ----------
    demand : DemandConfig
        Its ``profile``: pieces by start time (s after the warm-up); none: factor 1 throughout.
    duration_s : float
        Measured time of the run (s).
    """
    pieces = demand.profile or ()
    if not pieces:
        return [(0.0, duration_s, 1.0)]
    out = []
    for k, p in enumerate(pieces):
        end = pieces[k + 1].start_s if k + 1 < len(pieces) else duration_s
        end = min(end, duration_s)
        if end > p.start_s:
            out.append((p.start_s, end, p.factor))
    return out


def mean_factor(demand: DemandConfig, duration_s: float) -> float:
    """Time average of the profile factor over the run (dimensionless)."""
    return sum((e - b) * f for b, e, f in profile_pieces(demand, duration_s)) / duration_s
