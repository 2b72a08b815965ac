"""Recorded ROS bags in: laser scans, sensor poses and people-tracker outputs as arrays.

Bags are read with the pure-Python ``rosbags`` library (ROS 1 ``.bag`` files, or ROS 2 bag
folders with sqlite3 or mcap storage), without a ROS installation. Message types come from
the definitions the bag carries (every ROS 1 bag, ROS 2 bags of Iron and later); a ROS 2 bag
without them is read with the ROS 2 Humble types plus the people-tracker types of
:data:`PEOPLE_MESSAGE_DEFINITIONS`.

Time: every message is put at its header stamp (the sensor's time), not the bag's receive
time: scans that arrived late are put back where they were taken, and the messages are
sorted by stamp (a stamp seen twice on one topic is kept once). A message whose header
stamp is empty (0) is put at its bag time.

Everything a user can get wrong (a missing file, a file that is not a bag, a topic the bag
does not have, a topic of another message type, a message that does not decode) raises
:class:`BagError` with one line naming the file, the topic and what was expected.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from campus_core.registry import Registry
from fusion.errors import FusionConfigError

#: Message types of a laser scan.
SCAN_TYPES = ("sensor_msgs/msg/LaserScan",)
#: Message types a sensor pose is read from (``--pose-topic``).
POSE_TYPES = ("nav_msgs/msg/Odometry", "geometry_msgs/msg/PoseStamped",
              "geometry_msgs/msg/PoseWithCovarianceStamped",
              "geometry_msgs/msg/TransformStamped")
#: Message types of a transform tree (``--tf``).
TF_TYPES = ("tf2_msgs/msg/TFMessage", "tf/msg/tfMessage")
#: Message type of the labelled leg positions of the leg_tracker training bags.
POSE_ARRAY_TYPES = ("geometry_msgs/msg/PoseArray",)


class BagError(FusionConfigError):
    """A bag, topic or message is not what was expected (one line: file, topic, what)."""


@dataclass(frozen=True)
class ScanLog:
    """Laser scans of one topic, in stamp order.

    Attributes
    ----------
    t_s : (f,) float array
        Header stamps (s), strictly increasing.
    range_m : (f, b) float array
        Ranges (m); ``inf`` where the beam gave no valid return (NaN, inf, outside
        ``[range_min, range_max)``, or past the scan's own beams when scans differ in length).
    angle_min_rad, angle_step_rad : (f,) float arrays
        Angle of beam 0 and between beams, per scan, in the scan's frame (rad, CCW).
    range_max_m : (f,) float array
        The scanner's stated maximum range per scan (m).
    frame_id : str
        The scans' frame (of the first scan).
    topic : str
    n_late : int
        Scans whose header stamp is earlier than the previous scan's (arrived out of order).
    n_duplicate : int
        Scans dropped because their stamp was already seen.
    """

    t_s: np.ndarray
    range_m: np.ndarray
    angle_min_rad: np.ndarray
    angle_step_rad: np.ndarray
    range_max_m: np.ndarray
    frame_id: str
    topic: str
    n_late: int = 0
    n_duplicate: int = 0

    def __len__(self) -> int:
        return len(self.t_s)

    def angles_rad(self) -> np.ndarray:
        """Beam angles per scan, (f, b) (rad)."""
        b = self.range_m.shape[1]
        return self.angle_min_rad[:, None] + self.angle_step_rad[:, None] * np.arange(b)

    def points(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Valid returns as sensor-frame points: ``xy`` (p, 2), ``frame`` (p,), ``beam`` (p,),
        frame-major, beam order."""
        f, b = np.nonzero(np.isfinite(self.range_m))
        r = self.range_m[f, b]
        a = self.angle_min_rad[f] + self.angle_step_rad[f] * b
        return np.c_[r * np.cos(a), r * np.sin(a)], f, b

    def select(self, keep: np.ndarray) -> ScanLog:
        """The scans where ``keep`` (bool (f,) or indices)."""
        return ScanLog(self.t_s[keep], self.range_m[keep], self.angle_min_rad[keep],
                       self.angle_step_rad[keep], self.range_max_m[keep], self.frame_id,
                       self.topic, self.n_late, self.n_duplicate)


@dataclass(frozen=True)
class PoseLog:
    """Planar poses of the sensor (or the vehicle) in stamp order.

    Attributes
    ----------
    t_s : (k,) float array
        Stamps (s), strictly increasing.
    pose : (k, 3) float array
        x, y (m), yaw (rad, CCW from +x, unwrapped) in ``frame_id``.
    frame_id : str
        The frame the poses are given in (the parent frame).
    """

    t_s: np.ndarray
    pose: np.ndarray
    frame_id: str

    def at(self, t_s: np.ndarray) -> np.ndarray:
        """Poses linearly interpolated at ``t_s`` (held constant outside), (n, 3)."""
        t = np.asarray(t_s, float)
        return np.column_stack([np.interp(t, self.t_s, self.pose[:, i]) for i in range(3)])


# -------------------------------------------------------------- opening and topics
@contextmanager
def open_bags(paths: Sequence[str | Path]) -> Iterator[object]:
    """An open ``rosbags.highlevel.AnyReader`` over ``paths`` (all ROS 1 or one ROS 2 kind).

    Raises
    ------
    BagError
        A path is missing, is not a bag, or ROS 1 and ROS 2 bags are mixed.
    """
    from rosbags.highlevel import AnyReader
    from rosbags.typesys import Stores, get_typestore

    ps = [Path(p) for p in paths]
    if not ps:
        raise BagError("no bag given (expected one or more .bag files or ROS 2 bag folders)")
    for p in ps:
        if not p.exists():
            raise BagError(f"{p}: no such file or folder (expected a ROS bag)")
        if p.is_file() and p.suffix != ".bag":
            raise BagError(f"{p}: expected a ROS 1 .bag file or a ROS 2 bag folder")
    kinds = {p.suffix == ".bag" for p in ps}
    if len(kinds) > 1:
        raise BagError(f"{', '.join(map(str, ps))}: ROS 1 and ROS 2 bags cannot be read "
                       "together (expected bags of one kind)")
    store = get_typestore(Stores.ROS2_HUMBLE)
    store.register(people_types())
    try:
        reader = AnyReader(ps, default_typestore=store)
        reader.open()
    except Exception as exc:  # rosbags raises several kinds for a corrupt file
        raise BagError(f"{_names(ps)}: not a readable ROS bag ({_why(exc)})") from None
    try:
        yield reader
    finally:
        reader.close()


def _names(ps: Sequence[Path]) -> str:
    return ", ".join(str(p) for p in ps)


def _why(exc: BaseException) -> str:
    text = " ".join(str(exc).split()) or type(exc).__name__
    return text if len(text) <= 160 else text[:157] + "..."


def topic_connections(reader, topic: str, types: Sequence[str], paths: Sequence[Path],
                      what: str) -> list:
    """The reader's connections of ``topic``, checked to carry one of ``types``.

    Raises
    ------
    BagError
        No such topic (the message lists the bag's topics) or another message type.
    """
    name = _names(paths)
    conns = [c for c in reader.connections if c.topic == topic]
    if not conns:
        have = sorted({f"{c.topic} ({c.msgtype})" for c in reader.connections})
        raise BagError(f"{name}: no topic {topic!r} (expected {what}; the bag has "
                       f"{', '.join(have) or 'no topics'})")
    bad = sorted({c.msgtype for c in conns if c.msgtype not in types})
    if bad:
        raise BagError(f"{name}: topic {topic!r} is {bad[0]}, expected {what} "
                       f"({' or '.join(types)})")
    return conns


def _messages(reader, conns, paths, topic) -> Iterator[tuple[int, object]]:
    """(bag time ns, decoded message) of ``conns`` in bag order."""
    try:
        for c, t_ns, raw in reader.messages(connections=conns):
            try:
                msg = reader.deserialize(raw, c.msgtype)
            except Exception as exc:
                raise BagError(f"{_names(paths)}: topic {topic!r}: a {c.msgtype} message "
                               f"does not decode ({_why(exc)})") from None
            yield t_ns, msg
    except BagError:
        raise
    except Exception as exc:
        raise BagError(f"{_names(paths)}: topic {topic!r}: the bag is damaged "
                       f"({_why(exc)})") from None


def _stamp(msg, t_ns: int) -> float:
    """Header stamp (s), or the bag time when the stamp is empty."""
    st = msg.header.stamp
    s = st.sec + st.nanosec * 1e-9
    return s if s > 0 else t_ns * 1e-9


def _order(t: np.ndarray) -> tuple[np.ndarray, int, int]:
    """Indices that sort ``t`` keeping the first of equal stamps; late and duplicate counts."""
    late = int((np.diff(t) < 0).sum()) if len(t) > 1 else 0
    order = np.argsort(t, kind="stable")
    ts = t[order]
    first = np.r_[True, np.diff(ts) > 0] if len(ts) else np.zeros(0, bool)
    return order[first], late, int((~first).sum())


# -------------------------------------------------------------- scans
def read_scans(paths: Sequence[str | Path], topic: str) -> ScanLog:
    """The ``sensor_msgs/LaserScan`` messages of ``topic`` in ``paths``.

    Invalid returns (NaN, inf, below ``range_min`` or at/over ``range_max``: a scanner's
    "no echo") become ``inf``. Scans may differ in beam count and angles (each keeps its own).

    Raises
    ------
    BagError
        See :func:`topic_connections`; no scan at all; a scan with no beams or a
        non-positive angle increment.
    """
    ps = [Path(p) for p in paths]
    name = _names(ps)
    t, rows, amin, ainc, rmax, frames = [], [], [], [], [], []
    with open_bags(ps) as reader:
        conns = topic_connections(reader, topic, SCAN_TYPES, ps, "laser scans")
        for t_ns, m in _messages(reader, conns, ps, topic):
            r = np.asarray(m.ranges, np.float64)
            inc = float(m.angle_increment)
            if len(r) == 0 or not np.isfinite(inc) or inc == 0:
                raise BagError(f"{name}: topic {topic!r}: a scan with {len(r)} beams and "
                               f"angle_increment {inc} (expected beams and a non-zero "
                               "increment)")
            a0 = float(m.angle_min)
            if inc < 0:  # a scanner that sweeps clockwise: the same beams, CCW order
                r, a0, inc = r[::-1], a0 + inc * (len(r) - 1), -inc
            lo, hi = float(m.range_min), float(m.range_max)
            with np.errstate(invalid="ignore"):
                ok = np.isfinite(r) & (r >= max(lo, 0.0)) & (r < hi) & (r > 0)
            rows.append(np.where(ok, r, np.inf))
            t.append(_stamp(m, t_ns))
            amin.append(a0)
            ainc.append(inc)
            rmax.append(hi)
            frames.append(m.header.frame_id)
    if not t:
        raise BagError(f"{name}: topic {topic!r} has no messages (expected laser scans)")
    nb = max(len(r) for r in rows)
    rng = np.full((len(rows), nb), np.inf)
    for i, r in enumerate(rows):
        rng[i, :len(r)] = r
    order, late, dup = _order(np.asarray(t))
    return ScanLog(np.asarray(t)[order], rng[order], np.asarray(amin)[order],
                   np.asarray(ainc)[order], np.asarray(rmax)[order], frames[0], topic,
                   late, dup)


# -------------------------------------------------------------- poses
def _yaw(q) -> float:
    """Yaw (rad) of a quaternion (rotation about z of its planar part)."""
    return float(np.arctan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z)))


def _pose_of(msg) -> tuple[float, float, float]:
    """x, y, yaw of an Odometry / PoseStamped / PoseWithCovarianceStamped /
    TransformStamped."""
    if hasattr(msg, "transform"):
        tr = msg.transform
        return float(tr.translation.x), float(tr.translation.y), _yaw(tr.rotation)
    p = msg.pose
    p = p.pose if hasattr(p, "pose") else p  # the *WithCovariance layer
    return float(p.position.x), float(p.position.y), _yaw(p.orientation)


def _pose_log(t: list[float], xyz: list[tuple[float, float, float]], frame: str) -> PoseLog:
    order, _, _ = _order(np.asarray(t))
    pose = np.asarray(xyz, float).reshape(-1, 3)[order]
    if len(pose):
        pose[:, 2] = np.unwrap(pose[:, 2])
    return PoseLog(np.asarray(t, float)[order], pose, frame)


def read_poses(paths: Sequence[str | Path], topic: str) -> PoseLog:
    """The planar poses of ``topic`` (``nav_msgs/Odometry``, ``geometry_msgs/PoseStamped``,
    ``PoseWithCovarianceStamped`` or ``TransformStamped``).

    Raises
    ------
    BagError
        See :func:`topic_connections`; or no message.
    """
    ps = [Path(p) for p in paths]
    t, xyz, frame = [], [], ""
    with open_bags(ps) as reader:
        conns = topic_connections(reader, topic, POSE_TYPES, ps, "sensor poses")
        for t_ns, m in _messages(reader, conns, ps, topic):
            t.append(_stamp(m, t_ns))
            xyz.append(_pose_of(m))
            frame = frame or m.header.frame_id
    if not t:
        raise BagError(f"{_names(ps)}: topic {topic!r} has no messages (expected sensor poses)")
    return _pose_log(t, xyz, frame)


def read_tf(paths: Sequence[str | Path], frame: str, topic: str = "/tf") -> PoseLog:
    """The pose of ``frame`` from the transforms on ``topic`` whose child is ``frame``.

    The transforms' parent (e.g. ``odom`` or ``map``) is the frame of the poses; chains are
    not composed (give the frame whose parent is the fixed frame, e.g. ``base_link`` under
    ``odom``, and the scanner's mount is then taken as zero).

    Raises
    ------
    BagError
        See :func:`topic_connections`; or no transform has child ``frame``.
    """
    ps = [Path(p) for p in paths]
    t, xyz, parent, children = [], [], "", set()
    with open_bags(ps) as reader:
        conns = topic_connections(reader, topic, TF_TYPES, ps, "transforms")
        for t_ns, m in _messages(reader, conns, ps, topic):
            for tr in m.transforms:
                child = tr.child_frame_id.lstrip("/")
                children.add(child)
                if child == frame.lstrip("/"):
                    t.append(_stamp(tr, t_ns))
                    xyz.append(_pose_of(tr))
                    parent = parent or tr.header.frame_id
    if not t:
        raise BagError(f"{_names(ps)}: topic {topic!r}: no transform to frame {frame!r} "
                       f"(expected one of {', '.join(sorted(children)) or 'none'})")
    return _pose_log(t, xyz, parent)


def read_pose_arrays(paths: Sequence[str | Path], topic: str) -> list[np.ndarray]:
    """The positions of every ``geometry_msgs/PoseArray`` on ``topic``, one (k, 2) array per
    message in bag order (the leg_tracker training bags' ``/leg_cluster_positions``, whose
    stamps are empty and which pair with the scans by order)."""
    ps = [Path(p) for p in paths]
    out = []
    with open_bags(ps) as reader:
        conns = topic_connections(reader, topic, POSE_ARRAY_TYPES, ps, "pose arrays")
        for _, m in _messages(reader, conns, ps, topic):
            out.append(np.array([[p.position.x, p.position.y] for p in m.poses],
                                float).reshape(-1, 2))
    return out


# -------------------------------------------------------------- people-tracker outputs
#: One people message -> ``(track ids, xy (k, 2), vxy (k, 2))``.
PeopleImporter = Callable[[object], tuple[list[str], np.ndarray, np.ndarray]]

#: Message type -> importer of the persons it lists (``campus-mod perceive --people-topic``).
PEOPLE_IMPORTERS: Registry[PeopleImporter] = Registry("people message type",
                                                      group="people_importers")


def _rows(ids, xy, vxy) -> tuple[list[str], np.ndarray, np.ndarray]:
    return ([str(i) for i in ids], np.asarray(xy, float).reshape(-1, 2),
            np.asarray(vxy, float).reshape(-1, 2))


@PEOPLE_IMPORTERS.register("people_msgs/msg/People")
def import_people_msgs(msg) -> tuple[list[str], np.ndarray, np.ndarray]:
    """``people_msgs/People`` (ROS people stack): ``name`` is the track id, ``position`` and
    ``velocity`` as given."""
    return _rows([p.name for p in msg.people],
                 [[p.position.x, p.position.y] for p in msg.people],
                 [[p.velocity.x, p.velocity.y] for p in msg.people])


@PEOPLE_IMPORTERS.register("leg_tracker/msg/PersonArray")
def import_leg_tracker(msg) -> tuple[list[str], np.ndarray, np.ndarray]:
    """leg_tracker's ``PersonArray``: ``id`` and ``pose.position``; no velocity (zero)."""
    return _rows([p.id for p in msg.people],
                 [[p.pose.position.x, p.pose.position.y] for p in msg.people],
                 np.zeros((len(msg.people), 2)))


@PEOPLE_IMPORTERS.register("spencer_tracking_msgs/msg/TrackedPersons")
def import_spencer(msg) -> tuple[list[str], np.ndarray, np.ndarray]:
    """SPENCER's ``TrackedPersons``: ``track_id``, ``pose.pose.position`` and
    ``twist.twist.linear``."""
    return _rows([t.track_id for t in msg.tracks],
                 [[t.pose.pose.position.x, t.pose.pose.position.y] for t in msg.tracks],
                 [[t.twist.twist.linear.x, t.twist.twist.linear.y] for t in msg.tracks])


#: Message definitions of the people-tracker types, for ROS 2 bags that carry none (and for
#: writing such bags in tests). Interface definitions as the packages publish them.
PEOPLE_MESSAGE_DEFINITIONS = {
    "people_msgs/msg/Person": "string name\ngeometry_msgs/Point position\n"
                              "geometry_msgs/Point velocity\nfloat64 reliability\n"
                              "string[] tagnames\nstring[] tags\n",
    "people_msgs/msg/People": "std_msgs/Header header\npeople_msgs/Person[] people\n",
    "leg_tracker/msg/Person": "geometry_msgs/Pose pose\nuint32 id\n",
    "leg_tracker/msg/PersonArray": "std_msgs/Header header\nleg_tracker/Person[] people\n",
    "spencer_tracking_msgs/msg/TrackedPerson":
        "uint64 track_id\nbool is_occluded\nbool is_matched\nuint64 detection_id\n"
        "duration age\ngeometry_msgs/PoseWithCovariance pose\n"
        "geometry_msgs/TwistWithCovariance twist\n",
    "spencer_tracking_msgs/msg/TrackedPersons":
        "std_msgs/Header header\nspencer_tracking_msgs/TrackedPerson[] tracks\n",
}


#: vision_msgs (ROS 2 Humble, 4.x) definitions of camera detections, for ROS 2 bags that carry
#: none (``rosbags``' Humble store does not include vision_msgs).
VISION_MESSAGE_DEFINITIONS = {
    "vision_msgs/msg/Point2D": "float64 x\nfloat64 y\n",
    "vision_msgs/msg/Pose2D": "vision_msgs/Point2D position\nfloat64 theta\n",
    "vision_msgs/msg/BoundingBox2D": "vision_msgs/Pose2D center\nfloat64 size_x\n"
                                     "float64 size_y\n",
    "vision_msgs/msg/ObjectHypothesis": "string class_id\nfloat64 score\n",
    "vision_msgs/msg/ObjectHypothesisWithPose":
        "vision_msgs/ObjectHypothesis hypothesis\ngeometry_msgs/PoseWithCovariance pose\n",
    "vision_msgs/msg/Detection2D": "std_msgs/Header header\n"
                                   "vision_msgs/ObjectHypothesisWithPose[] results\n"
                                   "vision_msgs/BoundingBox2D bbox\nstring id\n",
    "vision_msgs/msg/Detection2DArray": "std_msgs/Header header\n"
                                        "vision_msgs/Detection2D[] detections\n",
}


def people_types() -> dict:
    """The rosbags type definitions of :data:`PEOPLE_MESSAGE_DEFINITIONS` and
    :data:`VISION_MESSAGE_DEFINITIONS`."""
    from rosbags.typesys import get_types_from_msg

    out: dict = {}
    for defs in (VISION_MESSAGE_DEFINITIONS, PEOPLE_MESSAGE_DEFINITIONS):
        for name, text in defs.items():
            out.update(get_types_from_msg(text, name))
    return out


# -------------------------------------------------------------- camera detections
#: Message types of camera detections (``--camera-topic``) and camera models.
DETECTION_TYPES = ("vision_msgs/msg/Detection2DArray",)
CAMERA_INFO_TYPES = ("sensor_msgs/msg/CameraInfo",)


@dataclass(frozen=True)
class CameraDetections:
    """Person boxes of a camera as horizontal image extents.

    Attributes
    ----------
    t_s : (m,) float array
        Stamp of each box's image (s), non-decreasing.
    u_px : (m, 3) float array
        Left edge, centre and right edge of each box (pixels, image x to the right).
    fx_px, cx_px : float
        Focal length and principal point (pixels) from the camera info.
    frame_id : str
    """

    t_s: np.ndarray
    u_px: np.ndarray
    fx_px: float
    cx_px: float
    frame_id: str

    def bearings_rad(self) -> np.ndarray:
        """Bearings of the left edge, centre and right edge in the camera frame (rad, CCW from
        the optical axis, left largest), pinhole model."""
        return np.arctan2(self.cx_px - self.u_px, self.fx_px)


def read_camera(paths: Sequence[str | Path], topic: str, info_topic: str,
                classes: Sequence[str] | None = ("person", "pedestrian", "0", "1")
                ) -> CameraDetections:
    """The boxes of ``vision_msgs/Detection2DArray`` messages and the pinhole model of the
    first ``sensor_msgs/CameraInfo``.

    Parameters
    ----------
    classes : sequence of str, optional
        Keep the detections whose best hypothesis is one of these class ids (and those with
        no hypothesis); None keeps all.

    Raises
    ------
    BagError
        See :func:`topic_connections`; no camera info, or one with a zero focal length.
    """
    ps = [Path(p) for p in paths]
    name = _names(ps)
    t, u, frame = [], [], ""
    fx = cx = None
    with open_bags(ps) as reader:
        iconns = topic_connections(reader, info_topic, CAMERA_INFO_TYPES, ps, "camera info")
        for _, m in _messages(reader, iconns, ps, info_topic):
            k = np.asarray(m.k if hasattr(m, "k") else m.K, float)
            fx, cx = float(k[0]), float(k[2])
            break
        if fx is None or not np.isfinite(fx) or fx <= 0:
            raise BagError(f"{name}: topic {info_topic!r}: no camera info with a focal length "
                           f"> 0 (got {fx})")
        conns = topic_connections(reader, topic, DETECTION_TYPES, ps, "camera detections")
        for t_ns, m in _messages(reader, conns, ps, topic):
            s = _stamp(m, t_ns)
            frame = frame or m.header.frame_id
            for d in m.detections:
                if classes is not None and d.results:
                    best = max(d.results, key=lambda r: _hypothesis(r)[1])
                    if _hypothesis(best)[0] not in classes:
                        continue
                c = d.bbox.center
                x = float(getattr(c, "position", c).x)
                half = 0.5 * float(d.bbox.size_x)
                t.append(s)
                u.append((x - half, x, x + half))
    order = np.argsort(np.asarray(t, float), kind="stable")
    return CameraDetections(np.asarray(t, float)[order],
                            np.asarray(u, float).reshape(-1, 3)[order], fx, cx, frame)


def _hypothesis(r) -> tuple[str, float]:
    """(class id, score) of an ObjectHypothesisWithPose of any vision_msgs version."""
    h = getattr(r, "hypothesis", r)
    cid = getattr(h, "class_id", getattr(h, "id", ""))
    return str(cid), float(getattr(h, "score", 0.0))


def read_people(paths: Sequence[str | Path], topic: str) -> dict[str, np.ndarray]:
    """Tracks of a people-tracker topic as columns ``time_s, track_id, x_m, y_m, vx_mps,
    vy_mps`` (the message's frame; stamps as in the module docstring).

    Raises
    ------
    BagError
        See :func:`topic_connections` (the types of :data:`PEOPLE_IMPORTERS`).
    """
    ps = [Path(p) for p in paths]
    t, ids, xy, vxy = [], [], [], []
    frame = ""
    with open_bags(ps) as reader:
        conns = topic_connections(reader, topic, tuple(PEOPLE_IMPORTERS.names()), ps,
                                  "people-tracker output")
        for t_ns, m in _messages(reader, conns, ps, topic):
            i, p, v = PEOPLE_IMPORTERS.get(m.__msgtype__)(m)
            s = _stamp(m, t_ns)
            t.extend([s] * len(i))
            ids.extend(i)
            xy.append(p)
            vxy.append(v)
            frame = frame or m.header.frame_id
    xy_a = np.vstack(xy) if xy else np.zeros((0, 2))
    v_a = np.vstack(vxy) if vxy else np.zeros((0, 2))
    order = np.argsort(np.asarray(t, float), kind="stable")
    return {"time_s": np.asarray(t, float)[order],
            "track_id": np.asarray(ids, dtype=object)[order],
            "x_m": xy_a[order, 0], "y_m": xy_a[order, 1],
            "vx_mps": v_a[order, 0], "vy_mps": v_a[order, 1], "frame_id": frame}
