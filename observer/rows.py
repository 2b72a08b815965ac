"""Building output rows: the one home of turning (count, exposure, phi) into rates.

Both the whole-log estimate (:data:`ESTIMATE_COLUMNS`) and the time profile
(:data:`PROFILE_COLUMNS`) go through :func:`rate_columns`, so they share the interval
method, the confidence level and the over-dispersion rule.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pandas as pd
from scipy import special

from observer.config import ObserverConfig
from observer.detected_interval import detected_rate_interval
from observer.detection import RowDetection

METHOD = "moving_observer"
ESTIMATE_COLUMNS = ("link", "from_node", "to_node", "length_m", "method", "rate_per_min",
                    "lower_per_min", "upper_per_min", "count", "exposure_s", "observations",
                    "reliable")

#: The exposure rule (s) that makes an estimate *reliable*: with less, a link at the default
#: 1.62 ped/min holds about one expected walker or fewer (1.62 x 60 s / 60 = 1.6), so its
#: 0-or-1 count makes the rate 0 or several times the truth. The headline, estimates.csv's
#: ``reliable`` column, the figures and the view all apply it through :func:`reliable`.
RELIABLE_EXPOSURE_S = 60.0


def reliable(exposure_s: np.ndarray | pd.Series | float) -> np.ndarray:
    """Whether an estimate of ``exposure_s`` (s) meets :data:`RELIABLE_EXPOSURE_S`.

    Parameters
    ----------
    exposure_s : array_like, shape (n,)
        Exposure (s); NaN is not reliable.

    Returns
    -------
    ndarray of bool, shape (n,)

    Examples
    --------
    >>> reliable([0.0, 59.9, 60.0, 3600.0]).tolist()
    [False, False, True, True]
    """
    return np.asarray(exposure_s, dtype=float) >= RELIABLE_EXPOSURE_S
#: observations.csv: one accepted window per row. t_s observation time; t1_s, t2_s projected
#: window (s); x2_m, x1_m observed stretch (m); n walkers; speed_mps exposure speed; tau_s.
OBSERVATION_COLUMNS = ("link", "vehicle_id", "t_s", "t1_s", "t2_s", "x2_m", "x1_m", "n",
                       "speed_mps", "tau_s")
#: profile.csv: sliding-window estimate per link centred at time_s.
PROFILE_COLUMNS = ("link", "time_s", "rate_per_min", "lower_per_min", "upper_per_min",
                   "count", "exposure_s", "observations")
#: Appended to estimates.csv when a detection calibration corrects the rates: the rate and
#: bounds without the correction (per min).
UNCORRECTED_COLUMNS = ("uncorrected_rate_per_min", "uncorrected_lower_per_min",
                       "uncorrected_upper_per_min")


def rate_columns(count: np.ndarray, exposure_s: np.ndarray, phi: np.ndarray,
                 cfg: ObserverConfig, log_var: np.ndarray | None = None,
                 detection: RowDetection | None = None
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Rate and interval per minute of ``count`` in ``exposure_s`` (s).

    With ``cfg.ci_overdispersion`` the interval is that of ``count / phi`` counts in
    ``exposure_s / phi`` (quasi-Poisson, :mod:`observer.dispersion`); the rate is
    ``count / exposure_s`` either way. With ``cfg.detection`` the rate is divided by the
    detection probability and the interval widened for its uncertainty first
    (:func:`observer.detected_interval.detected_rate_interval`); ``detection`` (per row, from a
    calibration binned by stretch length) takes the place of ``cfg.detection`` then.

    ``log_var`` (per row): variance of the log of a factor the rate is multiplied by
    (the exposure speed, :mod:`observer.exposure`), independent of the count. Each side of
    the count's interval is widened on the log scale by adding the factor's share in
    quadrature, ``log(hi / r) -> sqrt(log(hi / r)^2 + z^2 log_var)`` with z the normal
    quantile of the confidence (delta method, as for a ratio of rates); a zero count keeps
    its lower bound 0 and multiplies its upper bound by ``exp(z sqrt(log_var))``. Rows with
    ``log_var = 0`` are unchanged bit for bit.
    """
    if not cfg.ci_overdispersion:
        phi = np.ones_like(np.asarray(exposure_s, float))
    det = cfg.detection if detection is None else detection
    r, lo, hi = detected_rate_interval(count / phi, exposure_s / phi, cfg.confidence,
                                       cfg.interval, det)
    if log_var is not None:
        lo, hi = widen_log(r, lo, hi, np.asarray(log_var, float), cfg.confidence)
    return r * 60.0, lo * 60.0, hi * 60.0


def widen_log(r: np.ndarray, lo: np.ndarray, hi: np.ndarray, log_var: np.ndarray,
              confidence: float) -> tuple[np.ndarray, np.ndarray]:
    """Widen the interval ``[lo, hi]`` around ``r`` by an independent log-scale variance
    (:func:`rate_columns`); rows with ``log_var == 0`` are returned unchanged."""
    r, lo, hi = (np.asarray(a, float) for a in (r, lo, hi))
    z2v = special.ndtri(0.5 + 0.5 * confidence) ** 2 * log_var
    on = z2v > 0
    if not on.any():
        return lo, hi
    lo, hi = lo.copy(), hi.copy()
    pos = on & (r > 0) & (lo > 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        lo[pos] = r[pos] * np.exp(-np.sqrt(np.log(r[pos] / lo[pos]) ** 2 + z2v[pos]))
        up = on & (r > 0)
        hi[up] = r[up] * np.exp(np.sqrt(np.log(hi[up] / r[up]) ** 2 + z2v[up]))
        zero = on & ~(r > 0) & np.isfinite(hi)
        hi[zero] = hi[zero] * np.exp(np.sqrt(z2v[zero]))
    return lo, hi


def estimate_rows(network, count: np.ndarray, exposure_s: np.ndarray,
                  observations: np.ndarray, phi: np.ndarray, cfg: ObserverConfig,
                  log_var: np.ndarray | None = None, detection: RowDetection | None = None
                  ) -> pd.DataFrame:
    """``estimates.csv`` rows: one per link in network order (:data:`ESTIMATE_COLUMNS`, and
    :data:`UNCORRECTED_COLUMNS` after them when ``cfg.detection`` corrects the rates);
    ``log_var`` and ``detection`` as in :func:`rate_columns`."""
    rate, lo, hi = rate_columns(count, exposure_s, phi, cfg, log_var, detection)
    links = list(network.links.values())
    df = pd.DataFrame({
        "link": [lk.id for lk in links],
        "from_node": [lk.from_node for lk in links],
        "to_node": [lk.to_node for lk in links],
        "length_m": network.lengths_m,
        "method": METHOD,
        "rate_per_min": rate, "lower_per_min": lo, "upper_per_min": hi,
        "count": count, "exposure_s": exposure_s, "observations": observations,
        "reliable": reliable(exposure_s),
    }, columns=list(ESTIMATE_COLUMNS))
    if cfg.detection is not None:
        raw = rate_columns(count, exposure_s, phi, replace(cfg, detection=None), log_var)
        for name, values in zip(UNCORRECTED_COLUMNS, raw, strict=True):
            df[name] = values
    return df


def profile_rows(link_ids: tuple[str, ...], link: np.ndarray, centre_s: np.ndarray,
                 count: np.ndarray, exposure_s: np.ndarray, observations: np.ndarray,
                 phi: np.ndarray, cfg: ObserverConfig, log_var: np.ndarray | None = None,
                 detection: RowDetection | None = None) -> pd.DataFrame:
    """``profile.csv`` rows (:data:`PROFILE_COLUMNS`), link-major; ``log_var`` and
    ``detection`` per row as in :func:`rate_columns` (a profile point takes its link's
    detection over the whole log)."""
    if len(link) == 0:
        return pd.DataFrame(columns=list(PROFILE_COLUMNS))
    rate, lo, hi = rate_columns(count, exposure_s, phi, cfg, log_var, detection)
    return pd.DataFrame({
        "link": np.array(link_ids, dtype=object)[link], "time_s": centre_s,
        "rate_per_min": rate, "lower_per_min": lo, "upper_per_min": hi,
        "count": count, "exposure_s": exposure_s, "observations": observations,
    }, columns=list(PROFILE_COLUMNS))
