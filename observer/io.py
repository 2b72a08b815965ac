"""Atomic writers for the estimator's outputs and its figures.

Every writer writes to a temporary file beside the target and then ``os.replace``s it, so
an interrupted run never leaves a half-written file. Floats use :data:`FLOAT_FORMAT`, so
the same result gives the same bytes.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pandas as pd

FLOAT_FORMAT = "%.9g"
#: The process's file-creation mask (read once: os.umask can only be read by setting it).
_UMASK = os.umask(0)
os.umask(_UMASK)


def atomic_write(path: str | Path, write: Callable[[Path], None]) -> Path:
    """Call ``write(tmp_path)`` then move the temporary file onto ``path``."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    os.chmod(tmp, 0o666 & ~_UMASK)  # mkstemp makes 0600: give the file the usual mode
    try:
        write(Path(tmp))
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def write_csv(df: pd.DataFrame, path: str | Path) -> Path:
    """Write ``df`` as CSV (no index, :data:`FLOAT_FORMAT`, empty cells for NaN), atomically."""
    return atomic_write(path, lambda p: df.to_csv(p, index=False, float_format=FLOAT_FORMAT,
                                                  lineterminator="\n"))


def write_estimates_csv(df: pd.DataFrame, path: str | Path) -> Path:
    """``estimates.csv`` (columns :data:`observer.estimate.ESTIMATE_COLUMNS`)."""
    return write_csv(df, path)


def write_observations_csv(df: pd.DataFrame, path: str | Path) -> Path:
    """``observations.csv`` (columns :data:`observer.estimate.OBSERVATION_COLUMNS`)."""
    return write_csv(df, path)


def write_profile_csv(df: pd.DataFrame, path: str | Path) -> Path:
    """``profile.csv`` (columns :data:`observer.estimate.PROFILE_COLUMNS`)."""
    return write_csv(df, path)


def write_figures(estimates: pd.DataFrame, profile: pd.DataFrame, out_dir: str | Path,
                  n_profile_links: int = 4) -> list[Path]:
    """``estimates.png`` (rate and interval per link) and ``profile.png`` (the links with the
    most observations over time, paper Fig. 5), atomically."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir = Path(out_dir)
    written = []
    fig, ax = plt.subplots(figsize=(max(6.0, 0.18 * len(estimates)), 3.5))
    x = range(len(estimates))
    r = estimates["rate_per_min"]
    ax.errorbar(x, r, yerr=[r - estimates["lower_per_min"], estimates["upper_per_min"] - r],
                fmt="o", ms=3, capsize=2, label="moving observer")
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
