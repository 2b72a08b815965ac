"""Figures of a run: per-link rates with CIs for the three methods (paper Fig. 7) and a map."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from campus_scenario.outputs import atomic_write
from sumo_net.network import PedestrianNetwork

COLORS = {"moving_observer": "tab:blue", "stationary_counter": "tab:red",
          "ground_truth": "black"}


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_link_rates(est: pd.DataFrame, path: Path, title: str = "") -> None:
    """Per-link estimate and CI of each method (moving observer, counter, truth)."""
    plt = _plt()
    links = list(dict.fromkeys(est["link"]))
    x = np.arange(len(links))
    fig, ax = plt.subplots(figsize=(max(8, 0.22 * len(links)), 4.2))
    offsets = {"moving_observer": -0.2, "stationary_counter": 0.2, "ground_truth": 0.0}
    for method, g in est.groupby("method", sort=False):
        g = g.set_index("link").reindex(links)
        r = g["rate_per_min"].to_numpy(float)
        lo, hi = g["lower_per_min"].to_numpy(float), g["upper_per_min"].to_numpy(float)
        xo = x + offsets.get(method, 0.0)
        if method == "ground_truth":
            ax.scatter(xo, r, marker="_", s=120, color=COLORS[method], label="ground truth",
                       zorder=3)
            continue
        ok = np.isfinite(lo) & np.isfinite(hi)
        ax.errorbar(xo[ok], r[ok], yerr=[r[ok] - lo[ok], hi[ok] - r[ok]], fmt="o", ms=3,
                    lw=1, capsize=2, color=COLORS.get(method), label=method.replace("_", " "))
    ax.set_xticks(x, links, rotation=90, fontsize=6)
    ax.set_ylabel("arrival rate (ped/min)")
    ax.set_xlim(-1, len(links))
    # links seen for a few seconds have huge upper bounds: keep the scale of the rates
    truth = est.loc[est["method"] == "ground_truth", "rate_per_min"].to_numpy(float)
    top = 4.0 * float(np.nanmax(truth)) if np.isfinite(truth).any() else None
    ax.set_ylim(0, top)
    if top is not None and np.nanmax(est["upper_per_min"].to_numpy(float), initial=0) > top:
        ax.text(0.01, 0.97, "upper bounds above the axis are cut", transform=ax.transAxes,
                fontsize=7, va="top", color="0.4")
    ax.grid(axis="y", alpha=0.3)
    ax.legend(fontsize=8, loc="upper right")
    if title:
        ax.set_title(title, fontsize=9)
    fig.tight_layout()
    atomic_write(path, lambda p: fig.savefig(p, dpi=130, format="png"))
    plt.close(fig)


def plot_rate_map(net: PedestrianNetwork, est: pd.DataFrame, path: Path,
                  poses: pd.DataFrame | None = None, method: str = "moving_observer") -> None:
    """The network with each directed link coloured by its estimated rate (ped/min).

    The two links of a path are drawn side by side (offset to the right of their direction).
    """
    plt = _plt()
    from matplotlib.collections import LineCollection

    g = est[est["method"] == method].set_index("link")
    fig, ax = plt.subplots(figsize=(8, 7))
    for b in net.buildings:
        xs, ys = b.exterior.xy
        ax.fill(xs, ys, color="0.85", lw=0)
    segs, vals = [], []
    for lk in net.links.values():
        off = lk.geometry.offset_curve(-2.5)
        segs.append(np.asarray(off.coords))
        vals.append(g["rate_per_min"].get(lk.id, np.nan))
    v = np.asarray(vals, dtype=float)
    seen = np.isfinite(v)
    ax.add_collection(LineCollection([sg for sg, ok in zip(segs, seen, strict=True) if not ok],
                                     colors="0.6", linewidths=1.5, linestyles="dotted"))
    lc = LineCollection([sg for sg, ok in zip(segs, seen, strict=True) if ok], array=v[seen],
                        cmap="viridis", linewidths=3)
    ax.add_collection(lc)
    fig.colorbar(lc, ax=ax, label=f"{method.replace('_', ' ')} rate (ped/min)", shrink=0.8)
    for n, (x, y) in net.nodes.items():
        ax.annotate(n, (x, y), fontsize=7, ha="center", va="center",
                    bbox={"boxstyle": "circle,pad=0.2", "fc": "white", "lw": 0.5})
    if poses is not None and len(poses):
        ax.plot(poses["x_m"].to_numpy()[::20], poses["y_m"].to_numpy()[::20], ".", ms=0.5,
                color="tab:orange", alpha=0.4)
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_title("directed links drawn on their right-hand side; dotted: not observed",
                 fontsize=8)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    fig.tight_layout()
    atomic_write(path, lambda p: fig.savefig(p, dpi=130, format="png"))
    plt.close(fig)
