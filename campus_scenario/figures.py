"""Figures of a run: per-link rates with CIs for the three methods (paper Fig. 7) and a map.

Both figures scale to imported campuses of thousands of links: the map draws every link,
building and node as one collection each (no per-link shapely offsets, which also fail on
degenerate lines), and the rate figure shows at most :data:`MAX_RATE_LINKS` links (the ones
with the widest moving-observer intervals, i.e. the least certain) beside an estimate-versus-
truth scatter of all links. :func:`write_run_figures` draws both and turns any figure error
into a warning, so a figure can never cost a run its other outputs.
"""

from __future__ import annotations

import contextlib
import os
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from campus_scenario.certainty import (
    COLOUR_QUANTILE,
    RELIABLE_EXPOSURE_S,
    colour_top,
    low_exposure_text,
    reliable,
    scale_text,
)
from campus_scenario.writers import RunRecord, RunSetup, Writer
from observer.io import atomic_write
from sumo_net.network import PedestrianNetwork

COLORS = {"moving_observer": "tab:blue", "stationary_counter": "tab:red",
          "ground_truth": "black"}

#: Links drawn one by one in the rate figure; beyond this, the widest intervals are shown.
MAX_RATE_LINKS = 80

#: Nodes labelled with their id on the map; beyond this, nodes are plain dots.
MAX_NODE_LABELS = 60

#: Upper end of the map's colour scale: this quantile of the reliable rates
#: (:mod:`campus_scenario.certainty`, the rule the view shares).
COLOR_QUANTILE = COLOUR_QUANTILE

#: The figures of a run, in the order they are drawn.
RUN_FIGURES: tuple[str, ...] = ("rates.png", "map.png")

#: Directed links are drawn this far (m) to the right of their centre line, so that the two
#: links of a path sit side by side.
LINK_OFFSET_M = 2.5


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _errorbars(ax, y: np.ndarray, est: pd.DataFrame, links: list[str]) -> None:
    """Each method's rate and interval per link, one row per link (``y``): reliable estimates
    solid, the others faded and hollow, links a method did not observe as a grey cross at 0."""
    offsets = {"moving_observer": -0.22, "stationary_counter": 0.22, "ground_truth": 0.0}
    for method, g in est.groupby("method", sort=False):
        g = g.drop_duplicates("link").set_index("link").reindex(links)
        r = g["rate_per_min"].to_numpy(float)
        lo, hi = g["lower_per_min"].to_numpy(float), g["upper_per_min"].to_numpy(float)
        yo = y + offsets.get(method, 0.0)
        name = method.replace("_", " ")
        if method == "ground_truth":
            ax.scatter(r, yo, marker="|", s=120, color=COLORS[method], label="ground truth",
                       zorder=3)
            continue
        ok = np.isfinite(lo) & np.isfinite(hi) & np.isfinite(r)
        sure = ok & reliable(np.nan_to_num(_exposure(g), nan=0.0))
        faint = ok & ~sure
        color = COLORS.get(method)
        ax.errorbar(r[sure], yo[sure], xerr=[r[sure] - lo[sure], hi[sure] - r[sure]], fmt="o",
                    ms=3, lw=1, capsize=2, color=color, label=name)
        if faint.any():
            ax.errorbar(r[faint], yo[faint], xerr=[r[faint] - lo[faint], hi[faint] - r[faint]],
                        fmt="o", ms=3, mfc="white", lw=0.8, capsize=1.5, color=color,
                        alpha=0.4, label=f"{name}, {low_exposure_text()}")
        none = ~np.isfinite(r)
        if none.any():
            ax.scatter(np.zeros(int(none.sum())), yo[none], marker="x", s=14, color="0.5",
                       label=f"{name}: not observed", zorder=3, clip_on=False)


def widest_links(est: pd.DataFrame, n: int, method: str = "moving_observer") -> list[str]:
    """The ``n`` links with the widest finite ``method`` intervals (then the rest in network
    order), in network order."""
    order = list(dict.fromkeys(est["link"]))
    g = est[est["method"] == method].drop_duplicates("link").set_index("link")
    width = (g["upper_per_min"] - g["lower_per_min"]).reindex(order).to_numpy(float)
    width = np.where(np.isfinite(width), width, -np.inf)
    pick = set(np.asarray(order, dtype=object)[np.argsort(-width, kind="stable")[:n]])
    return [lid for lid in order if lid in pick]


@dataclass
class RateAxes:
    """The part of the rate figure that depends only on the network's links: the figure and
    its axes, and (up to ``max_links`` links) the y ticks labelled with the link ids.

    Built before the estimates exist (:func:`rate_axes`) and used once by
    :func:`plot_link_rates`.
    """

    links: list[str]
    max_links: int
    fig: Any
    ax: Any
    sc: Any


#: Height (in) of one link's row in the rate figure: three 7-point labels' worth.
ROW_IN = 0.16


def _label_links(ax, links: list[str]) -> None:
    y = np.arange(len(links))
    ax.set_yticks(y, links, fontsize=7)
    ax.set_ylim(len(links) - 0.5, -0.5)  # the first link on top
    ax.set_xlabel("arrival rate (ped/min)")


def rate_axes(links: list[str], max_links: int = MAX_RATE_LINKS) -> RateAxes:
    """The rate figure's axes for ``links`` (in network order), ready for the estimates:
    one row per link (its id a readable tick label), rates along x."""
    plt = _plt()
    links = list(links)
    sc = None
    rows = min(len(links), max_links)
    height = max(4.0, ROW_IN * rows + 1.6)
    if len(links) > max_links:
        fig, (ax, sc) = plt.subplots(1, 2, figsize=(12.0, height),
                                     gridspec_kw={"width_ratios": [7.0, 4.5]})
    else:
        fig, ax = plt.subplots(figsize=(7.5, height))
        _label_links(ax, links)
    return RateAxes(links, max_links, fig, ax, sc)


def plot_link_rates(est: pd.DataFrame, path: Path, title: str = "",
                    max_links: int = MAX_RATE_LINKS, axes: RateAxes | None = None) -> None:
    """Per-link estimate and CI of each method (moving observer, counter, truth).

    Up to ``max_links`` links, one row each (the link's id at its left). With more links the
    figure shows the ``max_links`` links with the widest moving-observer intervals, and beside
    them every link's estimate against its true rate, so its size does not grow with the
    network. Estimates that are not reliable (:mod:`campus_scenario.certainty`) are drawn
    faded and hollow, links a method did not observe as a grey cross at 0.

    ``axes`` (from :func:`rate_axes` for the links of ``est``, in its order) is used instead
    of building them here; the figure is the same, byte for byte.
    """
    plt = _plt()
    all_links = list(dict.fromkeys(est["link"]))
    if axes is not None and (axes.links != all_links or axes.max_links != max_links):
        plt.close(axes.fig)
        axes = None
    axes = axes or rate_axes(all_links, max_links)
    fig, ax, sc = axes.fig, axes.ax, axes.sc
    many = sc is not None
    links = widest_links(est, max_links) if many else all_links
    y = np.arange(len(links))
    _errorbars(ax, y, est, links)
    if many:  # the ticks name the links shown, known only now
        _label_links(ax, links)
    # links seen for a few seconds have huge upper bounds: keep the scale of the rates
    truth = est.loc[est["method"] == "ground_truth", "rate_per_min"].to_numpy(float)
    top = 4.0 * float(np.nanmax(truth)) if np.isfinite(truth).any() else None
    if top is not None and not top > 0:
        top = None
    ax.set_xlim(0, top)
    if top is not None and np.nanmax(est["upper_per_min"].to_numpy(float), initial=0) > top:
        ax.text(0.99, 1.0, "bounds beyond the axis are cut", transform=ax.transAxes,
                fontsize=7, va="bottom", ha="right", color="0.4")
    ax.grid(axis="x", alpha=0.3)
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.6 / ax.figure.get_figheight()
                                                               - 0.02), ncol=2, frameon=False)
    if many:
        ax.set_title(f"{len(links)} of {len(all_links)} links: the widest moving-observer "
                     "intervals", fontsize=8)
        t = est[est["method"] == "ground_truth"].drop_duplicates("link").set_index("link")
        for method in ("moving_observer", "stationary_counter"):
            g = est[est["method"] == method].drop_duplicates("link").set_index("link")
            tr = t["rate_per_min"].reindex(g.index).to_numpy(float)
            sc.scatter(tr, g["rate_per_min"].to_numpy(float), s=4, alpha=0.5,
                       color=COLORS[method], label=method.replace("_", " "))
        lim = top or 1.0
        sc.plot([0, lim], [0, lim], color="black", lw=0.8)
        sc.set_xlim(0, lim)
        sc.set_ylim(0, lim)
        sc.set_xlabel("true rate (ped/min)")
        sc.set_ylabel("estimate (ped/min)")
        sc.set_title(f"all {len(all_links)} links", fontsize=8)
        sc.legend(fontsize=7, loc="upper left")
    if title:
        fig.suptitle(title, fontsize=9) if many else ax.set_title(title, fontsize=9)
    fig.tight_layout()
    atomic_write(path, lambda p: fig.savefig(p, dpi=130, format="png"))
    plt.close(fig)


def offset_right(coords: np.ndarray, d_m: float) -> np.ndarray:
    """A polyline moved ``d_m`` to the right of its direction, vertex by vertex.

    Each vertex moves along the mean of its adjacent segments' right normals (no mitre
    correction: at the small offsets of a map drawing that is invisible). Zero-length
    segments get no normal; a line without any length is returned unchanged.

    Parameters
    ----------
    coords : ndarray, shape (m, 2)
    d_m : float

    Returns
    -------
    ndarray, shape (m, 2)
    """
    pts = np.asarray(coords, dtype=float)[:, :2]
    if len(pts) < 2:
        return pts
    seg = np.diff(pts, axis=0)
    length = np.hypot(seg[:, 0], seg[:, 1])
    ok = length > 1e-9
    if not ok.any():
        return pts
    nrm = np.zeros_like(seg)
    nrm[ok] = np.column_stack([seg[ok, 1], -seg[ok, 0]]) / length[ok, None]
    vert = np.zeros_like(pts)
    vert[:-1] += nrm
    vert[1:] += nrm
    size = np.hypot(vert[:, 0], vert[:, 1])
    good = size > 1e-9
    vert[good] /= size[good, None]
    return pts + d_m * vert


@dataclass
class MapAxes:
    """The part of the map that depends only on the network: the figure and its axes with
    the buildings drawn, and every link's line offset to its right-hand side (network
    order). Built before the estimates exist (:func:`map_axes`) and used once by
    :func:`plot_rate_map`."""

    net: PedestrianNetwork
    fig: Any
    ax: Any
    segs: list[np.ndarray]


def map_axes(net: PedestrianNetwork) -> MapAxes:
    """The map's axes for ``net``, ready for the estimates."""
    plt = _plt()
    from matplotlib.collections import PolyCollection

    fig, ax = plt.subplots(figsize=(8, 7))
    if net.buildings:
        ax.add_collection(PolyCollection(
            [np.asarray(b.exterior.coords)[:, :2] for b in net.buildings],
            facecolors="0.85", edgecolors="none"))
    segs = [offset_right(np.asarray(lk.geometry.coords), LINK_OFFSET_M)
            for lk in net.links.values()]
    return MapAxes(net, fig, ax, segs)


def _midpoint(coords: np.ndarray) -> np.ndarray:
    """The point half way along a polyline (m), shape (2,)."""
    pts = np.asarray(coords, dtype=float)[:, :2]
    seg = np.hypot(*np.diff(pts, axis=0).T)
    total = float(seg.sum())
    if len(pts) < 2 or not total > 0:
        return pts[0]
    cum = np.r_[0.0, np.cumsum(seg)]
    return np.array([np.interp(total / 2, cum, pts[:, 0]), np.interp(total / 2, cum, pts[:, 1])])


def _exposure(df: pd.DataFrame) -> np.ndarray:
    """The rows' exposure (s); a table without the column (a bare rate table) counts as
    fully exposed."""
    if "exposure_s" in df.columns:
        return df["exposure_s"].to_numpy(float)
    return np.full(len(df), np.inf)


def plot_rate_map(net: PedestrianNetwork, est: pd.DataFrame, path: Path,
                  poses: pd.DataFrame | None = None, method: str = "moving_observer",
                  quantile: float = COLOR_QUANTILE, axes: MapAxes | None = None) -> None:
    """The network with each directed link coloured by its estimated rate (ped/min).

    The two links of a path are drawn side by side (offset to the right of their direction).
    The colour scale is the one of :mod:`campus_scenario.certainty` (shared with the view):
    0 to the ``quantile`` of the reliable rates of every method in ``est``. Links whose
    estimate is not reliable (too little exposure) are drawn thin, dashed and faded; links
    above the scale's top are drawn in the top colour and marked with a red triangle at their
    middle; links without an estimate are grey and dotted. The legend states each rule.

    ``axes`` (from :func:`map_axes` for ``net``) is used instead of building them here; the
    figure is the same, byte for byte.
    """
    plt = _plt()
    from matplotlib.collections import LineCollection
    from matplotlib.lines import Line2D

    g = est[est["method"] == method].drop_duplicates("link").set_index("link")
    if axes is not None and axes.net is not net:
        plt.close(axes.fig)
        axes = None
    axes = axes or map_axes(net)
    fig, ax, segs = axes.fig, axes.ax, axes.segs
    ids = net.link_ids
    v = g["rate_per_min"].reindex(ids).to_numpy(float)
    e = pd.Series(_exposure(g), index=g.index).reindex(ids).to_numpy(float)
    seen = np.isfinite(v)
    sure = seen & reliable(np.nan_to_num(e, nan=0.0, posinf=np.inf))
    faint = seen & ~sure
    vmax = colour_top(est["rate_per_min"].to_numpy(float), _exposure(est), quantile)

    def pick(mask: np.ndarray) -> list[np.ndarray]:
        return [sg for sg, ok in zip(segs, mask, strict=True) if ok]

    wide = 3 if len(net.links) <= 500 else 1.2
    ax.add_collection(LineCollection(pick(~seen), colors="0.6", linewidths=1.5,
                                     linestyles="dotted"))
    lc_faint = LineCollection(pick(faint), array=np.minimum(v[faint], vmax), cmap="viridis",
                              linewidths=max(wide / 2.5, 0.8), linestyles=(0, (2, 1.5)),
                              alpha=0.35)
    lc_faint.set_clim(0.0, vmax)
    ax.add_collection(lc_faint)
    lc = LineCollection(pick(sure), array=np.minimum(v[sure], vmax), cmap="viridis",
                        linewidths=wide)
    lc.set_clim(0.0, vmax)
    ax.add_collection(lc)
    high = sure & (v > vmax)
    if high.any():
        mids = np.array([_midpoint(sg) for sg in pick(high)])
        ax.plot(mids[:, 0], mids[:, 1], "^", color="tab:red", ms=4, ls="none")
    fig.colorbar(lc, ax=ax, label=f"{method.replace('_', ' ')} rate (ped/min)", shrink=0.8,
                 extend="max" if (seen & (v > vmax)).any() else "neither")
    mid = plt.get_cmap("viridis")(0.6)
    handles = [Line2D([], [], color=mid, lw=wide,
                      label=f"reliable: >= {RELIABLE_EXPOSURE_S:g} s of exposure "
                      f"({int(sure.sum())})"),
               Line2D([], [], color=mid, lw=max(wide / 2.5, 0.8), ls=(0, (2, 1.5)), alpha=0.35,
                      label=f"{low_exposure_text()} ({int(faint.sum())})"),
               Line2D([], [], color="0.6", lw=1.5, ls="dotted",
                      label=f"not observed ({int((~seen).sum())})")]
    if high.any():
        handles.append(Line2D([], [], color="tab:red", marker="^", ls="none", ms=4,
                              label=f"reliable, above the scale's top ({int(high.sum())})"))
    ax.legend(handles=handles, fontsize=7, loc="upper left", bbox_to_anchor=(0.0, -0.08),
              ncol=2, frameon=False)
    xy = np.array(list(net.nodes.values()), dtype=float).reshape(-1, 2)
    if len(net.nodes) <= MAX_NODE_LABELS:
        for n, (x, y) in net.nodes.items():
            ax.annotate(n, (x, y), fontsize=7, ha="center", va="center",
                        bbox={"boxstyle": "circle,pad=0.2", "fc": "white", "lw": 0.5})
    elif len(xy):
        ax.plot(xy[:, 0], xy[:, 1], ".", color="black", ms=2, ls="none")
    if poses is not None and len(poses):
        ax.plot(poses["x_m"].to_numpy()[::20], poses["y_m"].to_numpy()[::20], ".", ms=0.5,
                color="tab:orange", alpha=0.4)
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_title(f"{scale_text(vmax, quantile)}\ndirected links drawn on the right-hand side "
                 "of their direction", fontsize=8)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    fig.tight_layout()
    atomic_write(path, lambda p: fig.savefig(p, dpi=130, format="png"))
    plt.close(fig)


def prepare_run_figures(net: PedestrianNetwork) -> dict[str, Any]:
    """What of the run's figures depends only on ``net``, built ahead (figure name ->
    :class:`RateAxes` or :class:`MapAxes`), for :func:`write_run_figures`."""
    return {"rates.png": rate_axes(net.link_ids), "map.png": map_axes(net)}


def warm_up() -> None:
    """Draw both run figures once, small, into a temporary folder, and forget them.

    The first figure a process draws pays for loading fonts and glyphs, the PNG writer and
    matplotlib's lazily built parts; a process that will draw the run's figures later does
    that here, while it would otherwise wait. The drawn figures leave no state that changes
    later figures: those are the same, byte for byte.
    """
    import tempfile

    net = PedestrianNetwork.from_polylines({"A": (0.0, 0.0), "B": (50.0, 0.0)},
                                           [("A", "B")])
    ids = net.link_ids
    r = np.ones(len(ids))
    est = pd.concat([pd.DataFrame({"link": ids, "method": m, "rate_per_min": r * f,
                                   "lower_per_min": r * lo, "upper_per_min": r * hi,
                                   "exposure_s": r * 600.0})
                     for m, f, lo, hi in (("moving_observer", 2.0, 1.0, 9.0),
                                          ("stationary_counter", 1.0, 0.5, 1.5),
                                          ("ground_truth", 1.0, np.nan, np.nan))],
                    ignore_index=True)
    poses = pd.DataFrame({"x_m": [0.0, 50.0] * 20, "y_m": [0.0, 0.0] * 20})
    with tempfile.TemporaryDirectory(prefix="campus-mod-warm-up-") as tmp:
        write_run_figures(net, est, Path(tmp), title="warm-up: 1 min, seed 0", poses=poses,
                          warn=lambda m: None)


def write_run_figures(net: PedestrianNetwork, est: pd.DataFrame, out: Path, title: str = "",
                      poses: pd.DataFrame | None = None,
                      warn: Callable[[str], None] | None = None,
                      only: tuple[str, ...] = RUN_FIGURES,
                      prepared: dict[str, Any] | None = None) -> list[str]:
    """Draw ``rates.png`` and ``map.png`` into ``out``; a figure that fails is skipped.

    Parameters
    ----------
    net, est, poses
        As for :func:`plot_rate_map`.
    out : Path
        Output directory.
    title : str
        Title of the rate figure.
    warn : callable, optional
        Called with each failure message (default: :func:`warnings.warn`).
    only : tuple of str
        Draw only these of :data:`RUN_FIGURES`.
    prepared : dict, optional
        From :func:`prepare_run_figures` for ``net`` (each entry is used at most once).

    Returns
    -------
    list of str
        One line per figure that could not be drawn (``"map.png not written: ..."``); the
        other outputs of the run are unaffected.
    """
    problems: list[str] = []
    ready = dict(prepared or {})
    jobs: list[tuple[str, Callable[[], None]]] = [
        ("rates.png", lambda: plot_link_rates(est, out / "rates.png", title=title,
                                              axes=ready.pop("rates.png", None))),
        ("map.png", lambda: plot_rate_map(net, est, out / "map.png", poses=poses,
                                          axes=ready.pop("map.png", None))),
    ]
    for name, job in jobs:
        if name not in only:
            continue
        try:
            job()
        except Exception as exc:  # a figure must never cost the run its other outputs
            _plt().close("all")
            msg = f"{name} not written: {type(exc).__name__}: {exc}"
            problems.append(msg)
            (warn or (lambda m: warnings.warn(m, RuntimeWarning, stacklevel=3)))(msg)
    return problems


def _figure_child(net: PedestrianNetwork, conn: Any, parent_end: Any, parent_pid: int) -> None:
    """The forked drawing process: import matplotlib at once, warm it up and build the
    network's part of the figures (while the parent simulates), then, for the one job it is
    sent, draw the first figure itself and every other one in a
    fork of itself (matplotlib already imported), side by side, and send back the problems.

    ``parent_end`` is the parent's end of the pipe, inherited by the fork: closed at once, so
    that the parent's death reaches this child as the end of its pipe (and, on Linux, as
    SIGKILL too).
    """
    import json
    import signal

    from campus_scenario.outdir import close_inherited_locks
    from campus_scenario.task_batch import _die_with_parent

    parent_end.close()
    close_inherited_locks()
    _die_with_parent(parent_pid)  # also ignores SIGINT: Ctrl-C is the parent's to handle
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    prepared: dict[str, Any] = {}
    # while the parent simulates: matplotlib imported, warmed up, the network's part of the
    # figures built (a failure here shows up when drawing)
    with contextlib.suppress(Exception):
        _plt()
        warm_up()
        prepared = prepare_run_figures(net)
    try:
        est, out, title, poses = conn.recv()
    except (EOFError, OSError):  # the parent went away or needs no figures
        return

    def draw(name: str) -> list[str]:
        return write_run_figures(net, est, out, title=title, poses=poses, warn=lambda m: None,
                                 only=(name,), prepared=prepared)

    first, *rest = RUN_FIGURES
    forks = []
    for name in rest:
        r, w = os.pipe()
        pid = os.fork()
        if pid == 0:  # a grandchild: draws one figure, writes its problems, leaves at once
            try:
                os.close(r)
                _die_with_parent(os.getppid())
                os.write(w, json.dumps(draw(name)).encode())
            finally:
                os._exit(0)
        os.close(w)
        forks.append((name, pid, r))
    problems = {first: draw(first)}
    for name, pid, r in forks:
        with os.fdopen(r, "rb") as f:
            data = f.read()
        os.waitpid(pid, 0)
        problems[name] = (json.loads(data) if data else
                          [f"{name} not written: its drawing process ended without a result"])
    with contextlib.suppress(OSError):
        conn.send([m for name in RUN_FIGURES for m in problems[name]])


class FigureProcess:
    """:func:`write_run_figures` in a child process forked before the simulation.

    The child imports matplotlib while SUMO runs in the parent (matplotlib costs about half a
    second to import), and draws the figures side by side (one in a fork of itself) while the
    parent writes its tables: the figures leave the run's critical path but for the slower
    one's drawing. It is forked before libsumo starts (it never touches SUMO) and ends when
    the parent closes it or goes away. Where ``fork`` is unavailable, or the child fails, the
    figures are drawn in this process: the files and problems are the same.

    Parameters
    ----------
    net : PedestrianNetwork
        The run's network (the child inherits it).

    Examples
    --------
    >>> with FigureProcess(net) as figs:  # doctest: +SKIP
    ...     ...  # simulate
    ...     figs.submit(est, out, title, poses)
    ...     ...  # write the tables
    ...     problems = figs.result(warn=print)
    """

    def __init__(self, net: PedestrianNetwork) -> None:
        self.net = net
        self._conn: Any = None
        self._proc: Any = None
        self._sent = False
        self._job: tuple[pd.DataFrame, Path, str, pd.DataFrame | None] | None = None

    @property
    def _procs(self) -> list[Any]:
        return [self._proc] if self._proc is not None else []

    def __enter__(self) -> FigureProcess:
        import multiprocessing as mp

        if "fork" in mp.get_all_start_methods():
            ctx = mp.get_context("fork")
            parent, child = ctx.Pipe()
            self._proc = ctx.Process(target=_figure_child,
                                     args=(self.net, child, parent, os.getpid()),
                                     name="campus-mod-figures", daemon=True)
            self._proc.start()
            child.close()
            self._conn = parent
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def submit(self, est: pd.DataFrame, out: Path, title: str = "",
               poses: pd.DataFrame | None = None) -> None:
        """Hand the child the run's estimates (it starts drawing at once)."""
        self._job = (est, out, title, poses)
        self._sent = False
        if self._conn is not None:
            try:
                self._conn.send(self._job)
                self._sent = True
            except (OSError, ValueError):  # the child is gone: drawn here
                pass

    def result(self, warn: Callable[[str], None] | None = None) -> list[str]:
        """Wait for the figures; the problems (in :data:`RUN_FIGURES` order), each also passed
        to ``warn``."""
        if self._job is None:
            raise RuntimeError("FigureProcess.result() before submit()")
        problems: list[str] | None = None
        if self._sent:
            try:
                problems = self._conn.recv()
            except (EOFError, OSError):  # the child died: drawn here
                problems = None
        if problems is None:
            est, out, title, poses = self._job
            problems = write_run_figures(self.net, est, out, title=title, poses=poses,
                                         warn=lambda m: None)
        for m in problems:
            (warn or (lambda m: warnings.warn(m, RuntimeWarning, stacklevel=3)))(m)
        return problems

    def close(self) -> None:
        """End the child (idempotent)."""
        if self._conn is not None:
            self._conn.close()
            self._conn = None
        if self._proc is not None:
            self._proc.join(timeout=1.0)
            if self._proc.is_alive():
                self._proc.kill()
                self._proc.join()
            self._proc = None


class FigureWriter(Writer):
    """rates.png and map.png of a run (:data:`RUN_FIGURES`), drawn in a child process
    (:class:`FigureProcess`) forked before the simulation, while the tables are written; a
    figure that fails is a warning and summary.json's ``figure_problems``."""

    def __init__(self) -> None:
        self._figs: FigureProcess | None = None

    def start(self, setup: RunSetup) -> None:
        """Fork the drawing process (before SUMO and any server thread start)."""
        self._figs = setup.stack.enter_context(FigureProcess(setup.net))

    def write(self, record: RunRecord) -> None:
        figs = self._figs
        if figs is None:  # not started: drawn in this process when the summary is settled
            figs = self._figs = FigureProcess(record.net)
        cfg, sim = record.cfg, record.sim
        figs.submit(record.estimates, record.out,
                    title=f"{cfg.name}: {sim.measured_s / 60:.0f} min, seed {cfg.seed}",
                    poses=sim.poses)
        record.defer_summary("figure_problems", lambda: figs.result(warn=record.warn))
