"""Camera detections with compiled loops: :meth:`fusion.camera.CameraRig.detect`, same boxes.

The reference tests visibility with flat (ray, obstacle) arrays and projects the targets
camera by camera. Here the target list, the camera positions and the visibility rays are
compiled loops, and the projection runs once over all cameras (numpy evaluates the arc
tangents, arc sines, tangents and exponentials, elementwise as in the reference); the
detector's random draws are taken camera by camera in the reference's order.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from fusion.geometry import wrap_angle
from fusion.kernels.common import JIT
from fusion.kernels.raycast import _circle_t, _segment_t


@numba.njit(**JIT)
def _mount(pose, mx, my):
    c = math.cos(pose[2])
    s = math.sin(pose[2])
    return pose[0] + c * mx - s * my, pose[1] + s * mx + c * my


@numba.njit(**JIT)
def targets(true_pose, person_frame, person_xy, lookalike_xy, mount_x_m, mount_y_m,
            max_range_m, min_range_m, lookalike_code):
    """Persons, then every frame's lookalikes, seen from the nominal camera centre within
    ``(min_range_m, max_range_m]``: frame, xy, kind, centre, offset and range of each."""
    nf, npers, nl = len(true_pose), len(person_frame), len(lookalike_xy)
    cam0 = np.empty((nf, 2))
    for f in range(nf):
        cam0[f, 0], cam0[f, 1] = _mount(true_pose[f], mount_x_m, mount_y_m)
    n = npers + nf * nl
    frame = np.empty(n, np.int64)
    xy = np.empty((n, 2))
    kind = np.empty(n, np.int64)
    o = np.empty((n, 2))
    v = np.empty((n, 2))
    rng = np.empty(n)
    k = 0
    for i in range(n):
        if i < npers:
            f, tx, ty, kd = person_frame[i], person_xy[i, 0], person_xy[i, 1], i
        else:
            f = (i - npers) // nl
            j = (i - npers) % nl
            tx, ty, kd = lookalike_xy[j, 0], lookalike_xy[j, 1], lookalike_code
        vx = tx - cam0[f, 0]
        vy = ty - cam0[f, 1]
        r = math.hypot(vx, vy)
        if not (r <= max_range_m and r > min_range_m):
            continue
        frame[k] = f
        xy[k, 0] = tx
        xy[k, 1] = ty
        kind[k] = kd
        o[k, 0] = cam0[f, 0]
        o[k, 1] = cam0[f, 1]
        v[k, 0] = vx
        v[k, 1] = vy
        rng[k] = r
        k += 1
    return frame[:k], xy[:k], kind[:k], o[:k], v[:k], rng[:k]


@numba.njit(**JIT)
def visible(o, rng, bearing, half, frame, own_circle, segments, circles, circle_frame,
            fractions, clearance_m, min_visible, n_frames, eps):
    """Whether at least ``min_visible`` of the rays to each target reach it unobstructed.

    Ray ``k`` ends at ``o + rng cos(f_k half) (cos(bearing + f_k half), sin(...))``; it is
    blocked by a segment or by a circle of the target's frame other than its own that it
    hits closer than ``clearance_m`` before its end.
    """
    n = len(rng)
    # Circles grouped by frame (counting sort, stable).
    start = np.zeros(n_frames + 1, np.int64)
    for c in range(len(circle_frame)):
        start[circle_frame[c] + 1] += 1
    for f in range(n_frames):
        start[f + 1] += start[f]
    order = np.empty(len(circle_frame), np.int64)
    fill = start[:-1].copy()
    for c in range(len(circle_frame)):
        f = circle_frame[c]
        order[fill[f]] = c
        fill[f] += 1
    out = np.zeros(n, np.bool_)
    for i in range(n):
        n_vis = 0
        ox = o[i, 0]
        oy = o[i, 1]
        for fk in fractions:
            kh = fk * half[i]
            a = bearing[i] + kh
            rr = rng[i] * math.cos(kh)
            vx = (ox + rr * math.cos(a)) - ox
            vy = (oy + rr * math.sin(a)) - oy
            dist = math.hypot(vx, vy)
            dd = max(dist, 1e-9)
            dx = vx / dd
            dy = vy / dd
            lim = dist - clearance_m
            blocked = False
            if len(segments):
                t_min = np.inf
                for s in range(len(segments)):
                    t = _segment_t(ox, oy, dx, dy, segments[s, 0], segments[s, 1],
                                   segments[s, 2], segments[s, 3], eps)
                    t_min = min(t_min, t)
                blocked = t_min < lim
            if not blocked:
                f = frame[i]
                for q in range(start[f], start[f + 1]):
                    c = order[q]
                    if c == own_circle[i]:
                        continue
                    if _circle_t(ox, oy, dx, dy, circles[c, 0], circles[c, 1],
                                 circles[c, 2]) < lim:
                        blocked = True
                        break
            n_vis += not blocked
        out[i] = n_vis >= min_visible
    return out


@numba.njit(**JIT)
def camera_vectors(true_pose, frame, xy, mount_x_m, mount_y_m):
    """Offset and range from every camera (true mount) to every target: (c, n) arrays."""
    nc, n = len(mount_x_m), len(frame)
    vx = np.empty((nc, n))
    vy = np.empty((nc, n))
    r = np.empty((nc, n))
    for j in range(nc):
        for i in range(n):
            cx, cy = _mount(true_pose[frame[i]], mount_x_m[j], mount_y_m[j])
            vx[j, i] = xy[i, 0] - cx
            vy[j, i] = xy[i, 1] - cy
            r[j, i] = math.hypot(vx[j, i], vy[j, i])
    return vx, vy, r


def detect(rig, true_pose, believed_pose, person_frame, person_xy, segments, lookalike_xy,
           rng, noise, body_radius_m):
    """:meth:`fusion.camera.CameraRig.detect` of ``rig`` (same arguments, same boxes)."""
    from fusion.camera import (
        BOX_FALSE,
        BOX_LOOKALIKE,
        FALSE_BOX_RANGE_M,
        MAX_EDGE_ANGLE_RAD,
        MIN_TARGET_RANGE_M,
        MIN_VISIBLE_RAYS,
        TARGET_CLEARANCE_M,
        VISIBILITY_RAY_FRACTIONS,
        Boxes,
    )
    from fusion.raycast import _EPS

    c = rig.config
    cal = rig.calibration
    f64 = np.float64
    true_pose = np.ascontiguousarray(true_pose, f64).reshape(-1, 3)
    believed_pose = np.ascontiguousarray(believed_pose, f64).reshape(-1, 3)
    nf, nc = len(true_pose), len(rig._yaw)
    pf = np.ascontiguousarray(person_frame, np.int64).reshape(-1)
    pxy = np.ascontiguousarray(person_xy, f64).reshape(-1, 2)
    look = np.ascontiguousarray(lookalike_xy, f64).reshape(-1, 2)
    tgt_frame, tgt_xy, tgt_kind, o, v, rng_m = targets(
        true_pose, pf, pxy, look, float(c.mount_x_m), float(c.mount_y_m), float(c.max_range_m),
        MIN_TARGET_RANGE_M, BOX_LOOKALIKE)
    half = np.arcsin(np.minimum(1.0, c.person_halfwidth_m / rng_m))
    brg = np.arctan2(v[:, 1], v[:, 0])
    circles = np.empty((len(pxy), 3))
    circles[:, :2] = pxy
    circles[:, 2] = body_radius_m
    own = np.where(tgt_kind >= 0, tgt_kind, -1)
    vis = visible(o, rng_m, brg, half, tgt_frame, own,
                  np.ascontiguousarray(segments, f64).reshape(-1, 4), circles, pf,
                  np.array(VISIBILITY_RAY_FRACTIONS, f64), TARGET_CLEARANCE_M, MIN_VISIBLE_RAYS,
                  nf, _EPS)
    tgt_frame, tgt_xy, tgt_kind = tgt_frame[vis], tgt_xy[vis], tgt_kind[vis]
    nt = len(tgt_frame)
    # Every visible target in every camera's image: (camera, target) arrays.
    mx = c.mount_x_m + cal.xy_err_m[:, 0]
    my = c.mount_y_m + cal.xy_err_m[:, 1]
    vx, vy, r = camera_vectors(true_pose, tgt_frame, np.ascontiguousarray(tgt_xy), mx, my)
    yaw_t = (true_pose[tgt_frame, 2][None, :] + rig._yaw[:, None]) + cal.yaw_err_rad[:, None]
    b = wrap_angle(np.arctan2(vy, vx) - yaw_t)
    h = np.arcsin(np.minimum(1.0, c.person_halfwidth_m / np.maximum(r, 1e-9)))
    fx0 = c.fx_px
    fx = fx0 * cal.focal_scale
    ang = np.stack([b + h, b, b - h], axis=-1)
    ok = ((np.abs(b) < np.radians(c.hfov_deg) / 2)
          & (np.abs(ang).max(axis=2) < MAX_EDGE_ANGLE_RAD))
    u = c.width_px / 2.0 - fx[:, None, None] * np.tan(ang)
    ok &= (u[:, :, 1] >= 0) & (u[:, :, 1] <= c.width_px)
    if noise:
        if rng is None:
            raise ValueError("CameraRig.detect: rng is required when noise=True")
        pdet = np.where(tgt_kind[None, :] >= 0,
                        c.detect_prob_near / (1 + np.exp((r - c.detect_range50_m)
                                                         / c.detect_range_scale_m)),
                        c.lookalike_prob)
    else:
        ok &= tgt_kind[None, :] >= 0
    rows_f, rows_c, rows_u, rows_truth = [], [], [], []
    for j in range(nc):
        okj = ok[j]
        if noise:
            okj = okj & (rng.random(nt) < pdet[j])
        rows_f.append(tgt_frame[okj])
        rows_c.append(np.full(int(okj.sum()), j))
        rows_u.append(np.clip(u[j][okj], 0.0, c.width_px))
        rows_truth.append(tgt_kind[okj])
        if noise and c.false_boxes_per_frame > 0:
            nfp = rng.poisson(c.false_boxes_per_frame, nf)
            tot = int(nfp.sum())
            if tot:
                um = rng.uniform(0, c.width_px, tot)
                w = 2 * fx0 * c.person_halfwidth_m / rng.uniform(*FALSE_BOX_RANGE_M, tot)
                rows_f.append(np.repeat(np.arange(nf), nfp))
                rows_c.append(np.full(tot, j))
                rows_u.append(np.clip(np.column_stack([um - w / 2, um, um + w / 2]), 0.0,
                                      c.width_px))
                rows_truth.append(np.full(tot, BOX_FALSE))
    fr = np.concatenate(rows_f)
    cm = np.concatenate(rows_c)
    u = np.concatenate(rows_u)
    tr = np.concatenate(rows_truth)
    if noise and len(u) and c.pixel_sigma_px > 0:
        u = np.sort(u + rng.normal(0.0, c.pixel_sigma_px, u.shape), axis=1)
    origin, bearing = rig.back_project(u, fr, cm, believed_pose)
    return Boxes(fr.astype(np.int64), cm.astype(np.int64), u, origin, bearing,
                 tr.astype(np.int64))
