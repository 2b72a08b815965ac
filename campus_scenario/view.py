"""``campus-mod view``: one self-contained, offline HTML map of a run's estimates.

The page draws the network on a ``<canvas>`` (plain JavaScript, no library, no map tiles, no
network access), every directed link on the right-hand side of its direction and coloured by
its estimated arrival rate, with

- a switch between the methods of ``estimates.csv`` (moving observer, stationary counter,
  ground truth);
- the interval, count and exposure of a link on hover (click pins it);
- a time slider over the sliding-window profile: ``profile.csv`` for the moving observer and
  the same windows summed from ``counters.csv`` for the stationary counter (ground truth is
  the configured rate and has no profile);
- the shuttles' trails from ``poses.csv``, decimated to one pose per vehicle and
  :data:`TRAIL_STEP_S`, and their positions at the slider's time.

The same page, fed by server-sent events instead of embedded estimates, is the live view of
:mod:`campus_scenario.live_server` (:func:`live_page`).

Colour scale and certainty (the rule of :mod:`campus_scenario.certainty`, shared with
``map.png`` and stated in the page's legend): viridis from 0 to the :data:`CLIP_QUANTILE`
quantile of the reliable whole-window rates (at least
:data:`observer.rows.RELIABLE_EXPOSURE_S` of exposure) of every method; rates above it are
drawn in the top colour. One scale for all methods and times, so colours compare. An estimate
with less exposure (a whole-window row or a profile window) is drawn thin, dashed and faded,
and its tooltip says it is not reliable.

Numbers in the page: whole-window estimates at full precision; profile values rounded to
:data:`PROFILE_DECIMALS` decimals (ped/min, s); coordinates to 1 cm.
"""

from __future__ import annotations

import argparse
import json
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from campus_scenario.certainty import (
    COLOUR_QUANTILE,
    RELIABLE_EXPOSURE_S,
    colour_top,
    low_exposure_text,
)
from observer.io import atomic_write
from observer.poisson import poisson_rate_interval
from sumo_net.errors import InputError
from sumo_net.net_reader import load_network
from sumo_net.network import PedestrianNetwork

__all__ = ["CLIP_QUANTILE", "METHODS", "VIEW_FORMAT", "build_view_data", "colour_scale",
           "counter_profile", "live_page", "load_run_network", "network_payload",
           "render_html", "trails_payload", "view_command", "write_view"]

#: Version tag of the JSON payload embedded in the page.
VIEW_FORMAT = "campus-view/1"
#: Methods in the order the page offers them.
METHODS = ("moving_observer", "stationary_counter", "ground_truth")
#: Quantile of the reliable whole-window rates at which the colour scale is clipped
#: (:data:`campus_scenario.certainty.COLOUR_QUANTILE`, the map's too).
CLIP_QUANTILE = COLOUR_QUANTILE
#: Entries of the colour table; the page bins rates into this many colours.
COLOUR_STEPS = 64
#: Spacing of the decimated shuttle trails (s): one pose per vehicle and second keeps a 1 h
#: run's trail at 3,600 points per shuttle, finer than the 3.5 m a shuttle drives in it.
TRAIL_STEP_S = 1.0
#: Decimals of profile values (ped/min, s) and of coordinates (m) in the page.
PROFILE_DECIMALS = 4
COORD_DECIMALS = 2

ESTIMATE_REQUIRED = ("link", "method", "rate_per_min", "lower_per_min", "upper_per_min",
                     "count", "exposure_s")
PROFILE_REQUIRED = ("link", "time_s", "rate_per_min", "lower_per_min", "upper_per_min",
                    "count", "exposure_s")
POSES_REQUIRED = ("time_s", "vehicle_id", "x_m", "y_m", "yaw_rad")
_DATA_MARK = "__CAMPUS_DATA__"
_TITLE_MARK = "__CAMPUS_TITLE__"


# -- JSON helpers --------------------------------------------------------------------------------
def _floats(a: Any, decimals: int | None = None) -> list[float | None]:
    """A float array as a JSON list, NaN/inf as null, optionally rounded."""
    v = np.asarray(a, dtype=float)
    if decimals is not None:
        v = np.round(v, decimals)
    out = v.tolist()
    bad = ~np.isfinite(v)
    if bad.any():
        for i in np.flatnonzero(bad):
            out[i] = None
    return out


def _ints(a: Any) -> list[int]:
    return np.asarray(a, dtype=np.int64).tolist()


def _coords(xy: np.ndarray) -> list[float]:
    """Polyline (m, 2) as a flat ``[x0, y0, x1, y1, ...]`` list rounded to 1 cm."""
    return np.round(np.asarray(xy, dtype=float)[:, :2], COORD_DECIMALS).ravel().tolist()


# -- payload pieces ------------------------------------------------------------------------------
def network_payload(net: PedestrianNetwork) -> dict[str, Any]:
    """Links, nodes, buildings and bounds of a network, as the page draws them.

    Returns
    -------
    dict
        ``links``: ``id``, ``from``, ``to``, ``length_m`` and ``coords`` (flat centre-line
        polylines, m) in network order; ``nodes``: ``id`` and flat ``xy``; ``buildings``: flat
        exterior rings; ``bounds``: ``[xmin, ymin, xmax, ymax]`` (m).
    """
    links = list(net.links.values())
    coords = [_coords(np.asarray(lk.geometry.coords)) for lk in links]
    nodes = list(net.nodes.items())
    buildings = [np.round(np.asarray(b.exterior.coords)[:, :2], 1).ravel().tolist()
                 for b in net.buildings]
    allxy = np.concatenate([np.asarray(c).reshape(-1, 2) for c in coords]
                           + [np.array([xy for _, xy in nodes], dtype=float).reshape(-1, 2)])
    lo, hi = allxy.min(axis=0), allxy.max(axis=0)
    return {
        "links": {
            "id": [lk.id for lk in links],
            "from": [lk.from_node for lk in links],
            "to": [lk.to_node for lk in links],
            "length_m": _floats([lk.length_m for lk in links], 3),
            "coords": coords,
        },
        "nodes": {"id": [n for n, _ in nodes],
                  "xy": np.round(np.array([xy for _, xy in nodes], dtype=float),
                                 COORD_DECIMALS).ravel().tolist()},
        "buildings": buildings,
        "bounds": [float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1])],
    }


def _method_arrays(df: pd.DataFrame, decimals: int | None) -> dict[str, list]:
    return {
        "rate": _floats(df["rate_per_min"], decimals),
        "lower": _floats(df["lower_per_min"], decimals),
        "upper": _floats(df["upper_per_min"], decimals),
        "count": _ints(df["count"].fillna(0)),
        "exposure_s": _floats(df["exposure_s"], decimals),
    }


def _check_columns(df: pd.DataFrame, path: str, required: tuple[str, ...]) -> None:
    missing = [c for c in required if c not in df.columns]
    if missing:
        raise InputError(f"{path}: missing column(s) {', '.join(missing)} "
                         f"(expected {', '.join(required)})")


def estimates_payload(est: pd.DataFrame, link_ids: list[str], source: str = "estimates.csv"
                      ) -> dict[str, dict[str, list]]:
    """Whole-window estimates per method, each array in network link order.

    Links of the network without a row get null (drawn as "no estimate").

    Raises
    ------
    InputError
        Missing columns, a link that is not in the network, a duplicated (link, method).
    """
    _check_columns(est, source, ESTIMATE_REQUIRED)
    known = set(link_ids)
    unknown = sorted(set(est["link"]) - known)
    if unknown:
        raise InputError(f"{source}: field 'link': {unknown[0]!r} is not a link of the "
                         f"network ({len(unknown)} unknown link(s); expected FROM->TO ids of "
                         "the run's network)")
    dup = est.duplicated(["link", "method"])
    if dup.any():
        row = est[dup].iloc[0]
        raise InputError(f"{source}: link {row['link']!r} method {row['method']!r} appears "
                         "twice (expected one row per link and method)")
    out: dict[str, dict[str, list]] = {}
    present = list(dict.fromkeys(est["method"]))
    order = [m for m in METHODS if m in present] + [m for m in present if m not in METHODS]
    for m in order:
        g = est[est["method"] == m].set_index("link").reindex(link_ids)
        out[str(m)] = _method_arrays(g, None)
    return out


def profile_payload(profile: pd.DataFrame, link_ids: list[str], source: str = "profile.csv"
                    ) -> tuple[list[float], dict[str, list]]:
    """The sliding-window profile as time-major arrays: ``rate[k][i]`` at time ``k``, link ``i``.

    Returns
    -------
    times_s : list of float
        Window centres (s).
    arrays : dict
        ``rate``, ``lower``, ``upper``, ``count``, ``exposure_s``: lists of per-link lists.
    """
    _check_columns(profile, source, PROFILE_REQUIRED)
    times = np.unique(profile["time_s"].to_numpy(dtype=float))
    idx = pd.MultiIndex.from_product([times, link_ids], names=["time_s", "link"])
    g = profile.set_index(["time_s", "link"])
    if not g.index.is_unique:
        raise InputError(f"{source}: a (link, time_s) pair appears twice "
                         "(expected one row per link and time)")
    g = g.reindex(idx)
    arrays: dict[str, list] = {k: [] for k in ("rate", "lower", "upper", "count", "exposure_s")}
    for k in range(len(times)):
        part = g.iloc[k * len(link_ids):(k + 1) * len(link_ids)]
        for key, vals in _method_arrays(part, PROFILE_DECIMALS).items():
            arrays[key].append(vals)
    return times.tolist(), arrays


def counter_profile(counters: pd.DataFrame, link_ids: list[str], times_s: list[float],
                    window_s: float, confidence: float, end_s: float | None = None,
                    source: str = "counters.csv") -> dict[str, list]:
    """Stationary-counter rates over the profile's sliding windows.

    A counting period belongs to the window ``[c - W/2, c + W/2)`` when it lies inside it
    entirely; the window's count is the sum of its periods' counts and its exposure their
    total length, so the rate and exact interval are those of ``estimates.csv``'s counter rows
    restricted to the window (:func:`observer.poisson.poisson_rate_interval`).

    Parameters
    ----------
    counters : DataFrame
        ``link`` and one column per counting period named by its start time (s).
    link_ids : list of str
        Network link order.
    times_s : list of float
        Window centres (s).
    window_s : float
        Window width W (s).
    confidence : float
        Interval level.
    end_s : float, optional
        End of the measurement (s); the last period is cut there. Default: one period after
        the last start.

    Returns
    -------
    dict
        ``rate``, ``lower``, ``upper``, ``count``, ``exposure_s``: time-major per-link lists.
    """
    if "link" not in counters.columns:
        raise InputError(f"{source}: missing column link (expected link and one column per "
                         "counting period start, s)")
    cols = [c for c in counters.columns if c != "link"]
    try:
        starts = np.array([float(c) for c in cols])
    except ValueError:
        raise InputError(f"{source}: period columns must be start times in s, got "
                         f"{cols!r}") from None
    g = counters.set_index("link").reindex(link_ids)
    cnt = g[cols].to_numpy(dtype=float)
    known = np.isfinite(cnt).all(axis=1)
    cnt = np.nan_to_num(cnt)
    if len(starts) == 0:
        period = np.zeros(0)
    else:
        step = float(np.median(np.diff(starts))) if len(starts) > 1 else (
            (end_s - starts[0]) if end_s is not None else 60.0)
        ends = starts + step
        if end_s is not None:
            ends = np.minimum(ends, end_s)
        period = ends - starts
    c = np.asarray(times_s, dtype=float)[:, None]
    inside = (starts[None, :] >= c - window_s / 2) & (starts[None, :] + period[None, :]
                                                       <= c + window_s / 2)
    count = inside.astype(float) @ cnt.T                      # (T, L)
    expo = np.repeat((inside * period[None, :]).sum(axis=1)[:, None], len(link_ids), axis=1)
    expo = np.where(known[None, :], expo, 0.0)
    count = np.where(known[None, :], count, 0.0)
    r, lo, hi = poisson_rate_interval(count, expo, confidence)
    arrays: dict[str, list] = {"rate": [], "lower": [], "upper": [], "count": [],
                               "exposure_s": []}
    for k in range(len(c)):
        arrays["rate"].append(_floats(r[k] * 60, PROFILE_DECIMALS))
        arrays["lower"].append(_floats(lo[k] * 60, PROFILE_DECIMALS))
        arrays["upper"].append(_floats(hi[k] * 60, PROFILE_DECIMALS))
        arrays["count"].append(_ints(count[k].round()))
        arrays["exposure_s"].append(_floats(expo[k], PROFILE_DECIMALS))
    return arrays


def trails_payload(poses: pd.DataFrame, step_s: float = TRAIL_STEP_S, source: str = "poses.csv"
                   ) -> list[dict[str, Any]]:
    """Shuttle trails decimated to the first pose of each vehicle in every ``step_s`` bin.

    Returns
    -------
    list of dict
        Per vehicle (in order of first appearance): ``id``, ``t`` (s), flat ``xy`` (m),
        ``yaw`` (rad).
    """
    _check_columns(poses, source, POSES_REQUIRED)
    out = []
    t_all = poses["time_s"].to_numpy(dtype=float)
    for vid in dict.fromkeys(poses["vehicle_id"]):
        sel = (poses["vehicle_id"] == vid).to_numpy()
        t = t_all[sel]
        order = np.argsort(t, kind="stable")
        t = t[order]
        # 1e-6 s guards against 0.1-s sample times that fall just below a bin edge
        b = np.floor(t / step_s + 1e-6)
        keep = np.concatenate([[True], b[1:] != b[:-1]]) if len(t) else np.zeros(0, bool)
        xy = poses.loc[sel, ["x_m", "y_m"]].to_numpy(dtype=float)[order][keep]
        yaw = poses.loc[sel, "yaw_rad"].to_numpy(dtype=float)[order][keep]
        out.append({"id": str(vid), "t": _floats(t[keep], 2), "xy": _coords(xy),
                    "yaw": _floats(yaw, 3)})
    return out


def colour_scale(values: list[float | None] | np.ndarray, quantile: float = CLIP_QUANTILE,
                 *, exposure_s: list[float | None] | np.ndarray | None = None
                 ) -> dict[str, Any]:
    """The page's colour scale: viridis from 0 to
    :func:`campus_scenario.certainty.colour_top` of the values.

    Parameters
    ----------
    values : array_like
        Rates (ped/min); None/NaN ignored.
    quantile : float
        Clip quantile in (0, 1] (numpy's linear definition, the page uses the same).
    exposure_s : array_like, optional
        The rates' exposure (s): only reliable rates set the scale. Default: all are.

    Returns
    -------
    dict
        ``vmax`` (ped/min; 1 when there is no positive finite value), ``quantile``, ``lut``
        (:data:`COLOUR_STEPS` ``#rrggbb`` strings from 0 to ``vmax``), ``min_exposure_s``
        (the reliability rule, s) and ``low_exposure`` (the legend's words for it).
    """
    from matplotlib import colormaps

    def arr(x: Any) -> np.ndarray:
        return (np.array([np.nan if e is None else e for e in x], dtype=float)
                if isinstance(x, list) else np.asarray(x, dtype=float))

    v = arr(values)
    e = np.full(v.shape, np.inf) if exposure_s is None else arr(exposure_s)
    vmax = colour_top(v, np.nan_to_num(e, nan=0.0), quantile)
    rgba = colormaps["viridis"](np.linspace(0.0, 1.0, COLOUR_STEPS))
    lut = ["#{:02x}{:02x}{:02x}".format(*(round(255 * c) for c in px[:3])) for px in rgba]
    return {"vmax": vmax, "quantile": quantile, "lut": lut,
            "min_exposure_s": RELIABLE_EXPOSURE_S, "low_exposure": low_exposure_text()}


# -- whole page ----------------------------------------------------------------------------------
def build_view_data(net: PedestrianNetwork, estimates: pd.DataFrame, *,
                    profile: pd.DataFrame | None = None,
                    counters: pd.DataFrame | None = None,
                    poses: pd.DataFrame | None = None,
                    summary: dict[str, Any] | None = None,
                    title: str = "campus-mod view",
                    trail_step_s: float = TRAIL_STEP_S) -> dict[str, Any]:
    """The JSON payload of an offline view (see :func:`render_html`).

    Parameters
    ----------
    net : PedestrianNetwork
        The run's network (link order of every array).
    estimates : DataFrame
        ``estimates.csv``.
    profile, counters, poses : DataFrame, optional
        ``profile.csv``, ``counters.csv`` (needs ``profile``), ``poses.csv``.
    summary : dict, optional
        ``summary.json``: the interval's confidence, the profile window and the measurement
        window come from its scenario.
    title : str
    trail_step_s : float
        Trail decimation (s).
    """
    summary = summary or {}
    obs_cfg = (summary.get("scenario") or {}).get("observer") or {}
    confidence = obs_cfg.get("confidence")
    window_s = float(obs_cfg.get("profile_window_s", 600.0))
    span = summary.get("measurement_window_s")
    base = network_payload(net)
    link_ids = base["links"]["id"]
    methods = estimates_payload(estimates, link_ids)
    allrates = [x for m in methods.values() for x in m["rate"]]
    allexpo = [x for m in methods.values() for x in m["exposure_s"]]
    data: dict[str, Any] = {
        "format": VIEW_FORMAT, "title": title, "live": False, **base,
        "method_names": list(methods), "methods": methods,
        "confidence": confidence,
        "measurement_window_s": list(span) if span else None,
        "colour": colour_scale(allrates, exposure_s=allexpo),
        "profile": None, "trails": [],
    }
    if profile is not None and len(profile):
        times, mo = profile_payload(profile, link_ids)
        prof: dict[str, Any] = {"times_s": times, "window_s": window_s,
                                "methods": {"moving_observer": mo}}
        if counters is not None and "stationary_counter" in methods:
            prof["methods"]["stationary_counter"] = counter_profile(
                counters, link_ids, times, window_s,
                confidence if confidence is not None else 0.9,
                end_s=float(span[1]) if span else None)
        data["profile"] = prof
    if poses is not None and len(poses):
        data["trails"] = trails_payload(poses, trail_step_s)
    return data


def _template() -> str:
    return resources.files("campus_scenario").joinpath("view_assets/view.html").read_text(
        encoding="utf-8")


def render_html(data: dict[str, Any]) -> str:
    """The page: the template with ``data`` embedded as JSON (deterministic bytes).

    ``</`` is escaped in the embedded JSON so that no string can close the script element.
    """
    text = json.dumps(data, separators=(",", ":"), allow_nan=False, ensure_ascii=False)
    text = text.replace("</", "<\\/")
    title = (str(data.get("title", "campus-mod view")).replace("&", "&amp;")
             .replace("<", "&lt;").replace(">", "&gt;"))
    page = _template()
    return page.replace(_TITLE_MARK, title).replace(_DATA_MARK, text)


def live_page(net: PedestrianNetwork, title: str = "campus-mod live",
              confidence: float | None = 0.9, method_names: tuple[str, ...] = METHODS,
              quantile: float = CLIP_QUANTILE) -> str:
    """The live page: the network only; estimates arrive as server-sent events.

    In live mode the colour scale is recomputed from each snapshot by the same rule (0 to the
    ``quantile`` of its reliable rates), and the legend says so.
    """
    data: dict[str, Any] = {
        "format": VIEW_FORMAT, "title": title, "live": True, **network_payload(net),
        "method_names": list(method_names), "methods": {},
        "confidence": confidence, "measurement_window_s": None,
        "colour": colour_scale([], quantile), "profile": None, "trails": [],
    }
    return render_html(data)


# -- reading a run's outputs ---------------------------------------------------------------------
def _read_csv(path: Path, **kw: Any) -> pd.DataFrame:
    try:
        return pd.read_csv(path, **kw)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise InputError(f"{path}: not a readable CSV ({str(exc).splitlines()[0]})") from None


def _read_summary(out_dir: Path) -> dict[str, Any]:
    path = out_dir / "summary.json"
    if not path.is_file():
        return {}
    try:
        s = json.loads(path.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise InputError(f"{path}: not valid JSON ({exc})") from None
    if not isinstance(s, dict):
        raise InputError(f"{path}: expected a JSON object")
    return s


def load_run_network(out_dir: Path, summary: dict[str, Any], net_path: str | Path | None = None
                     ) -> PedestrianNetwork:
    """The network of a run: ``net_path``, else ``summary.json``'s ``network`` (absolute, or
    relative to the output folder or the working directory), else the copy in ``sumo/``."""
    if net_path is not None:
        return load_network(net_path)
    name = summary.get("network")
    candidates: list[Path] = []
    if name:
        p = Path(str(name))
        candidates += [p] if p.is_absolute() else [out_dir / p, p]
        candidates.append(out_dir / "sumo" / p.name)
    for c in candidates:
        if c.is_file():
            return load_network(c)
    if name:
        raise InputError(f"{out_dir / 'summary.json'}: field 'network': {name} not found "
                         "(expected the run's .net.xml; give it with --net)")
    raise InputError(f"{out_dir}: no summary.json with a 'network' field "
                     "(expected the output folder of campus-mod run, or give --net)")


def write_view(out_dir: str | Path, output: str | Path | None = None,
               net_path: str | Path | None = None) -> tuple[Path, dict[str, Any]]:
    """Read a run's outputs and write its offline view.

    Parameters
    ----------
    out_dir : str or Path
        Output folder of ``campus-mod run`` (or ``estimate``, with ``net_path``).
    output : str or Path, optional
        HTML file (default ``OUT_DIR/view.html``).
    net_path : str or Path, optional
        Network to use instead of the one named in ``summary.json``.

    Returns
    -------
    path : Path
        The written file.
    data : dict
        Its embedded payload.

    Raises
    ------
    InputError
        No such folder, no ``estimates.csv``, unreadable or inconsistent inputs.
    """
    out_dir = Path(out_dir)
    if not out_dir.is_dir():
        raise InputError(f"{out_dir}: no such folder (expected the output folder of "
                         "campus-mod run)")
    est_path = out_dir / "estimates.csv"
    if not est_path.is_file():
        raise InputError(f"{est_path}: no such file (expected the estimates.csv that "
                         "campus-mod run writes into its output folder)")
    est = _read_csv(est_path, dtype={"link": str, "method": str})
    _check_columns(est, str(est_path), ESTIMATE_REQUIRED)
    summary = _read_summary(out_dir)
    net = load_run_network(out_dir, summary, net_path)
    opt = {}
    for name, required, dtype in (("profile.csv", PROFILE_REQUIRED, {"link": str}),
                                  ("counters.csv", ("link",), {"link": str}),
                                  ("poses.csv", POSES_REQUIRED, {"vehicle_id": str})):
        p = out_dir / name
        if p.is_file():
            df = _read_csv(p, dtype=dtype)
            _check_columns(df, str(p), required)
            opt[name] = df
    scen = summary.get("scenario") or {}
    title = f"campus-mod view: {scen.get('name', out_dir.name)}"
    if "seed" in summary:
        title += f", seed {summary['seed']}"
    data = build_view_data(net, est, profile=opt.get("profile.csv"),
                           counters=opt.get("counters.csv"), poses=opt.get("poses.csv"),
                           summary=summary, title=title)
    path = Path(output) if output is not None else out_dir / "view.html"
    html = render_html(data)
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write(path, lambda p: p.write_text(html, encoding="utf-8"))
    return path, data


def view_command(args: argparse.Namespace) -> int:
    """``campus-mod view OUT_DIR [-o FILE.html] [--net FILE.net.xml]``."""
    path, data = write_view(args.out_dir, getattr(args, "output", None),
                            getattr(args, "net", None))
    size = path.stat().st_size
    n_links = len(data["links"]["id"])
    times = len(data["profile"]["times_s"]) if data["profile"] else 0
    print(f"wrote {path}: {n_links} links, {len(data['method_names'])} methods, "
          f"{times} profile times, {len(data['trails'])} shuttle trail(s), "
          f"{size / 1e6:.2f} MB")
    return 0
