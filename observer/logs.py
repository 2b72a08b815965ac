"""Reading and checking logged tracks and poses, and sampling them at observation instants.

Checks and repairs. Each problem is either one :class:`~observer.errors.ObserverInputError`
line naming the file, the field and what was expected, or a documented repair whose note
(with the number of rows concerned) is returned for the caller to print:

- missing column, non-numeric value, no pose rows, an infinite time, position, velocity or
  yaw: error;
- NaN in a required field: the row is dropped (note with the count);
- rows not in time order: sorted (note); repeated (id, time): later rows dropped (note);
- pose stream gaps longer than ``max_pose_gap_s``: no observation inside them (note with the
  count and total length);
- tracks far from every link: if more than half of the sampled points are, error (wrong
  map or frame); otherwise they are simply not matched (note with the count);
- a ``vehicle_id`` column in the tracks naming a vehicle that has no poses: error.

Sampling
--------
Observation instants are ``t_k = k / rate`` for integer k. A stream (one vehicle's poses,
one track) is sampled at t_k from its two bracketing rows i, i+1 (``t_i <= t_k + eps <
t_{i+1}``, eps = :data:`TIME_EPS_S`) by linear interpolation; an instant within eps of a
row takes that row's values. Instants between rows further apart than the stream's gap limit
are skipped. The instants are enumerated row pair by row pair, so the work and memory are
proportional to the number of rows and the instants they cover, never to the time span of
the log (a gap of 1e9 s, or epoch times in ms, cost nothing). Every instant depends only on
its own bracketing rows, so sampling a log in time-ordered chunks gives the same values,
bit for bit, as sampling it whole (:class:`observer.estimate.MovingObserver`).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from observer.errors import ObserverInputError

TRACK_COLUMNS = ("time_s", "track_id", "x_m", "y_m")
TRACK_OPTIONAL = ("vx_mps", "vy_mps")
POSE_COLUMNS = ("time_s", "vehicle_id", "x_m", "y_m", "yaw_rad")
TIME_EPS_S = 1e-6


def read_table(path: str | Path) -> pd.DataFrame:
    """Read a CSV or Parquet file (by extension) into a DataFrame.

    Raises
    ------
    ObserverInputError
        Missing file, unknown extension, unreadable content.
    """
    path = Path(path)
    if not path.is_file():
        raise ObserverInputError(f"{path}: no such file")
    suffix = path.suffix.lower()
    try:
        if suffix == ".csv":
            return pd.read_csv(path)
        if suffix in (".parquet", ".pq"):
            return pd.read_parquet(path)
    except (ValueError, OSError, pd.errors.ParserError) as exc:
        raise ObserverInputError(f"{path}: unreadable table ({str(exc).splitlines()[0]})"
                                 ) from None
    raise ObserverInputError(f"{path}: unknown extension {suffix!r} (expected .csv or "
                             ".parquet)")


#: Frames ``estimate --crs`` reads logs in: the map frame (x_m, y_m) or WGS84 lon/lat.
LOG_CRS: tuple[str, ...] = ("map", "EPSG:4326")
#: Columns of a lon/lat log in place of ``x_m, y_m`` (degrees).
LONLAT_COLUMNS = ("lon_deg", "lat_deg")


def check_crs(crs: str | None) -> str:
    """The canonical name of a log frame (:data:`LOG_CRS`; None: the map frame)."""
    if crs is None:
        return "map"
    for c in LOG_CRS:
        if crs.strip().upper() == c.upper():
            return c
    raise ObserverInputError(f"--crs {crs!r}: expected one of {', '.join(LOG_CRS)} (map: x_m, "
                             "y_m in the network's frame; EPSG:4326: lon_deg, lat_deg)")


def lonlat_to_map(df: pd.DataFrame, projection, name: str, has_yaw: bool) -> pd.DataFrame:
    """A log in lon/lat (:data:`LONLAT_COLUMNS`, degrees; ``yaw_rad`` and ``vx_mps, vy_mps``
    in the local east-north frame) -> the same log in the map frame (``x_m, y_m``; yaw and
    velocity turned by the projection's grid convergence).

    Parameters
    ----------
    df : DataFrame
    projection : sumo_net.geo.MapProjection or None
        The network's own projection; None is an error (the net carries no projection).
    name : str
        The file, for messages.
    has_yaw : bool
        Whether ``yaw_rad`` is converted (poses).
    """
    if projection is None:
        raise ObserverInputError(f"{name}: --crs EPSG:4326, but the network carries no "
                                 "projection (no projParameter in its <location>); give the "
                                 "log in the map frame (x_m, y_m)")
    missing = [c for c in LONLAT_COLUMNS if c not in df.columns]
    if missing:
        raise ObserverInputError(f"{name}: missing column(s) {', '.join(missing)} (expected "
                                 "lon_deg, lat_deg in degrees with --crs EPSG:4326)")
    lon = pd.to_numeric(df["lon_deg"], errors="coerce").to_numpy(float)
    lat = pd.to_numeric(df["lat_deg"], errors="coerce").to_numpy(float)
    bad = np.isfinite(lat) & (np.abs(lat) > 90) | np.isfinite(lon) & (np.abs(lon) > 180)
    if bad.any():
        raise ObserverInputError(f"{name}: {int(bad.sum())} row(s) with lon_deg outside "
                                 "[-180, 180] or lat_deg outside [-90, 90]")
    x, y = projection.to_xy(lon, lat)
    out = df.drop(columns=list(LONLAT_COLUMNS)).assign(x_m=x, y_m=y)
    if has_yaw and "yaw_rad" in df.columns:
        yaw = pd.to_numeric(df["yaw_rad"], errors="coerce").to_numpy(float)
        out["yaw_rad"] = projection.yaw_to_map(lon, lat, yaw)
    if "vx_mps" in df.columns and "vy_mps" in df.columns:
        vx = pd.to_numeric(df["vx_mps"], errors="coerce").to_numpy(float)
        vy = pd.to_numeric(df["vy_mps"], errors="coerce").to_numpy(float)
        turn = projection.yaw_to_map(lon, lat, np.zeros_like(lon))  # east in the map frame
        c, s = np.cos(turn), np.sin(turn)
        out["vx_mps"] = c * vx - s * vy
        out["vy_mps"] = s * vx + c * vy
    return out


def _require(df: pd.DataFrame, cols: tuple[str, ...], name: str, expected: str) -> None:
    missing = [c for c in cols if c not in df.columns]
    if missing:
        raise ObserverInputError(f"{name}: missing column(s) {', '.join(missing)} "
                                 f"(expected columns {expected})")


def _numeric(df: pd.DataFrame, cols: tuple[str, ...], name: str) -> pd.DataFrame:
    out = df.copy()
    for c in cols:
        if not pd.api.types.is_numeric_dtype(out[c]) or pd.api.types.is_bool_dtype(out[c]):
            conv = pd.to_numeric(out[c], errors="coerce")
            bad = conv.isna() & out[c].notna()
            if bad.any():
                row = int(np.flatnonzero(bad.to_numpy())[0])
                raise ObserverInputError(f"{name}: field {c!r} row {row + 1}: expected a "
                                         f"number, got {out[c].iloc[row]!r}")
            out[c] = conv
        out[c] = out[c].astype(float)
    return out


def _clean(df: pd.DataFrame, num: tuple[str, ...], id_col: str, name: str,
           notes: list[str], allow_empty: bool = False) -> pd.DataFrame:
    if len(df) == 0 and not allow_empty:
        raise ObserverInputError(f"{name}: no rows")
    df = _numeric(df, num, name)
    isnan = df[[*num, id_col]].isna().any(axis=1)
    if isnan.any():
        notes.append(f"{name}: dropped {int(isnan.sum())} row(s) with an empty or NaN field")
        df = df.loc[~isnan]
    if len(df) == 0 and not allow_empty:
        raise ObserverInputError(f"{name}: no rows left after dropping rows with NaN fields")
    vals = df[list(num)].to_numpy(float)
    inf = ~np.isfinite(vals)
    if inf.any():
        row, col = np.argwhere(inf)[0]
        raise ObserverInputError(f"{name}: field {num[col]!r}: {int(inf.any(axis=1).sum())} "
                                 f"row(s) with an infinite value, first in data row {row + 1} "
                                 "(expected finite numbers)")
    df = df.assign(**{id_col: df[id_col].astype(str)})
    codes, _ = pd.factorize(df[id_col], sort=True)
    t = df["time_s"].to_numpy()
    # stable sort by (id, time): the same order as sorting the id strings
    order = np.lexsort((t, codes))
    by_id = np.argsort(codes, kind="stable")
    same = codes[by_id][1:] == codes[by_id][:-1]
    n_back = int(np.sum(same & (np.diff(t[by_id]) < 0)))
    if n_back:
        notes.append(f"{name}: {n_back} row(s) earlier than the previous row of their "
                     f"{id_col}; sorted by ({id_col}, time_s)")
    df = df.iloc[order]
    c_s, t_s = codes[order], t[order]
    dup = np.concatenate([[False], (c_s[1:] == c_s[:-1]) & (t_s[1:] == t_s[:-1])])
    if dup.any():
        notes.append(f"{name}: dropped {int(dup.sum())} row(s) repeating an ({id_col}, time_s)")
        df = df.loc[~pd.Series(dup, index=df.index)]
    return df.reset_index(drop=True)


def check_tracks(df: pd.DataFrame, name: str = "tracks") -> tuple[pd.DataFrame, list[str]]:
    """Validate and repair a tracks table; returns the clean table and repair notes.

    The clean table is sorted by (``track_id``, ``time_s``) with string ids.
    """
    _require(df, TRACK_COLUMNS, name, "time_s, track_id, x_m, y_m [, vx_mps, vy_mps]")
    has_v = [c for c in TRACK_OPTIONAL if c in df.columns]
    if len(has_v) == 1:
        raise ObserverInputError(f"{name}: column {has_v[0]} without its partner (expected "
                                 "both vx_mps and vy_mps, or neither)")
    notes: list[str] = []
    num = ("time_s", "x_m", "y_m", *has_v)
    keep = [*TRACK_COLUMNS, *has_v] + (["vehicle_id"] if "vehicle_id" in df.columns else [])
    # no track at all is data too: the shuttles saw nobody, every count is 0
    out = _clean(df[keep], num, "track_id", name, notes, allow_empty=True)
    if "vehicle_id" in out.columns:
        vid = out["vehicle_id"]
        if vid.isna().any():
            raise ObserverInputError(f"{name}: field 'vehicle_id' is empty in "
                                     f"{int(vid.isna().sum())} row(s) (expected a vehicle id "
                                     "of the poses)")
        out = out.assign(vehicle_id=vid.astype(str))
    return out, notes


def check_poses(df: pd.DataFrame, name: str = "poses", allow_empty: bool = False
                ) -> tuple[pd.DataFrame, list[str]]:
    """Validate and repair a poses table; returns the clean table (sorted by
    (``vehicle_id``, ``time_s``)) and repair notes."""
    _require(df, POSE_COLUMNS, name, "time_s, vehicle_id, x_m, y_m, yaw_rad")
    notes: list[str] = []
    out = _clean(df[list(POSE_COLUMNS)], ("time_s", "x_m", "y_m", "yaw_rad"), "vehicle_id",
                 name, notes, allow_empty=allow_empty)
    return out, notes


def check_vehicle_ids(tracks: pd.DataFrame, known: set[str] | pd.DataFrame, tracks_name: str,
                      poses_name: str) -> None:
    """Error if the tracks name vehicles that have no poses."""
    if "vehicle_id" not in tracks.columns:
        return
    if isinstance(known, pd.DataFrame):
        known = set(known["vehicle_id"].unique())
    unknown = sorted(set(tracks["vehicle_id"].unique()) - set(known))
    if unknown:
        shown = ", ".join(unknown[:5]) + (" ..." if len(unknown) > 5 else "")
        raise ObserverInputError(f"{tracks_name}: field 'vehicle_id': {len(unknown)} id(s) "
                                 f"with no poses in {poses_name}: {shown}")


# -- sampling primitives ------------------------------------------------------------------------
@dataclass(frozen=True)
class RowInstants:
    """Instants of sorted stream rows, each with its bracketing rows.

    Attributes
    ----------
    k : ndarray of int, shape (Q,)
        Instant index (time ``k / rate``).
    i, j : ndarray of int, shape (Q,)
        Rows before and after the instant (j == i on a row or at a stream's last row).
    w : ndarray, shape (Q,)
        Interpolation weight: value = v_i + w (v_j - v_i); 0 on a row.
    """

    k: np.ndarray
    i: np.ndarray
    j: np.ndarray
    w: np.ndarray


def _ragged(lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(owner, value) for every integer value in [lo, hi] of every owner (empty if hi < lo)."""
    cnt = np.maximum(hi - lo + 1, 0)
    owner = np.repeat(np.arange(len(lo)), cnt)
    val = np.repeat(lo, cnt) + (np.arange(int(cnt.sum())) - np.repeat(np.cumsum(cnt) - cnt, cnt))
    return owner, val


def row_instants(code: np.ndarray, t: np.ndarray, rate_hz: float, max_gap_s: float,
                 first: np.ndarray | None = None, k_min: int | None = None) -> RowInstants:
    """Every observation instant of every stream, with its bracketing rows.

    Parameters
    ----------
    code : ndarray of int, shape (N,)
        Stream of each row; rows sorted by (code, t).
    t : ndarray, shape (N,)
        Row times (s).
    rate_hz : float
        Instants per second.
    max_gap_s : float
        Rows further apart are a gap: only instants on its end rows are kept.
    first : ndarray of bool, shape (N,), optional
        Rows that start their stream (its first row ever); their stream's instants start at
        ``ceil((t - eps) rate)``. Default: the first row of each code.
    k_min : int, optional
        Only instants k >= k_min.

    Returns
    -------
    RowInstants
        Sorted by (code, k).
    """
    n = len(t)
    if n == 0:
        e = np.zeros(0, np.int64)
        return RowInstants(e, e, e, np.zeros(0))
    eps = TIME_EPS_S
    nxt = np.concatenate([code[1:] == code[:-1], [False]])
    if first is None:
        first = np.concatenate([[True], code[1:] != code[:-1]])
    t_next = np.where(nxt, np.concatenate([t[1:], [0.0]]), t)
    span = t_next - t
    full = nxt & (span <= max_gap_s)
    k_first = np.ceil(t * rate_hz - eps * rate_hz).astype(np.int64)
    lo = np.where(first, k_first, np.ceil((t - eps) * rate_hz).astype(np.int64) - 1)
    hi_full = np.floor((t_next - eps) * rate_hz).astype(np.int64) + 1
    hi_on = np.floor(t * rate_hz + eps * rate_hz).astype(np.int64) + 1
    hi = np.where(full, hi_full, hi_on)
    if k_min is not None:
        lo = np.maximum(lo, k_min)
    row, k = _ragged(lo, hi)
    tk = k / rate_hz
    ti, tn = t[row], t_next[row]
    ok = np.where(first[row], k >= k_first[row], ti <= tk + eps)
    on = np.abs(tk - ti) <= eps
    has_next = nxt[row]
    ok &= np.where(has_next, (tk + eps < tn) & (full[row] | on),
                   k <= np.floor(ti * rate_hz + eps * rate_hz).astype(np.int64))
    row, k, on, has_next = row[ok], k[ok], on[ok], has_next[ok]
    j = np.where(has_next, row + 1, row)
    sp = span[row]
    with np.errstate(invalid="ignore", divide="ignore"):
        w = np.where(on | ~has_next, 0.0, (k / rate_hz - t[row]) / np.where(sp > 0, sp, 1.0))
    return RowInstants(k, row, j, w)


def grouped_last_le(code_rows: np.ndarray, t_rows: np.ndarray, code_q: np.ndarray,
                    v_q: np.ndarray) -> np.ndarray:
    """Index of the last row with (code, t) <= (code_q, v_q); rows sorted by (code, t).

    Exact for any time values (no combined floating key). -1 where no row is <=.
    """
    n, m = len(t_rows), len(v_q)
    if m == 0:
        return np.zeros(0, np.int64)
    allc = np.concatenate([code_rows, code_q])
    allt = np.concatenate([t_rows, v_q])
    flag = np.concatenate([np.zeros(n, np.int8), np.ones(m, np.int8)])
    order = np.lexsort((flag, allt, allc))
    is_row = order < n
    before = np.cumsum(is_row)
    out = np.empty(m, np.int64)
    out[order[~is_row] - n] = before[~is_row] - 1
    return out


def unwrap_continue(p: np.ndarray, p_prev: float | None, c_prev: float = 0.0
                    ) -> tuple[np.ndarray, float]:
    """:func:`numpy.unwrap` of one stream, continued from its previous chunk.

    ``p_prev`` is the last raw angle of the previous chunk (None at the stream's start) and
    ``c_prev`` the correction accumulated up to it. Returns the unwrapped angles and the
    accumulated correction at the last one. The corrections are summed in numpy's order, so
    chunk by chunk gives ``np.unwrap`` of the whole stream bit for bit.
    """
    p = np.asarray(p, float)
    if len(p) == 0:
        return p.copy(), c_prev
    full = p if p_prev is None else np.concatenate([[p_prev], p])
    dd = np.diff(full)
    period = 2 * np.pi
    high = period / 2
    ddmod = np.mod(dd + high, period) - high
    np.copyto(ddmod, high, where=(ddmod == -high) & (dd > 0))
    ph = ddmod - dd
    np.copyto(ph, 0, where=np.abs(dd) < high)
    corr = np.cumsum(np.concatenate([[c_prev], ph]))[1:]
    up = p.copy()
    if p_prev is None:
        up[1:] = p[1:] + corr
    else:
        up = p + corr
    return up, float(corr[-1]) if len(corr) else c_prev


def interpolate(values: list[np.ndarray], ri: RowInstants) -> list[np.ndarray]:
    """Each column of ``values`` at the instants of ``ri``."""
    return [v[ri.i] + ri.w * (v[ri.j] - v[ri.i]) for v in values]


def interpolate_at(code: np.ndarray, t: np.ndarray, start: np.ndarray, end: np.ndarray,
                   cq: np.ndarray, tq: np.ndarray, cols: list[np.ndarray]) -> list[np.ndarray]:
    """Columns of the rows of stream ``cq`` interpolated at times ``tq`` inside its rows.

    ``start``/``end`` give each query's row range [start, end) of its stream; the weight is
    clipped to [0, 1] so a query at a row boundary takes that row's value.
    """
    i = grouped_last_le(code, t, cq, tq + TIME_EPS_S)
    i = np.clip(i, start, end - 1)
    j = np.minimum(i + 1, end - 1)
    span = t[j] - t[i]
    with np.errstate(invalid="ignore", divide="ignore"):
        w = np.clip(np.where(span > 0, (tq - t[i]) / np.where(span > 0, span, 1.0), 0.0), 0, 1)
    return [c[i] + w * (c[j] - c[i]) for c in cols]


def tracks_table(time_s: np.ndarray, track_id: np.ndarray, xy: np.ndarray,
                 vxy: np.ndarray) -> pd.DataFrame:
    """Track rows in the log format this module reads (time order, then id).

    Parameters
    ----------
    time_s : ndarray, shape (n,)
        Times (s).
    track_id : ndarray of int, shape (n,)
    xy, vxy : ndarray, shape (n, 2)
        Positions (m) and velocities (m/s), map frame.

    Returns
    -------
    DataFrame
        Columns :data:`TRACK_COLUMNS` + :data:`TRACK_OPTIONAL`. A track seen twice at the
        same instant (by two vehicles) is one row.
    """
    cols = (*TRACK_COLUMNS, *TRACK_OPTIONAL)
    if len(time_s) == 0:
        return pd.DataFrame({c: [] for c in cols})
    df = pd.DataFrame(dict(zip(cols, (time_s, track_id, xy[:, 0], xy[:, 1], vxy[:, 0],
                                      vxy[:, 1]), strict=True)))
    df = df.drop_duplicates(["time_s", "track_id"]).sort_values(["time_s", "track_id"],
                                                                kind="stable")
    return df.reset_index(drop=True)
