"""campus-mod perceive: real leg_tracker bags, a ROS 2 bag written from a SUMO run, errors."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

LEG = Path(__file__).resolve().parents[1] / "data/rosbags/leg_tracker"
DEMO = LEG / "demos/demo_stationary_simple_environment.bag"


def _ros2_types():
    from rosbags.typesys import Stores, get_typestore

    from fusion.bag_reader import people_types

    ts = get_typestore(Stores.ROS2_HUMBLE)
    ts.register(people_types())
    return ts


def _stamp(ts, t_s: float):
    Time = ts.types["builtin_interfaces/msg/Time"]
    sec = int(np.floor(t_s))
    return Time(sec=sec, nanosec=round((t_s - sec) * 1e9))


def _header(ts, t_s, frame):
    return ts.types["std_msgs/msg/Header"](stamp=_stamp(ts, t_s), frame_id=frame)


def _scan(ts, t_s, ranges, angle_min, inc, range_max):
    return ts.types["sensor_msgs/msg/LaserScan"](
        header=_header(ts, t_s, "laser"), angle_min=angle_min,
        angle_max=angle_min + inc * (len(ranges) - 1), angle_increment=inc,
        time_increment=0.0, scan_time=0.1, range_min=0.05, range_max=range_max,
        ranges=np.asarray(ranges, np.float32), intensities=np.zeros(0, np.float32))


def _odom(ts, t_s, pose):
    T = ts.types
    x, y, yaw = pose
    q = T["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=float(np.sin(yaw / 2)),
                                          w=float(np.cos(yaw / 2)))
    p = T["geometry_msgs/msg/Pose"](position=T["geometry_msgs/msg/Point"](x=x, y=y, z=0.0),
                                    orientation=q)
    zero = T["geometry_msgs/msg/Vector3"](x=0.0, y=0.0, z=0.0)
    return T["nav_msgs/msg/Odometry"](
        header=_header(ts, t_s, "odom"), child_frame_id="laser",
        pose=T["geometry_msgs/msg/PoseWithCovariance"](pose=p, covariance=np.zeros(36)),
        twist=T["geometry_msgs/msg/TwistWithCovariance"](
            twist=T["geometry_msgs/msg/Twist"](linear=zero, angular=zero),
            covariance=np.zeros(36)))


def write_ros2_bag(path: Path, messages: list[tuple]) -> Path:
    """A ROS 2 bag of ``(topic, msgtype, t_s, message[, delay_s])``: bag time = t_s (plus the
    delay of a message that arrives late)."""
    from rosbags.rosbag2 import Writer

    ts = _ros2_types()
    with Writer(path, version=9) as w:
        conns = {}
        for topic, typ, t_s, msg, *delay in messages:
            if topic not in conns:
                conns[topic] = w.add_connection(topic, typ, typestore=ts)
            w.write(conns[topic], round((t_s + sum(delay)) * 1e9),
                    ts.serialize_cdr(msg, typ))
    return path


# ------------------------------------------------------------------ real bags
def test_demo_bag_gives_a_few_tracks_in_the_sensor_frame(cli, tmp_path):
    out = tmp_path / "demo"
    rc, err = cli(["perceive", str(DEMO), "--scan-topic", "/scan", "-o", str(out)])
    assert rc == 0, err
    tracks = pd.read_csv(out / "tracks.csv")
    poses = pd.read_csv(out / "poses.csv")
    assert list(tracks.columns) == ["time_s", "track_id", "x_m", "y_m", "vx_mps", "vy_mps"]
    assert list(poses.columns) == ["time_s", "vehicle_id", "x_m", "y_m", "yaw_rad"]
    assert len(poses) == 1265 and (poses[["x_m", "y_m", "yaw_rad"]] == 0).all().all()
    # the scanner reaches 5.6 m: every track lies inside its range
    assert (np.hypot(tracks.x_m, tracks.y_m) < 5.7).all()
    assert 1 <= tracks.track_id.nunique() <= 30


def test_held_out_bag_matches_most_labelled_persons():
    from fusion.bag_reader import read_scans
    from fusion.labelled_scans import read_labels, score_tracks
    from fusion.recorded_lidar import perceive_scans

    d = LEG / "training_scans_res=0.33"
    scans = read_scans([d / "positive_not_extracted/positive_6.bag"], "/rear_scan")
    labels = read_labels(d / "positive_6_extracted.bag")
    score = score_tracks(perceive_scans(scans).tracks, labels)
    assert score.n_persons == 187
    # the held-out score of docs/perceive_leg_tracker.md, with a margin
    assert score.matched_share >= 0.6
    assert score.median_error_m <= 0.15


def test_labels_pair_with_scans_by_order():
    from fusion.labelled_scans import group_legs, read_labels

    lab = read_labels(LEG / "training_scans_res=0.33/positive_2_extracted.bag")
    assert len(lab.scan_t_s) == 83 and len(lab.legs) == 83
    assert set(lab.n_legs) <= {1, 2, 3}
    assert [len(g) for g in group_legs(np.array([[0, 0], [0.3, 0], [2, 0]]))] == [2, 1]


# ------------------------------------------------------------------ a bag we write
def _sumo_scans(mini_net_path, tmp_path, seconds=40.0):
    """A short SUMO run: walkers and a moving shuttle; its LIDAR emulated at 10 Hz (legs
    model, range noise) from the shuttle's true pose."""
    from fusion.config import LidarConfig
    from fusion.lidar import Lidar, person_circles  # noqa: F401
    from fusion.world import StaticWorld
    from sumo_net.session import SumoSession

    routes = tmp_path / "r.rou.xml"
    routes.write_text("""<routes>
<vType id="ped" vClass="pedestrian" desiredMaxSpeed="1.4"/>
<vType id="shuttle" vClass="passenger" length="3.0" maxSpeed="5"/>
<personFlow id="f" type="ped" begin="0" end="60" period="exp(0.25)">
  <walk edges="1to2 2to3"/>
</personFlow>
</routes>
""")
    cfg = LidarConfig(rate_hz=10.0, fov_deg=270.0, resolution_deg=0.5, max_range_m=20.0,
                      range_sigma_m=0.01, dropout_prob=0.0, mount_x_m=0.0, body="legs")
    lidar = Lidar(cfg, np.random.default_rng(5))
    world = StaticWorld.build(())
    rows = []
    with SumoSession(mini_net_path, routes=[routes], step_s=0.1, seed=4) as s:
        s.add_vehicle("gem", ["1to2", "2to3", "3to4", "4to1"], type_id="shuttle",
                      speed_mps=1.0)
        while s.time_s < seconds:
            s.step()
            snap = s.snapshot()
            if len(snap.vehicle_pose) == 0:
                continue
            pose = np.asarray(snap.vehicle_pose[0], float)
            xy = np.asarray(snap.person_xy, float).reshape(-1, 2)
            near = np.hypot(*(xy - pose[:2]).T) <= 15.0 if len(xy) else np.zeros(0, bool)
            xy = xy[near]
            ids = np.asarray(snap.person_ids)[near]
            vxy = np.zeros_like(xy)
            if rows and len(xy):
                prev = dict(zip(rows[-1][2], rows[-1][3], strict=True))
                for k, p in enumerate(ids):
                    if p in prev:
                        vxy[k] = (xy[k] - prev[p]) / 0.1
            r, lab = lidar.measure(pose[None, :2], pose[None, 2], world,
                                   np.zeros(len(xy), np.int64), xy, vxy, np.array([s.time_s]),
                                   person_phase_rad=np.arange(len(xy)) * 2.4)
            rows.append((float(s.time_s), pose, list(ids), xy, r[0], lab[0]))
    return lidar, rows


@pytest.mark.sumo
@pytest.mark.slow
def test_ros2_bag_from_a_sumo_run_reproduces_its_walkers(mini_net_path, tmp_path, cli):
    lidar, rows = _sumo_scans(mini_net_path, tmp_path)
    ts = _ros2_types()
    a0 = float(lidar.beam_angles_rad[0])
    inc = float(np.radians(lidar.config.resolution_deg))
    msgs = []
    for t, pose, _ids, _xy, r, _lab in rows:
        # a real scanner's "no echo": range_max (not inf)
        rr = np.where(np.isfinite(r), r, lidar.config.max_range_m)
        msgs.append(("/scan", "sensor_msgs/msg/LaserScan", t,
                     _scan(ts, t, rr, a0, inc, lidar.config.max_range_m)))
        msgs.append(("/odom", "nav_msgs/msg/Odometry", t, _odom(ts, t, pose)))
    # two scans arrive late: the bag holds them after later ones (receive time + 0.35 s)
    for k in (10, 40):
        msgs[k] = (*msgs[k], 0.35)
    bag = write_ros2_bag(tmp_path / "run_bag", msgs)
    out = tmp_path / "out"
    rc, err = cli(["perceive", str(bag), "--scan-topic", "/scan", "--pose-topic", "/odom",
                   "--net", str(mini_net_path), "-o", str(out), "--hit-threshold", "5"])
    assert rc == 0, err
    tracks = pd.read_csv(out / "tracks.csv")
    poses = pd.read_csv(out / "poses.csv")
    true_pose = np.array([r[1] for r in rows])
    np.testing.assert_allclose(poses[["x_m", "y_m"]].to_numpy(), true_pose[:, :2], atol=1e-6)
    # every walker seen with >= 6 returns, at that scan, by a track within 0.5 m
    seen = matched = 0
    errs = []
    by_t = {round(t, 6): g for t, g in tracks.groupby(tracks.time_s.round(6))}
    for t, _pose, ids, xy, _r, lab in rows:
        hits = np.bincount(lab[lab >= 0], minlength=len(ids))
        g = by_t.get(round(t, 6))
        for k in np.nonzero(hits >= 6)[0]:
            seen += 1
            if g is None:
                continue
            d = np.hypot(g.x_m - xy[k, 0], g.y_m - xy[k, 1]).min()
            if d <= 0.5:
                matched += 1
                errs.append(d)
    assert seen > 100
    # stated tolerance: >= 80% of the well-seen walker-scans, median error <= 0.15 m
    assert matched / seen >= 0.8, (matched, seen)
    assert np.median(errs) <= 0.15
    import json

    summary = json.loads((out / "summary.json").read_text())
    assert summary["n_late_scans"] >= 1 and summary["pose_source"] == "topic /odom"
    assert summary["frame"] == "map"
    # what perceive writes is what estimate reads
    rc, err = cli(["estimate", "--net", str(mini_net_path), "--tracks", str(out / "tracks.csv"),
                   "--poses", str(out / "poses.csv"), "--no-figures", "--quiet",
                   "--out", str(tmp_path / "est")])
    assert rc == 0, err
    est = pd.read_csv(tmp_path / "est/estimates.csv")
    assert (est.method == "moving_observer").any()


def test_people_messages_import_as_tracks(tmp_path, cli):
    ts = _ros2_types()
    T = ts.types
    msgs = []
    for k in range(5):
        t = 100.0 + 0.5 * k
        person = T["people_msgs/msg/Person"](
            name="p7", position=T["geometry_msgs/msg/Point"](x=1.0 + k, y=2.0, z=0.0),
            velocity=T["geometry_msgs/msg/Point"](x=2.0, y=0.0, z=0.0), reliability=1.0,
            tagnames=[], tags=[])
        msgs.append(("/people", "people_msgs/msg/People", t,
                     T["people_msgs/msg/People"](header=_header(ts, t, "map"),
                                                 people=[person])))
    bag = write_ros2_bag(tmp_path / "people_bag", msgs)
    out = tmp_path / "o"
    rc, err = cli(["perceive", str(bag), "--people-topic", "/people", "-o", str(out)])
    assert rc == 0, err
    tr = pd.read_csv(out / "tracks.csv")
    assert list(tr.x_m) == [1.0, 2.0, 3.0, 4.0, 5.0] and set(tr.track_id) == {"p7"}
    assert list(tr.vx_mps) == [2.0] * 5


# ------------------------------------------------------------------ bad input
def test_bad_bags_topics_and_types_give_one_line(tmp_path, fails):
    out = tmp_path / "never"
    fails(["perceive", str(DEMO), "--scan-topic", "/nope", "-o", str(out)],
          "no topic '/nope'", "/scan (sensor_msgs/msg/LaserScan)")
    fails(["perceive", str(DEMO), "--scan-topic", "/scan", "--pose-topic", "/scan", "-o",
           str(out)], "topic '/scan' is sensor_msgs/msg/LaserScan", "expected sensor poses")
    junk = tmp_path / "junk.bag"
    junk.write_bytes(b"#ROSBAG V2.0\n" + b"\x00" * 64)
    fails(["perceive", str(junk), "--scan-topic", "/scan", "-o", str(out)], str(junk),
          "not a readable ROS bag")
    fails(["perceive", str(tmp_path / "missing.bag"), "--scan-topic", "/scan", "-o", str(out)],
          "no such file")
    # a truncated copy of a real bag
    cut = tmp_path / "cut.bag"
    cut.write_bytes(DEMO.read_bytes()[:200_000])
    fails(["perceive", str(cut), "--scan-topic", "/scan", "-o", str(out)], str(cut))
    # a ROS 2 bag whose storage file is damaged
    ts = _ros2_types()
    bag = write_ros2_bag(tmp_path / "b2", [("/scan", "sensor_msgs/msg/LaserScan", 1.0,
                                            _scan(ts, 1.0, [1.0, 2.0], 0.0, 0.01, 5.0))])
    for f in bag.glob("*.db3"):
        f.write_bytes(b"not sqlite" * 10)
    fails(["perceive", str(bag), "--scan-topic", "/scan", "-o", str(out)], str(bag))
    fails(["perceive", str(DEMO), "-o", str(out)], "--scan-topic")
    assert not out.exists()
    assert not list(tmp_path.glob(".never*"))


# ------------------------------------------------------------------ a camera
def _camera_bag(tmp_path, with_camera=True):
    """A stationary scanner (180 deg, 0.5 deg) sees a walker cross at x = 3 m (two legs) and a
    bin (a leg-sized post at (2, 1.5) m, kept out of the learned background by standing
    there in only the first 40 % of the scans); a camera at the scanner boxes the walker
    only."""
    ts = _ros2_types()
    T = ts.types
    ang = np.radians(np.arange(-90, 90.01, 0.5))
    d = np.c_[np.cos(ang), np.sin(ang)]
    fx, cx, width = 500.0, 320.0, 640
    msgs = []
    n = 150
    for k in range(n):
        t = 50.0 + 0.1 * k
        y = -2.0 + 4.0 * k / n
        r = np.full(len(ang), np.inf)
        objects = [[3.0, y - 0.12], [3.0, y + 0.12]] + ([[2.0, 1.5]] if k < 0.4 * n else [])
        for c in objects:
            c = np.asarray(c)
            b = d @ c
            disc = b ** 2 - (c @ c - 0.06 ** 2)
            hit = disc >= 0
            r = np.where(hit, np.minimum(r, b - np.sqrt(np.maximum(disc, 0))), r)
        rr = np.where(np.isfinite(r), r, 8.0)
        msgs.append(("/scan", "sensor_msgs/msg/LaserScan", t,
                     _scan(ts, t, rr, float(ang[0]), float(ang[1] - ang[0]), 8.0)))
        if not with_camera:
            continue
        theta = np.arctan2(y, 3.0)
        u = cx - fx * np.tan(theta)
        half = fx * 0.25 / 3.0
        bbox = T["vision_msgs/msg/BoundingBox2D"](
            center=T["vision_msgs/msg/Pose2D"](
                position=T["vision_msgs/msg/Point2D"](x=float(u), y=180.0), theta=0.0),
            size_x=float(2 * half), size_y=200.0)
        hyp = T["vision_msgs/msg/ObjectHypothesisWithPose"](
            hypothesis=T["vision_msgs/msg/ObjectHypothesis"](class_id="person", score=0.9),
            pose=_odom(ts, t, (0.0, 0.0, 0.0)).pose)
        det = T["vision_msgs/msg/Detection2D"](header=_header(ts, t, "cam"), results=[hyp],
                                               bbox=bbox, id="")
        msgs.append(("/det", "vision_msgs/msg/Detection2DArray", t + 0.03,
                     T["vision_msgs/msg/Detection2DArray"](header=_header(ts, t + 0.03, "cam"),
                                                           detections=[det])))
        if k == 0:
            roi = T["sensor_msgs/msg/RegionOfInterest"](x_offset=0, y_offset=0, height=0,
                                                        width=0, do_rectify=False)
            info = T["sensor_msgs/msg/CameraInfo"](
                header=_header(ts, t, "cam"), height=360, width=width,
                distortion_model="plumb_bob", d=np.zeros(5),
                k=np.array([fx, 0, cx, 0, fx, 180.0, 0, 0, 1]), r=np.eye(3).ravel(),
                p=np.zeros(12), binning_x=0, binning_y=0, roi=roi)
            msgs.append(("/info", "sensor_msgs/msg/CameraInfo", t, info))
    return write_ros2_bag(tmp_path / ("cam_bag" if with_camera else "nocam_bag"), msgs)


def test_camera_boxes_confirm_the_walker_and_not_the_post(tmp_path, cli):
    bag = _camera_bag(tmp_path)
    out = tmp_path / "cam"
    rc, err = cli(["perceive", str(bag), "--scan-topic", "/scan", "--camera-topic", "/det",
                   "--camera-info-topic", "/info", "--camera-only", "--hit-threshold", "10",
                   "-o", str(out)])
    assert rc == 0, err
    tr = pd.read_csv(out / "tracks.csv")
    assert tr.track_id.nunique() == 1
    assert np.median(np.abs(tr.x_m - 3.0)) < 0.15
    # without the camera the scan detector alone confirms the post too (it is leg-sized)
    rc, err = cli(["perceive", str(bag), "--scan-topic", "/scan", "--hit-threshold", "10",
                   "-o", str(tmp_path / "scan")])
    assert rc == 0, err
    assert pd.read_csv(tmp_path / "scan/tracks.csv").track_id.nunique() == 2


def test_camera_arguments_are_checked(tmp_path, fails):
    bag = _camera_bag(tmp_path)
    out = tmp_path / "never"
    fails(["perceive", str(bag), "--scan-topic", "/scan", "--camera-topic", "/scan",
           "--camera-info-topic", "/info", "-o", str(out)],
          "topic '/scan' is sensor_msgs/msg/LaserScan", "camera detections")
    fails(["perceive", str(bag), "--scan-topic", "/scan", "--camera-topic", "/det",
           "-o", str(out)], "--camera-info-topic")
    fails(["perceive", str(bag), "--scan-topic", "/scan", "--camera-topic", "/det",
           "--camera-info-topic", "/info", "--camera-mount", "1,2", "-o", str(out)],
          "X,Y,YAW_DEG")
    assert not out.exists()


def test_tf_pose_puts_tracks_in_the_parent_frame(tmp_path, cli):
    """The walker scene with the scanner at (10, 5) m, turned 90 deg, in /tf: tracks in
    ``odom``; the same scans in a ROS 1-style stationary run stay in the scanner frame."""
    from rosbags.highlevel import AnyReader

    src = _camera_bag(tmp_path, with_camera=False)
    ts = _ros2_types()
    T = ts.types
    msgs = []
    with AnyReader([src], default_typestore=ts) as r:
        for c, t_ns, raw in r.messages():
            m = r.deserialize(raw, c.msgtype)
            t = t_ns * 1e-9
            msgs.append((c.topic, c.msgtype, t, m))
            q = T["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=float(np.sin(np.pi / 4)),
                                                  w=float(np.cos(np.pi / 4)))
            tr = T["geometry_msgs/msg/TransformStamped"](
                header=_header(ts, t, "odom"), child_frame_id="laser",
                transform=T["geometry_msgs/msg/Transform"](
                    translation=T["geometry_msgs/msg/Vector3"](x=10.0, y=5.0, z=0.0),
                    rotation=q))
            msgs.append(("/tf", "tf2_msgs/msg/TFMessage", t,
                         T["tf2_msgs/msg/TFMessage"](transforms=[tr])))
    bag = write_ros2_bag(tmp_path / "tf_bag", msgs)
    out = tmp_path / "tf"
    rc, err = cli(["perceive", str(bag), "--scan-topic", "/scan", "--tf", "laser",
                   "--hit-threshold", "10", "-o", str(out)])
    assert rc == 0, err
    tr = pd.read_csv(out / "tracks.csv")
    poses = pd.read_csv(out / "poses.csv")
    assert np.allclose(poses[["x_m", "y_m", "yaw_rad"]].to_numpy(), [10.0, 5.0, np.pi / 2])
    walker = tr[np.abs(tr.y_m - 8.0) < 0.3]
    assert len(walker) > 50 and walker.x_m.between(7.5, 12.5).all()
    import json

    s = json.loads((out / "summary.json").read_text())
    assert s["frame"] == "odom" and s["pose_source"] == "tf laser"
    fails_out = tmp_path / "never"
    rc, err = cli(["perceive", str(bag), "--scan-topic", "/scan", "--tf", "base_link",
                   "-o", str(fails_out)])
    assert rc == 2 and "no transform to frame 'base_link'" in err and "laser" in err
    assert not fails_out.exists()


def test_reader_drops_invalid_returns_and_orders_scans(tmp_path):
    """NaN, inf, zero, below range_min and at range_max are no return; a clockwise scan is
    turned CCW; a late scan is put back at its stamp; a repeated stamp is kept once."""
    from fusion.bag_reader import read_scans

    ts = _ros2_types()
    r = [1.0, np.nan, np.inf, 0.0, 0.01, 5.0, 2.0]
    msgs = [("/scan", "sensor_msgs/msg/LaserScan", 1.0, _scan(ts, 1.0, r, 0.0, 0.1, 5.0)),
            ("/scan", "sensor_msgs/msg/LaserScan", 3.0, _scan(ts, 3.0, r, 0.0, 0.1, 5.0)),
            ("/scan", "sensor_msgs/msg/LaserScan", 2.0,
             _scan(ts, 2.0, r[::-1], 0.6, -0.1, 5.0), 1.5),  # arrives after the 3 s scan
            ("/scan", "sensor_msgs/msg/LaserScan", 3.0, _scan(ts, 3.0, r, 0.0, 0.1, 5.0), 0.1)]
    s = read_scans([write_ros2_bag(tmp_path / "b", msgs)], "/scan")
    assert list(s.t_s) == [1.0, 2.0, 3.0] and s.n_late == 1 and s.n_duplicate == 1
    want = [1.0, np.inf, np.inf, np.inf, np.inf, np.inf, 2.0]
    assert np.array_equal(s.range_m[0], want) and np.array_equal(s.range_m[1], want)
    # the message fields are float32
    assert np.allclose(s.angle_min_rad, 0.0, atol=1e-6)
    assert np.allclose(s.angle_step_rad, 0.1, atol=1e-6)
