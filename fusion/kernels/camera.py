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

from fusion.camera_constants import (
    BOX_FALSE,
    BOX_LOOKALIKE,
    FALSE_BOX_RANGE_M,
    MAX_EDGE_ANGLE_RAD,
    MIN_TARGET_RANGE_M,
    MIN_VISIBLE_RAYS,
    TARGET_CLEARANCE_M,
    VISIBILITY_RAY_FRACTIONS,
)
from fusion.kernels.common import JIT
from fusion.kernels.raycast import _circle_t, _segment_t
from fusion.raycast import _EPS


@numba.njit(**JIT)
def _mount(pose, mx, my):
    c = math.cos(pose[2])
    s = math.sin(pose[2])
    return pose[0] + c * mx - s * my, pose[1] + s * mx + c * my


@numba.njit(**JIT)
def targets(true_pose, person_frame, person_xy, lookalike_xy, mount_x_m, mount_y_m,
            max_range_m, min_range_m, lookalike_code):
    """Persons, then every frame's lookalikes, seen from the nominal camera centre within
    ``(min_range_m, max_range_m]``: frame, xy, kind, source (person row or lookalike index),
    centre, offset and range of each."""
    nf, npers, nl = len(true_pose), len(person_frame), len(lookalike_xy)
    cam0 = np.empty((nf, 2))
    for f in range(nf):
        cam0[f, 0], cam0[f, 1] = _mount(true_pose[f], mount_x_m, mount_y_m)
    n = npers + nf * nl
    frame = np.empty(n, np.int64)
    xy = np.empty((n, 2))
    kind = np.empty(n, np.int64)
    src = np.empty(n, np.int64)
    o = np.empty((n, 2))
    v = np.empty((n, 2))
    rng = np.empty(n)
    k = 0
    for i in range(n):
        if i < npers:
            f, tx, ty, kd, sc = person_frame[i], person_xy[i, 0], person_xy[i, 1], i, i
        else:
            f = (i - npers) // nl
            j = (i - npers) % nl
            tx, ty, kd, sc = lookalike_xy[j, 0], lookalike_xy[j, 1], lookalike_code, j
        vx = tx - cam0[f, 0]
        vy = ty - cam0[f, 1]
        r = math.hypot(vx, vy)
        if not (r <= max_range_m and r > min_range_m):
            continue
        frame[k] = f
        xy[k, 0] = tx
        xy[k, 1] = ty
        kind[k] = kd
        src[k] = sc
        o[k, 0] = cam0[f, 0]
        o[k, 1] = cam0[f, 1]
        v[k, 0] = vx
        v[k, 1] = vy
        rng[k] = r
        k += 1
    return frame[:k], xy[:k], kind[:k], src[:k], o[:k], v[:k], rng[:k]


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


@numba.njit(**JIT)
def _wrap(a):
    return (a + np.pi) % (2.0 * np.pi) - np.pi


@numba.njit(**JIT)
def image_angles(atan, true_pose, frame, yaw_rad, yaw_err_rad, r, halfwidth_m):
    """Bearing of each target off each camera's true axis, and the sine of its silhouette's
    angular half-width (for numpy's ``arcsin``): (c, n) arrays."""
    nc, n = atan.shape
    b = np.empty((nc, n))
    ratio = np.empty((nc, n))
    for j in range(nc):
        for i in range(n):
            yaw_t = (true_pose[frame[i], 2] + yaw_rad[j]) + yaw_err_rad[j]
            b[j, i] = _wrap(atan[j, i] - yaw_t)
            ratio[j, i] = min(1.0, halfwidth_m / max(r[j, i], 1e-9))
    return b, ratio


@numba.njit(**JIT)
def edge_angles(b, h, half_fov_rad, max_edge_rad):
    """Left, middle, right edge bearings (c, n, 3) and whether all lie in the image."""
    nc, n = b.shape
    ang = np.empty((nc, n, 3))
    ok = np.empty((nc, n), np.bool_)
    for j in range(nc):
        for i in range(n):
            ang[j, i, 0] = b[j, i] + h[j, i]
            ang[j, i, 1] = b[j, i]
            ang[j, i, 2] = b[j, i] - h[j, i]
            m = max(abs(ang[j, i, 0]), abs(ang[j, i, 1]), abs(ang[j, i, 2]))
            ok[j, i] = abs(b[j, i]) < half_fov_rad and m < max_edge_rad
    return ang, ok


@numba.njit(**JIT)
def image_columns(tan, fx, width_px, ok, r, range50_m, range_scale_m):
    """Columns ``u = W/2 - fx tan(angle)`` of the edges; ``ok`` also needs the middle column
    inside the image. With the detector's logistic argument ``(r - r50) / scale``."""
    nc, n, _ = tan.shape
    u = np.empty((nc, n, 3))
    z = np.empty((nc, n))
    for j in range(nc):
        for i in range(n):
            for k in range(3):
                u[j, i, k] = width_px / 2.0 - fx[j] * tan[j, i, k]
            ok[j, i] = ok[j, i] and u[j, i, 1] >= 0 and u[j, i, 1] <= width_px
            z[j, i] = (r[j, i] - range50_m) / range_scale_m
    return u, ok, z


@numba.njit(**JIT)
def assemble(frame, kind, src, ok, u, noise, detect_near, exp_z, person_scale, lookalike_p,
             uniform, n_false, false_u, false_range, fx0, halfwidth_m, width_px, n_frames,
             box_false):
    """Boxes camera by camera: the detected targets (``uniform < p_detect`` with noise, true
    persons without), then the camera's false boxes; columns clipped to the image. A person's
    ``p_detect`` is the range model times its ``person_scale``; a lookalike's is
    ``lookalike_p[frame, index]``."""
    nc, n = ok.shape
    m = 0
    det = np.zeros((nc, n), np.bool_)
    for j in range(nc):
        for i in range(n):
            if noise:
                if kind[i] >= 0:
                    p = detect_near / (1 + exp_z[j, i]) * person_scale[src[i]]
                else:
                    p = lookalike_p[frame[i], src[i]]
                det[j, i] = ok[j, i] and uniform[j, i] < p
            else:
                det[j, i] = ok[j, i] and kind[i] >= 0
            m += det[j, i]
    m += n_false.sum()
    out_f = np.empty(m, np.int64)
    out_c = np.empty(m, np.int64)
    out_u = np.empty((m, 3))
    out_t = np.empty(m, np.int64)
    r = 0
    q = 0
    for j in range(nc):
        for i in range(n):
            if det[j, i]:
                out_f[r] = frame[i]
                out_c[r] = j
                for k in range(3):
                    out_u[r, k] = min(max(u[j, i, k], 0.0), width_px)
                out_t[r] = kind[i]
                r += 1
        for f in range(n_frames):
            for _ in range(n_false[j, f]):
                um = false_u[q]
                w = 2 * fx0 * halfwidth_m / false_range[q]
                out_f[r] = f
                out_c[r] = j
                out_u[r, 0] = min(max(um - w / 2, 0.0), width_px)
                out_u[r, 1] = min(max(um, 0.0), width_px)
                out_u[r, 2] = min(max(um + w / 2, 0.0), width_px)
                out_t[r] = box_false
                q += 1
                r += 1
    return out_f, out_c, out_u, out_t


@numba.njit(**JIT)
def draw_and_assemble(rng, frame, kind, src, ok, u, detect_near, exp_z, person_scale,
                      lookalike_p, false_per_frame, width_px, false_range_lo_m,
                      false_range_hi_m, pixel_sigma_px, fx0, halfwidth_m, n_frames, box_false):
    """The detector's draws and :func:`assemble` with noise, in one call.

    The draws are the reference's, in its order (numba's ``Generator`` methods run numpy's
    algorithms on the generator's own bit stream): camera by camera ``random(targets)``, then
    with false boxes ``poisson(false_per_frame, n_frames)`` and, when any, ``uniform(0,
    width_px, total)`` and ``uniform(lo, hi, total)``; after the boxes are assembled,
    ``normal(0, pixel_sigma_px, (boxes, 3))`` for :func:`add_pixel_noise`.
    """
    nc, n = ok.shape
    uniform = np.empty((nc, n))
    n_false = np.zeros((nc, n_frames), np.int64)
    false_u = np.empty(0)
    false_range = np.empty(0)
    for j in range(nc):
        uniform[j] = rng.random(n)
        if false_per_frame > 0:
            n_false[j] = rng.poisson(false_per_frame, n_frames)
            tot = n_false[j].sum()
            if tot:
                false_u = np.concatenate((false_u, rng.uniform(0.0, width_px, tot)))
                false_range = np.concatenate(
                    (false_range, rng.uniform(false_range_lo_m, false_range_hi_m, tot)))
    fr, cm, out_u, tr = assemble(frame, kind, src, ok, u, True, detect_near, exp_z,
                                 person_scale, lookalike_p, uniform, n_false, false_u,
                                 false_range, fx0, halfwidth_m, width_px, n_frames, box_false)
    if len(out_u) and pixel_sigma_px > 0:
        out_u = add_pixel_noise(out_u, rng.normal(0.0, pixel_sigma_px, (len(out_u), 3)))
    return fr, cm, out_u, tr


@numba.njit(**JIT)
def add_pixel_noise(u, noise):
    """``np.sort(u + noise, axis=1)`` for (m, 3) arrays."""
    m = len(u)
    out = np.empty((m, 3))
    for i in range(m):
        a = u[i, 0] + noise[i, 0]
        b = u[i, 1] + noise[i, 1]
        c = u[i, 2] + noise[i, 2]
        if a > b:
            a, b = b, a
        if b > c:
            b, c = c, b
        if a > b:
            a, b = b, a
        out[i, 0] = a
        out[i, 1] = b
        out[i, 2] = c
    return out


@numba.njit(**JIT)
def back_project_origin(believed_pose, frame, u, mount_x_m, mount_y_m, width_px, fx_px):
    """Believed camera centre of each box, and ``(W/2 - u) / fx`` for numpy's ``arctan``."""
    m = len(frame)
    origin = np.empty((m, 2))
    arg = np.empty((m, 3))
    for i in range(m):
        origin[i, 0], origin[i, 1] = _mount(believed_pose[frame[i]], mount_x_m, mount_y_m)
        for k in range(3):
            arg[i, k] = (width_px / 2.0 - u[i, k]) / fx_px
    return origin, arg


@numba.njit(**JIT)
def back_project_bearing(believed_pose, frame, camera, yaw_rad, b):
    """Map-frame bearings ``wrap(yaw + camera yaw + b)`` of the box edges."""
    m = len(frame)
    out = np.empty((m, 3))
    for i in range(m):
        base = believed_pose[frame[i], 2] + yaw_rad[camera[i]]
        for k in range(3):
            out[i, k] = _wrap(base + b[i, k])
    return out


def _constants(rig) -> dict:
    """What :func:`detect` needs of ``rig`` besides the frames: its config's numbers as floats,
    the true camera mounts and focal lengths, and the module constants. Worked out once per
    rig and kept on it (again when its config or calibration object is replaced)."""
    kept = getattr(rig, "_kernel_constants", None)
    if kept is not None and kept[0] is rig.config and kept[1] is rig.calibration:
        return kept[2]
    c, cal = rig.config, rig.calibration
    f64 = np.float64
    lo, hi = FALSE_BOX_RANGE_M
    k = {
        "mount_x_m": float(c.mount_x_m), "mount_y_m": float(c.mount_y_m),
        "max_range_m": float(c.max_range_m), "halfwidth_m": float(c.person_halfwidth_m),
        "width_px": float(c.width_px), "detect_near": float(c.detect_prob_near),
        "range50_m": float(c.detect_range50_m), "range_scale_m": float(c.detect_range_scale_m),
        "false_per_frame": float(c.false_boxes_per_frame), "false_lo_m": float(lo),
        "false_hi_m": float(hi), "pixel_sigma_px": float(c.pixel_sigma_px),
        "half_fov_rad": float(np.radians(c.hfov_deg) / 2), "fx0": c.fx_px,
        # true mounts and focal lengths of the cameras (nominal + calibration error)
        "mx": np.ascontiguousarray(c.mount_x_m + cal.xy_err_m[:, 0], f64),
        "my": np.ascontiguousarray(c.mount_y_m + cal.xy_err_m[:, 1], f64),
        "fx": np.ascontiguousarray(c.fx_px * cal.focal_scale, f64),
        "yaw_err_rad": np.ascontiguousarray(cal.yaw_err_rad, f64),
        "fractions": np.array(VISIBILITY_RAY_FRACTIONS, f64),
        "box_false": BOX_FALSE, "box_lookalike": BOX_LOOKALIKE,
        "max_edge_rad": MAX_EDGE_ANGLE_RAD, "min_range_m": MIN_TARGET_RANGE_M,
        "min_visible": MIN_VISIBLE_RAYS, "clearance_m": TARGET_CLEARANCE_M, "eps": _EPS,
    }
    rig._kernel_constants = (rig.config, rig.calibration, k)
    return k


def detect(rig, true_pose, believed_pose, person_frame, person_xy, segments, lookalike_xy,
           rng, noise, body_radius_m, person_scale, lookalike_p):
    """:meth:`fusion.camera.CameraRig.detect` of ``rig`` (same arguments, same boxes), as the
    fields of :class:`fusion.camera.Boxes`: frame, camera, u_px, origin_xy, bearing_rad,
    truth."""
    k = _constants(rig)
    f64 = np.float64
    true_pose = np.ascontiguousarray(true_pose, f64).reshape(-1, 3)
    believed_pose = np.ascontiguousarray(believed_pose, f64).reshape(-1, 3)
    nf, nc = len(true_pose), len(rig._yaw)
    pf = np.ascontiguousarray(person_frame, np.int64).reshape(-1)
    pxy = np.ascontiguousarray(person_xy, f64).reshape(-1, 2)
    look = np.ascontiguousarray(lookalike_xy, f64).reshape(-1, 2)
    if noise and rng is None:
        raise ValueError("CameraRig.detect: rng is required when noise=True")
    tgt_frame, tgt_xy, tgt_kind, tgt_src, o, v, rng_m = targets(
        true_pose, pf, pxy, look, k["mount_x_m"], k["mount_y_m"], k["max_range_m"],
        k["min_range_m"], k["box_lookalike"])
    half = np.arcsin(np.minimum(1.0, k["halfwidth_m"] / rng_m))
    brg = np.arctan2(v[:, 1], v[:, 0])
    circles = np.empty((len(pxy), 3))
    circles[:, :2] = pxy
    circles[:, 2] = body_radius_m
    own = np.where(tgt_kind >= 0, tgt_kind, -1)
    vis = visible(o, rng_m, brg, half, tgt_frame, own,
                  np.ascontiguousarray(segments, f64).reshape(-1, 4), circles, pf,
                  k["fractions"], k["clearance_m"], k["min_visible"], nf, k["eps"])
    tgt_frame, tgt_xy, tgt_kind, tgt_src = (tgt_frame[vis], tgt_xy[vis], tgt_kind[vis],
                                            tgt_src[vis])
    nt = len(tgt_frame)
    # Every visible target in every camera's image: (camera, target) arrays; numpy evaluates
    # the arc tangents, arc sines, tangents and exponentials.
    vx, vy, r = camera_vectors(true_pose, tgt_frame, np.ascontiguousarray(tgt_xy), k["mx"],
                               k["my"])
    b, ratio = image_angles(np.arctan2(vy, vx), true_pose, tgt_frame, rig._yaw,
                            k["yaw_err_rad"], r, k["halfwidth_m"])
    ang, ok = edge_angles(b, np.arcsin(ratio), k["half_fov_rad"], k["max_edge_rad"])
    fx0 = k["fx0"]
    u, ok, z = image_columns(np.tan(ang), k["fx"], k["width_px"], ok, r, k["range50_m"],
                             k["range_scale_m"])
    scale = np.ascontiguousarray(person_scale, f64)
    look_p = np.ascontiguousarray(lookalike_p, f64)
    if noise:
        # The detector's draws, camera by camera in the reference's order, in the kernel.
        fr, cm, u, tr = draw_and_assemble(
            rng, tgt_frame, tgt_kind, tgt_src, ok, u, k["detect_near"], np.exp(z), scale,
            look_p, k["false_per_frame"], k["width_px"], k["false_lo_m"], k["false_hi_m"],
            k["pixel_sigma_px"], fx0, k["halfwidth_m"], nf, k["box_false"])
    else:
        fr, cm, u, tr = assemble(
            tgt_frame, tgt_kind, tgt_src, ok, u, False, k["detect_near"], z, scale, look_p,
            np.empty((nc, nt)), np.zeros((nc, nf), np.int64), np.zeros(0), np.zeros(0), fx0,
            k["halfwidth_m"], k["width_px"], nf, k["box_false"])
    origin, arg = back_project_origin(believed_pose, fr, u, k["mount_x_m"], k["mount_y_m"],
                                      k["width_px"], fx0)
    bearing = back_project_bearing(believed_pose, fr, cm, rig._yaw, np.arctan(arg))
    return fr, cm, u, origin, bearing, tr
