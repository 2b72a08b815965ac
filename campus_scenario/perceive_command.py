"""``campus-mod perceive``: the perception pipeline on recorded ROS bags -> tracks and poses.

Reads the laser scans of ``--scan-topic`` (ROS 1 ``.bag`` files or a ROS 2 bag folder), the
sensor's pose from ``--pose-topic`` or the transforms to ``--tf FRAME`` (none: a stationary
sensor), optionally a camera's person boxes (``--camera-topic`` ``vision_msgs/Detection2DArray``
with ``--camera-info-topic`` ``sensor_msgs/CameraInfo``, the camera at ``--camera-mount`` in
the scanner's frame), runs :func:`fusion.recorded_lidar.perceive_scans` (learned background, Dynamic
Means, DF on the scan detector's boxes, hit tracker) and writes, in the formats ``estimate``
reads:

- ``tracks.csv``: ``time_s, track_id, x_m, y_m, vx_mps, vy_mps`` at the scans' stamps;
- ``poses.csv``: ``time_s, vehicle_id, x_m, y_m, yaw_rad``, the sensor's pose per scan;
- ``summary.json``: inputs, frame, scan rate, counts and the config.

Frames: the poses' frame when poses are given (the map frame when ``--net`` names the map
they are in; its buildings then also filter), the sensor's own frame otherwise. With
``--people-topic`` the tracks are instead imported from a people tracker's messages
(:data:`fusion.bag_reader.PEOPLE_IMPORTERS`), in the messages' frame.

Bad input (a missing or damaged bag, a missing topic, a topic of another type) gives one line
naming the file and topic and exit status 2; the output folder is written whole or not at all
(:func:`campus_scenario.outdir.output_folder`).
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

#: The vehicle id of the poses (one sensor per run of the command).
VEHICLE_ID = "sensor"


def add_perceive_arguments(p: argparse.ArgumentParser) -> None:
    """The arguments of ``perceive`` (the CLI's subparser)."""
    p.add_argument("bags", nargs="+", metavar="BAG",
                   help="ROS 1 .bag file(s) or one ROS 2 bag folder")
    p.add_argument("--scan-topic", metavar="T",
                   help="sensor_msgs/LaserScan topic (default: none; needed unless "
                        "--people-topic)")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--pose-topic", metavar="T",
                   help="the sensor's pose: nav_msgs/Odometry, geometry_msgs/PoseStamped, "
                        "PoseWithCovarianceStamped or TransformStamped (default: stationary)")
    g.add_argument("--tf", metavar="FRAME",
                   help="the sensor's pose from the transforms whose child is FRAME "
                        "(default: none)")
    p.add_argument("--tf-topic", default="/tf", metavar="T", help="transform topic (/tf)")
    p.add_argument("--camera-topic", metavar="T",
                   help="camera person detections (vision_msgs/Detection2DArray), fused with "
                        "the scan clusters by DF (default: none)")
    p.add_argument("--camera-info-topic", metavar="T",
                   help="sensor_msgs/CameraInfo of that camera (the pinhole model; default: none)")
    p.add_argument("--camera-mount", metavar="X,Y,YAW_DEG", default="0,0,0",
                   help="the camera in the scanner's frame (m, m, deg; default 0,0,0)")
    p.add_argument("--camera-only", action="store_true",
                   help="only camera boxes confirm tracks (the paper's fusion), not the scan "
                        "detector's")
    p.add_argument("--people-topic", metavar="T",
                   help="import a people tracker's output as the tracks instead "
                        "(people_msgs/People, leg_tracker/PersonArray, "
                        "spencer_tracking_msgs/TrackedPersons; default: none)")
    p.add_argument("--net", metavar="MAP",
                   help="the SUMO network the poses are in: output in its map frame, its "
                        "buildings filter the scans (default: none, the poses' own frame)")
    p.add_argument("--window-s", type=float, metavar="S",
                   help="learn the background from the scans this close in time (a slowly "
                        "moving sensor without poses; default: the whole log)")
    p.add_argument("--hit-threshold", type=float, metavar="H",
                   help="detection hits that confirm a track, counted at 7.5 Hz and scaled "
                        "to the scans' rate (default 40)")
    p.add_argument("-o", "--out", required=True, metavar="DIR", help="output folder")
    p.add_argument("--quiet", action="store_true", help="no progress output")


def perceive_command(args: argparse.Namespace) -> int:
    """Handler of ``campus-mod perceive``; returns the exit status (2 on bad input)."""
    from fusion.errors import FusionConfigError
    from sumo_net.errors import InputError

    try:
        return _run(args)
    except (FusionConfigError, InputError) as exc:
        print(f"campus-mod: error: {exc}", file=sys.stderr)
        return 2


def _run(args: argparse.Namespace) -> int:
    import json
    from dataclasses import asdict, replace

    import numpy as np
    import pandas as pd

    from campus_scenario.outdir import check_target, output_folder
    from fusion.bag_reader import (
        BagError,
        read_camera,
        read_people,
        read_poses,
        read_scans,
        read_tf,
    )
    from fusion.recorded_lidar import RecordedPerceptionConfig, perceive_scans, scan_rate_hz
    from fusion.tracker import TRACK_COLUMNS

    check_target(Path(args.out))
    bags = [Path(b) for b in args.bags]
    if args.people_topic is None and args.scan_topic is None:
        raise BagError("perceive: give --scan-topic (laser scans to track) or --people-topic "
                       "(a people tracker's output to import)")
    if args.net and not (args.pose_topic or args.tf):
        raise BagError("perceive: --net needs the sensor's pose in that map (--pose-topic or "
                       "--tf)")
    if (args.camera_topic is None) != (args.camera_info_topic is None):
        raise BagError("perceive: --camera-topic and --camera-info-topic go together")
    if args.camera_only and args.camera_topic is None:
        raise BagError("perceive: --camera-only needs --camera-topic and --camera-info-topic")
    mount = _mount(args.camera_mount)
    cfg = RecordedPerceptionConfig()
    if args.camera_only:
        cfg = replace(cfg, scan_boxes=False)
    if args.window_s is not None:
        cfg = replace(cfg, background=replace(cfg.background, window_s=args.window_s))
    if args.hit_threshold is not None:
        cfg = replace(cfg, hit_threshold=args.hit_threshold)
    summary: dict = {"command": "perceive", "bags": [str(b) for b in bags]}
    static_map = None
    if args.net:
        from fusion.config import StaticMapConfig
        from fusion.static_map import rasterize
        from sumo_net.net_reader import load_network

        net = load_network(args.net)
        static_map = rasterize(net.buildings, StaticMapConfig()) if net.buildings else None
        summary["net"] = str(args.net)
    if args.people_topic is not None:
        cols = read_people(bags, args.people_topic)
        frame = cols.pop("frame_id")
        tracks = pd.DataFrame(cols)
        t = np.unique(tracks["time_s"].to_numpy(float))
        poses = pd.DataFrame({"time_s": t, "vehicle_id": VEHICLE_ID, "x_m": 0.0, "y_m": 0.0,
                              "yaw_rad": 0.0})
        summary.update(source="people-tracker", people_topic=args.people_topic,
                       frame=frame, n_messages=len(t),
                       n_tracks=int(tracks["track_id"].nunique()))
    else:
        scans = read_scans(bags, args.scan_topic)
        pose_log = None
        if args.pose_topic:
            pose_log = read_poses(bags, args.pose_topic)
        elif args.tf:
            pose_log = read_tf(bags, args.tf, args.tf_topic)
        sensor_pose = None if pose_log is None else pose_log.at(scans.t_s)
        camera = (read_camera(bags, args.camera_topic, args.camera_info_topic)
                  if args.camera_topic else None)
        res = perceive_scans(scans, cfg, sensor_pose, static_map, camera=camera,
                             camera_mount=mount)
        if camera is not None:
            summary.update(camera_topic=args.camera_topic, n_camera_boxes=len(camera.t_s),
                           camera_mount=list(args.camera_mount.split(",")))
        tracks = res.tracks[list(TRACK_COLUMNS)]
        p = res.sensor_pose
        poses = pd.DataFrame({"time_s": scans.t_s, "vehicle_id": VEHICLE_ID, "x_m": p[:, 0],
                              "y_m": p[:, 1], "yaw_rad": p[:, 2]})
        frame = ("map" if args.net else pose_log.frame_id or "pose") if pose_log else (
            scans.frame_id or "sensor")
        summary.update(
            source="scans", scan_topic=args.scan_topic, frame=frame,
            pose_source=(args.pose_topic and f"topic {args.pose_topic}")
            or (args.tf and f"tf {args.tf}") or "stationary sensor",
            n_scans=len(scans), scan_rate_hz=scan_rate_hz(scans),
            duration_s=float(scans.t_s[-1] - scans.t_s[0]), n_late_scans=scans.n_late,
            n_duplicate_scans=scans.n_duplicate, n_detections=res.n_detections,
            n_clusters=int(res.history["track_id"].nunique()),
            n_tracks=int(tracks["track_id"].nunique()), config=_jsonable(asdict(cfg)))
    with output_folder(Path(args.out)) as tmp:
        tracks.to_csv(tmp / "tracks.csv", index=False)
        poses.to_csv(tmp / "poses.csv", index=False)
        (tmp / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
    if not args.quiet:
        print(f"campus-mod: perceive: {summary['n_tracks']} tracks ({summary['frame']} frame) "
              f"-> {args.out}", file=sys.stderr)
    return 0


def _mount(text: str) -> tuple[float, float, float]:
    """``X,Y,YAW_DEG`` -> (x m, y m, yaw rad)."""
    from fusion.bag_reader import BagError

    try:
        x, y, yaw = (float(v) for v in text.split(","))
    except ValueError:
        raise BagError(f"--camera-mount {text!r}: expected X,Y,YAW_DEG (three numbers)") from None
    if not all(math.isfinite(v) for v in (x, y, yaw)):
        raise BagError(f"--camera-mount {text!r}: expected finite numbers")
    return x, y, math.radians(yaw)


def _jsonable(obj):
    """``inf`` as the string "inf" (JSON has no infinity)."""
    if isinstance(obj, dict):
        return {k: _jsonable(v) for k, v in obj.items()}
    if isinstance(obj, float) and not math.isfinite(obj):
        return str(obj)
    return obj
