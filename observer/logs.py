"""Reading and checking logged tracks and poses, and sampling them at observation instants.

Checks and repairs (issue point 8). Each problem is either one :class:`InputError` line
naming the file, the field and what was expected, or a documented repair whose note (with
the number of rows concerned) is returned for the caller to print:

- missing column, non-numeric value, no rows, a non-finite pose yaw: error;
- NaN in a required field: the row is dropped (note with the count);
- rows not in time order: sorted (note); repeated (id, time): later rows dropped (note);
- pose stream gaps longer than ``max_pose_gap_s``: no observation inside them (note with the
  count and total length);
- tracks far from every link: if more than half of the sampled points are, error (wrong
  map or frame); otherwise they are simply not matched (note with the count);
- a ``vehicle_id`` column in the tracks naming a vehicle that has no poses: error.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from sumo_net.errors import InputError

TRACK_COLUMNS = ("time_s", "track_id", "x_m", "y_m")
TRACK_OPTIONAL = ("vx_mps", "vy_mps")
POSE_COLUMNS = ("time_s", "vehicle_id", "x_m", "y_m", "yaw_rad")
TIME_EPS_S = 1e-6


def read_table(path: str | Path) -> pd.DataFrame:
    """Read a CSV or Parquet file (by extension) into a DataFrame.

    Raises
    ------
    InputError
        Missing file, unknown extension, unreadable content.
    """
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: no such file")
    suffix = path.suffix.lower()
    try:
        if suffix == ".csv":
            return pd.read_csv(path)
        if suffix in (".parquet", ".pq"):
            return pd.read_parquet(path)
    except (ValueError, OSError, pd.errors.ParserError) as exc:
        raise InputError(f"{path}: unreadable table ({str(exc).splitlines()[0]})") from None
    raise InputError(f"{path}: unknown extension {suffix!r} (expected .csv or .parquet)")


def _require(df: pd.DataFrame, cols: tuple[str, ...], name: str, expected: str) -> None:
    missing = [c for c in cols if c not in df.columns]
    if missing:
        raise InputError(f"{name}: missing column(s) {', '.join(missing)} "
                         f"(expected columns {expected})")


def _numeric(df: pd.DataFrame, cols: tuple[str, ...], name: str) -> pd.DataFrame:
    out = df.copy()
    for c in cols:
        if not pd.api.types.is_numeric_dtype(out[c]):
            conv = pd.to_numeric(out[c], errors="coerce")
            bad = conv.isna() & out[c].notna()
            if bad.any():
                row = int(np.flatnonzero(bad.to_numpy())[0])
                raise InputError(f"{name}: field {c!r} row {row + 1}: expected a number, got "
                                 f"{out[c].iloc[row]!r}")
            out[c] = conv
        out[c] = out[c].astype(float)
    return out


def _clean(df: pd.DataFrame, num: tuple[str, ...], id_col: str, name: str,
           notes: list[str], allow_empty: bool = False) -> pd.DataFrame:
    if len(df) == 0 and not allow_empty:
        raise InputError(f"{name}: no rows")
    df = _numeric(df, num, name)
    isnan = df[[*num, id_col]].isna().any(axis=1)
    if isnan.any():
        notes.append(f"{name}: dropped {int(isnan.sum())} row(s) with an empty or NaN field")
        df = df.loc[~isnan]
    if len(df) == 0 and not allow_empty:
        raise InputError(f"{name}: no rows left after dropping rows with NaN fields")
    df = df.assign(**{id_col: df[id_col].astype(str)})
    ids = df[id_col].to_numpy()
    order = np.argsort(ids, kind="stable")
    t_by_id = df["time_s"].to_numpy()[order]
    same = ids[order][1:] == ids[order][:-1]
    n_back = int(np.sum(same & (np.diff(t_by_id) < 0)))
    if n_back:
        notes.append(f"{name}: {n_back} row(s) earlier than the previous row of their "
                     f"{id_col}; sorted by ({id_col}, time_s)")
    df = df.sort_values([id_col, "time_s"], kind="stable")
    dup = df.duplicated([id_col, "time_s"], keep="first")
    if dup.any():
        notes.append(f"{name}: dropped {int(dup.sum())} row(s) repeating an ({id_col}, time_s)")
        df = df.loc[~dup]
    return df.reset_index(drop=True)


def check_tracks(df: pd.DataFrame, name: str = "tracks") -> tuple[pd.DataFrame, list[str]]:
    """Validate and repair a tracks table; returns the clean table and repair notes."""
    _require(df, TRACK_COLUMNS, name, "time_s, track_id, x_m, y_m [, vx_mps, vy_mps]")
    has_v = [c for c in TRACK_OPTIONAL if c in df.columns]
    if len(has_v) == 1:
        raise InputError(f"{name}: column {has_v[0]} without its partner (expected both "
                         "vx_mps and vy_mps, or neither)")
    notes: list[str] = []
    num = ("time_s", "x_m", "y_m", *has_v)
    keep = [*TRACK_COLUMNS, *has_v] + (["vehicle_id"] if "vehicle_id" in df.columns else [])
    # no track at all is data too: the shuttles saw nobody, every count is 0
    out = _clean(df[keep], num, "track_id", name, notes, allow_empty=True)
    if len(out) == 0:
        notes.append(f"{name}: no track rows; every window counts 0 walkers")
    if "vehicle_id" in out.columns:
        vid = out["vehicle_id"]
        if vid.isna().any():
            raise InputError(f"{name}: field 'vehicle_id' is empty in {int(vid.isna().sum())} "
                             "row(s) (expected a vehicle id of the poses)")
        out = out.assign(vehicle_id=vid.astype(str))
    return out, notes


def check_poses(df: pd.DataFrame, name: str = "poses") -> tuple[pd.DataFrame, list[str]]:
    """Validate and repair a poses table; returns the clean table and repair notes."""
    _require(df, POSE_COLUMNS, name, "time_s, vehicle_id, x_m, y_m, yaw_rad")
    notes: list[str] = []
    out = _clean(df[list(POSE_COLUMNS)], ("time_s", "x_m", "y_m", "yaw_rad"), "vehicle_id",
                 name, notes)
    bad = ~np.isfinite(out[["time_s", "x_m", "y_m", "yaw_rad"]].to_numpy()).all(axis=1)
    if bad.any():
        raise InputError(f"{name}: {int(bad.sum())} row(s) with an infinite time, position or "
                         "yaw (expected finite numbers)")
    return out, notes


def check_vehicle_ids(tracks: pd.DataFrame, poses: pd.DataFrame, tracks_name: str,
                      poses_name: str) -> None:
    """Error if the tracks name vehicles that have no poses."""
    if "vehicle_id" not in tracks.columns:
        return
    known = set(poses["vehicle_id"].unique())
    unknown = sorted(set(tracks["vehicle_id"].unique()) - known)
    if unknown:
        shown = ", ".join(unknown[:5]) + (" ..." if len(unknown) > 5 else "")
        raise InputError(f"{tracks_name}: field 'vehicle_id': {len(unknown)} id(s) with no "
                         f"poses in {poses_name}: {shown}")


@dataclass(frozen=True)
class PoseSamples:
    """Vehicle poses at observation instants.

    Attributes
    ----------
    k : ndarray of int, shape (K,)
        Instant index; the time is ``k / obs_rate_hz`` (s).
    vehicle : ndarray of int, shape (K,)
        Index into ``vehicle_ids``.
    xy : ndarray, shape (K, 2)
        Vehicle position (m).
    yaw : ndarray, shape (K,)
        Heading (rad, CCW from +x).
    vehicle_ids : tuple of str
        Sorted vehicle ids.
    """

    k: np.ndarray
    vehicle: np.ndarray
    xy: np.ndarray
    yaw: np.ndarray
    vehicle_ids: tuple[str, ...]


def _grid(t0: float, t1: float, rate: float) -> np.ndarray:
    k0 = int(np.ceil(t0 * rate - TIME_EPS_S * rate))
    k1 = int(np.floor(t1 * rate + TIME_EPS_S * rate))
    return np.arange(k0, k1 + 1, dtype=np.int64)


def sample_poses(poses: pd.DataFrame, rate_hz: float, max_gap_s: float, name: str = "poses"
                 ) -> tuple[PoseSamples, list[str]]:
    """Interpolate each vehicle's pose at the instants ``k / rate_hz`` inside its stream.

    Instants inside a gap longer than ``max_gap_s`` are skipped (a note reports them).
    Yaw is interpolated after unwrapping.
    """
    notes: list[str] = []
    vids = tuple(sorted(poses["vehicle_id"].unique()))
    ks, vs, xs, ys, yaws = [], [], [], [], []
    n_gaps, gap_len = 0, 0.0
    for vi, vid in enumerate(vids):
        g = poses.loc[poses["vehicle_id"] == vid]
        t = g["time_s"].to_numpy()
        dt = np.diff(t)
        big = dt > max_gap_s
        n_gaps += int(big.sum())
        gap_len += float(dt[big].sum())
        k = _grid(t[0], t[-1], rate_hz)
        tk = k / rate_hz
        i = np.clip(np.searchsorted(t, tk + TIME_EPS_S, side="right") - 1, 0, len(t) - 1)
        j = np.minimum(i + 1, len(t) - 1)
        on_sample = np.abs(tk - t[i]) <= TIME_EPS_S
        keep = on_sample | ((t[j] - t[i]) <= max_gap_s)
        k, tk, i, j = k[keep], tk[keep], i[keep], j[keep]
        span = t[j] - t[i]
        w = np.where(span > 0, (tk - t[i]) / np.where(span > 0, span, 1.0), 0.0)
        yaw = np.unwrap(g["yaw_rad"].to_numpy())
        x = g["x_m"].to_numpy()
        y = g["y_m"].to_numpy()
        ks.append(k)
        vs.append(np.full(len(k), vi, dtype=np.int64))
        xs.append(x[i] + w * (x[j] - x[i]))
        ys.append(y[i] + w * (y[j] - y[i]))
        yaws.append(yaw[i] + w * (yaw[j] - yaw[i]))
    if n_gaps:
        notes.append(f"{name}: {n_gaps} gap(s) longer than {max_gap_s:g} s "
                     f"({gap_len:.1f} s in all); no observations inside them")
    cat = np.concatenate
    return PoseSamples(cat(ks), cat(vs), np.column_stack([cat(xs), cat(ys)]), cat(yaws),
                       vids), notes


@dataclass(frozen=True)
class TrackSamples:
    """Track points at observation instants.

    Attributes
    ----------
    k : ndarray of int, shape (P,)
        Instant index (time ``k / obs_rate_hz``).
    track : ndarray of int, shape (P,)
        Index into ``track_ids``.
    xy, vel : ndarray, shape (P, 2)
        Position (m) and velocity (m/s); velocity NaN where it cannot be computed.
    vehicle : ndarray of int, shape (P,)
        Index of the reporting vehicle into the poses' ``vehicle_ids``, or -1 (any vehicle)
        when the tracks have no ``vehicle_id`` column.
    track_ids : tuple of str
    """

    k: np.ndarray
    track: np.ndarray
    xy: np.ndarray
    vel: np.ndarray
    vehicle: np.ndarray
    track_ids: tuple[str, ...]


def _interp_tracks(t, start, end, code, tq, cq, cols, max_gap_s):
    """Linear interpolation of per-track columns at (track code cq, time tq); vectorised.

    Rows are sorted by (code, t); ``start``/``end`` are each track's row range. Queries
    must lie inside their track's span. Returns the values and a mask of queries that are
    not inside a gap longer than ``max_gap_s``.
    """
    tmin = float(t.min())
    scale = float(t.max() - tmin) + 10.0
    key = code * scale + (t - tmin)
    qkey = cq * scale + (tq - tmin)
    i = np.searchsorted(key, qkey + TIME_EPS_S, side="right") - 1
    i = np.clip(i, start[cq], end[cq] - 1)
    j = np.minimum(i + 1, end[cq] - 1)
    span = t[j] - t[i]
    w = np.clip(np.where(span > 0, (tq - t[i]) / np.where(span > 0, span, 1.0), 0.0), 0, 1)
    on_sample = np.abs(tq - t[i]) <= TIME_EPS_S
    ok = on_sample | (span <= max_gap_s)
    vals = [c[i] + w * (c[j] - c[i]) for c in cols]
    return vals, ok


def sample_tracks(tracks: pd.DataFrame, rate_hz: float, velocity_window_s: float,
                  max_gap_s: float, vehicle_ids: tuple[str, ...]) -> TrackSamples:
    """Interpolate every track at the instants ``k / rate_hz`` inside its time span.

    Velocities come from ``vx_mps, vy_mps`` when present, else from the central difference
    of the interpolated positions over ``velocity_window_s`` (clipped to the track's span).
    """
    if len(tracks) == 0:
        e = np.empty(0, dtype=np.int64)
        return TrackSamples(e, e, np.empty((0, 2)), np.empty((0, 2)), e, ())
    if "vehicle_id" in tracks.columns:
        # a track id is one vehicle's: group by (vehicle, track)
        gkey = tracks["vehicle_id"] + "\x1f" + tracks["track_id"]
        tracks = tracks.assign(_key=gkey).sort_values(["_key", "time_s"], kind="stable")
        codes, uniq = pd.factorize(tracks["_key"], sort=True)
    else:
        codes, uniq = pd.factorize(tracks["track_id"], sort=True)
    codes = codes.astype(np.int64)
    t = tracks["time_s"].to_numpy(float)
    x = tracks["x_m"].to_numpy(float)
    y = tracks["y_m"].to_numpy(float)
    n_tr = len(uniq)
    bounds = np.searchsorted(codes, np.arange(n_tr + 1))
    start, end = bounds[:-1], bounds[1:]
    t0, t1 = t[start], t[end - 1]
    k0 = np.ceil(t0 * rate_hz - TIME_EPS_S * rate_hz).astype(np.int64)
    k1 = np.floor(t1 * rate_hz + TIME_EPS_S * rate_hz).astype(np.int64)
    cnt = np.maximum(k1 - k0 + 1, 0)
    cq = np.repeat(np.arange(n_tr, dtype=np.int64), cnt)
    offs = np.arange(cnt.sum()) - np.repeat(np.cumsum(cnt) - cnt, cnt)
    kq = np.repeat(k0, cnt) + offs
    tq = kq / rate_hz
    cols = [x, y]
    has_v = "vx_mps" in tracks.columns
    if has_v:
        cols += [tracks["vx_mps"].to_numpy(float), tracks["vy_mps"].to_numpy(float)]
    vals, ok = _interp_tracks(t, start, end, codes, tq, cq, cols, max_gap_s)
    xy = np.column_stack(vals[:2])
    if has_v:
        vel = np.column_stack(vals[2:])
    else:
        h = velocity_window_s / 2.0
        ta = np.maximum(tq - h, t0[cq])
        tb = np.minimum(tq + h, t1[cq])
        (xa, ya), oka = _interp_tracks(t, start, end, codes, ta, cq, [x, y], max_gap_s)
        (xb, yb), okb = _interp_tracks(t, start, end, codes, tb, cq, [x, y], max_gap_s)
        dt = tb - ta
        with np.errstate(invalid="ignore", divide="ignore"):
            vel = np.column_stack([(xb - xa) / dt, (yb - ya) / dt])
        vel[(dt <= TIME_EPS_S) | ~oka | ~okb] = np.nan
    if "vehicle_id" in tracks.columns:
        vmap = {v: i for i, v in enumerate(vehicle_ids)}
        row_v = tracks["vehicle_id"].map(vmap).to_numpy()
        veh = row_v[start][cq].astype(np.int64)
    else:
        veh = np.full(len(cq), -1, dtype=np.int64)
    return TrackSamples(kq[ok], cq[ok], xy[ok], vel[ok], veh[ok],
                        tuple(str(u) for u in uniq))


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
