"""The estimator's figures: ``estimates.png`` and ``profile.png`` of ``campus-mod estimate``.

Drawn with matplotlib's Agg backend (imported on first use: a run without figures does not
pay for it) and written atomically (:func:`observer.io.atomic_write`).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from observer.io import atomic_write
from observer.rows import RELIABLE_EXPOSURE_S, reliable


def write_figures(estimates: pd.DataFrame, profile: pd.DataFrame, out_dir: str | Path,
                  n_profile_links: int = 4) -> list[Path]:
    """``estimates.png`` (rate and interval per link; estimates below the exposure rule of
    :func:`observer.rows.reliable` faded, unobserved links a grey cross at 0) and
    ``profile.png`` (the links with the most observations over time, paper Fig. 5),
    atomically."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir = Path(out_dir)
    written = []
    fig, ax = plt.subplots(figsize=(max(6.0, 0.18 * len(estimates)), 3.5))
    x = np.arange(len(estimates))
    r = estimates["rate_per_min"]
    rv = r.to_numpy(float)
    lo, hi = estimates["lower_per_min"].to_numpy(float), estimates["upper_per_min"].to_numpy(float)
    seen = np.isfinite(rv)
    sure = seen & reliable(estimates["exposure_s"].fillna(0.0))
    faint = seen & ~sure
    ax.errorbar(x[sure], rv[sure], yerr=[rv[sure] - lo[sure], hi[sure] - rv[sure]], fmt="o",
                ms=3, capsize=2, color="tab:blue",
                label=f"moving observer, reliable (>= {RELIABLE_EXPOSURE_S:g} s of exposure)")
    if faint.any():
        ax.errorbar(x[faint], rv[faint], yerr=[rv[faint] - lo[faint], hi[faint] - rv[faint]],
                    fmt="o", ms=3, mfc="white", capsize=1.5, lw=0.8, alpha=0.4,
                    color="tab:blue",
                    label=f"faded: < {RELIABLE_EXPOSURE_S:g} s of exposure (not reliable)")
    if (~seen).any():
        ax.scatter(x[~seen], np.zeros(int((~seen).sum())), marker="x", s=14, color="0.5",
                   label="not observed", clip_on=False, zorder=3)
    ax.set_xticks(list(x), estimates["link"], rotation=90, fontsize=6)
    ax.set_ylabel("arrival rate (ped/min)")
    # clip the axis to the estimates, not to the widest interval (a link seen for a second
    # has an upper bound of hundreds): bounds above it are cut, and the figure says so
    est = r.to_numpy(float)[np.isfinite(r.to_numpy(float))]
    top = max(1.0, 2.0 * float(np.quantile(est, 0.9)) if len(est) else 1.0)
    ax.set_ylim(0.0, top)
    cut = int((estimates["upper_per_min"] > top).sum())
    if cut:
        ax.text(0.01, 0.97, f"{cut} upper bound(s) above the axis are cut", fontsize=7,
                transform=ax.transAxes, va="top", color="0.35")
    ax.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    written.append(atomic_write(out_dir / "estimates.png",
                                lambda p: fig.savefig(p, dpi=120, format="png")))
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(7, 3.5))
    if len(profile):
        top = (estimates.sort_values(["observations", "link"], ascending=[False, True])
               ["link"].head(n_profile_links))
        for lk in top:
            p = profile.loc[profile["link"] == lk]
            t_min = p["time_s"] / 60.0
            ax.plot(t_min, p["rate_per_min"], label=lk)
            ax.fill_between(t_min, p["lower_per_min"], p["upper_per_min"], alpha=0.2)
        ax.legend(fontsize=7)
    ax.set_xlabel("time (min)")
    ax.set_ylabel("arrival rate (ped/min)")
    fig.tight_layout()
    written.append(atomic_write(out_dir / "profile.png",
                                lambda p: fig.savefig(p, dpi=120, format="png")))
    plt.close(fig)
    return written
