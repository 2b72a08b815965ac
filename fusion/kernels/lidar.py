"""LIDAR returns in compiled loops: labels, noise and dropouts; map-frame points through the
static filter. Same results as the numpy code in :mod:`fusion.lidar`, bit for bit."""

from __future__ import annotations

import math

import numba
import numpy as np

from fusion.kernels.common import JIT


@numba.njit(**JIT)
def label_returns(lab, n_building_segments, n_segments, n_circles, person_row, label_none,
                  label_building, label_clutter):
    """Truth code of every beam from the primitive it hit (:meth:`fusion.lidar.Lidar.measure`)."""
    nf, nb = lab.shape
    code = np.empty((nf, nb), np.int64)
    n_static = n_segments + n_circles
    for f in range(nf):
        for b in range(nb):
            p = lab[f, b]
            if p < 0:
                code[f, b] = label_none
            elif p < n_building_segments:
                code[f, b] = label_building
            elif p < n_static:
                code[f, b] = label_clutter
            else:
                code[f, b] = person_row[p - n_static]
    return code


@numba.njit(**JIT)
def add_noise(range_m, code, z, sigma_m, uniform, dropout_prob, reach_m, label_none):
    """``range_m + (0.0 + sigma_m z)`` (numpy's ``normal(0.0, sigma_m)`` from the standard
    normal draws ``z``); beams whose ``uniform < dropout_prob`` or beyond ``reach_m`` return
    nothing (``inf``, ``label_none``). ``code`` is updated in place."""
    nf, nb = range_m.shape
    out = np.empty((nf, nb))
    for f in range(nf):
        for b in range(nb):
            r = range_m[f, b] + (0.0 + sigma_m * z[f, b])
            if uniform[f, b] < dropout_prob or r > reach_m:
                r = np.inf
                code[f, b] = label_none
            out[f, b] = r
    return out


@numba.njit(**JIT)
def noisy_returns(rng, range_m, lab, n_building_segments, n_segments, n_circles, person_row,
                  sigma_m, dropout_prob, reach_m, label_none, label_building, label_clutter):
    """:func:`label_returns`, then :func:`add_noise` with its draws made here: ``z`` from
    ``rng.standard_normal(range_m.shape)``, then ``uniform`` from ``rng.random(range_m.shape)``.

    numba's ``Generator`` methods run numpy's algorithms (ziggurat normals, 53-bit doubles) on
    the generator's own bit stream, so the draws, and the stream left behind, are numpy's;
    here they skip numpy's per-call overhead and its slower normal loop. Returns the noisy
    ranges (m) and the codes.
    """
    code = label_returns(lab, n_building_segments, n_segments, n_circles, person_row,
                         label_none, label_building, label_clutter)
    nf, nb = range_m.shape
    z = rng.standard_normal(nf * nb).reshape(nf, nb)
    u = rng.random(nf * nb).reshape(nf, nb)
    return add_noise(range_m, code, z, sigma_m, u, dropout_prob, reach_m, label_none), code


@numba.njit(**JIT)
def free_points(range_m, beam_angles_rad, sensor_xy, sensor_yaw, origin_xy, resolution_m,
                occupied):
    """Map-frame points of the finite returns that fall outside occupied static-map cells.

    ``fusion.lidar.scan_points`` followed by ``~OccupancyGrid.is_occupied``: returns in scan
    order (frame-major), with the frame and beam of each point.
    """
    nf, nb = range_m.shape
    ny, nx = occupied.shape
    n = 0
    for f in range(nf):
        for b in range(nb):
            n += math.isfinite(range_m[f, b])
    xy = np.empty((n, 2))
    fr = np.empty(n, np.int64)
    bm = np.empty(n, np.int64)
    k = 0
    for f in range(nf):
        for b in range(nb):
            r = range_m[f, b]
            if not math.isfinite(r):
                continue
            a = sensor_yaw[f] + beam_angles_rad[b]
            x = sensor_xy[f, 0] + r * math.cos(a)
            y = sensor_xy[f, 1] + r * math.sin(a)
            i = math.floor((x - origin_xy[0]) / resolution_m)
            j = math.floor((y - origin_xy[1]) / resolution_m)
            if 0 <= i < nx and 0 <= j < ny and occupied[j, i]:
                continue
            xy[k, 0] = x
            xy[k, 1] = y
            fr[k] = f
            bm[k] = b
            k += 1
    return xy[:k], fr[:k], bm[:k]


@numba.njit(**JIT)
def count_returns(code, person_row, step_of_frame, n_persons, n_steps):
    """Beams per (person, step) that hit a person: ``code >= 0`` indexes ``person_row``."""
    ret = np.zeros((n_persons, n_steps), np.int64)
    nf, nb = code.shape
    for f in range(nf):
        s = step_of_frame[f]
        for b in range(nb):
            c = code[f, b]
            if c >= 0:
                ret[person_row[c], s] += 1
    return ret


@numba.njit(**JIT)
def truth_rows(present, kind, pedestrian, xy, lidar_pose, t, returns):
    """The truth-table rows of a batch of snapshots: step by step (snapshots 1..s-1), its
    present agents of kind ``pedestrian`` in ascending row: time (s), row, position (m), LIDAR
    returns (``returns[row, step - 1]``) and range from the LIDAR (m; ``math.hypot`` is
    numpy's ``hypot``). The order of ``np.nonzero(present[:, 1:].T)``."""
    npers, ns = present.shape
    n = 0
    for j in range(1, ns):
        for p in range(npers):
            n += present[p, j] and kind[p] == pedestrian
    tt = np.empty(n)
    rows = np.empty(n, np.int64)
    out_xy = np.empty((n, 2))
    ret = np.empty(n, np.int64)
    rng = np.empty(n)
    k = 0
    for j in range(1, ns):
        for p in range(npers):
            if present[p, j] and kind[p] == pedestrian:
                x = xy[p, j, 0]
                y = xy[p, j, 1]
                tt[k] = t[j]
                rows[k] = p
                out_xy[k, 0] = x
                out_xy[k, 1] = y
                ret[k] = returns[p, j - 1]
                rng[k] = math.hypot(x - lidar_pose[j, 0], y - lidar_pose[j, 1])
                k += 1
    return tt, rows, out_xy, ret, rng
