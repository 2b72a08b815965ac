"""The live view: the page of :mod:`campus_scenario.view` served on localhost during a run.

A :class:`LiveServer` runs a small HTTP server on its own threads:

- ``GET /`` the page (:func:`campus_scenario.view.live_page`), which opens ``/events``;
- ``GET /events`` a server-sent-events stream: the latest snapshot at once, then every new one
  (one JSON object per ``data:`` line); a final ``event: end`` when the server closes;
- ``GET /snapshot`` the latest snapshot as JSON (204 before the first).

The publisher (the simulation loop) calls :meth:`LiveServer.publish` with a snapshot dict. It
never waits for a browser: it encodes the snapshot once, stores it as the latest and wakes the
stream threads. A slow client skips to the latest snapshot; a client that stops reading blocks
only its own thread (dropped after :data:`CLIENT_TIMEOUT_S`); a closed browser ends its stream
with no effect on the publisher or the run.

Snapshot format (``VIEW_FORMAT`` of the page; arrays in the network's link order, the order of
``PedestrianNetwork.links``; null where there is no estimate)::

    {
      "t_s": 1234.5,                # simulated time of the estimate (s)
      "progress": 0.42,             # fraction of the run done, 0..1
      "wall_s": 12.3,               # optional: wall-clock seconds since the run started
      "methods": {                  # any subset of the three; all keys of a method optional
        "moving_observer":    {"rate_per_min": [...], "lower_per_min": [...],
                               "upper_per_min": [...], "count": [...], "exposure_s": [...]},
        "stationary_counter": {...same keys...},
        "ground_truth":       {"rate_per_min": [...]}
      },
      "shuttles": [{"id": "gem0", "x_m": 488.5, "y_m": 652.2, "yaw_rad": -1.44,
                    "trail": [480.1, 650.0, 484.0, 651.3]}],  # trail: optional, the
                                    # positions driven since the last snapshot (x, y, ...)
      "done": false                 # optional: true on the last snapshot of the run
    }

:func:`build_snapshot` makes one from numpy arrays (NaN -> null, values rounded to
:data:`SNAPSHOT_DECIMALS` decimals) and checks it.
"""

from __future__ import annotations

import errno
import json
import threading
from collections.abc import Mapping, Sequence
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any

import numpy as np

from sumo_net.errors import InputError

__all__ = ["CLIENT_TIMEOUT_S", "KEEPALIVE_S", "SNAPSHOT_METHOD_KEYS", "LiveServer",
           "build_snapshot"]

#: Keys a method of a snapshot may carry (each an array over the links).
SNAPSHOT_METHOD_KEYS = ("rate_per_min", "lower_per_min", "upper_per_min", "count", "exposure_s")
#: Decimals of snapshot values (ped/min, s): the page prints 3; short numbers keep a
#: 3,000-link snapshot's JSON small and quick to encode.
SNAPSHOT_DECIMALS = 4
SNAPSHOT_KEYS = ("t_s", "progress", "wall_s", "methods", "shuttles", "done")
#: Seconds between keep-alive comments on an idle stream (well under common 30-60 s proxy
#: and browser idle timeouts, so an open page stays connected through a quiet spell).
KEEPALIVE_S = 15.0
#: A client that accepts no bytes for this long is dropped (s).
CLIENT_TIMEOUT_S = 30.0
_HOST = "127.0.0.1"


def _array(values: Any, n: int | None, what: str) -> list:
    a = np.asarray(values, dtype=float)
    if a.ndim != 1 or (n is not None and len(a) != n):
        raise ValueError(f"snapshot {what}: expected {n} values (one per link), got shape "
                         f"{a.shape}")
    out = np.round(a, SNAPSHOT_DECIMALS).tolist()
    for i in np.flatnonzero(~np.isfinite(a)):
        out[i] = None
    return out


def build_snapshot(t_s: float, progress: float,
                   methods: Mapping[str, Mapping[str, Any]],
                   shuttles: Sequence[tuple] = (),
                   n_links: int | None = None, wall_s: float | None = None,
                   done: bool = False) -> dict[str, Any]:
    """A snapshot dict in the live page's format (see the module docstring).

    Parameters
    ----------
    t_s : float
        Simulated time of the estimate (s).
    progress : float
        Fraction of the run done, in [0, 1].
    methods : mapping
        Method name -> mapping of :data:`SNAPSHOT_METHOD_KEYS` to arrays of shape (L,)
        (ped/min, counts, s), in network link order; NaN where there is no estimate.
    shuttles : sequence of (id, x_m, y_m, yaw_rad[, trail])
        Current shuttle poses (map frame, m, rad); ``trail``, optional: an array of shape
        (m, 2), the positions it drove through since the last snapshot (m), so that the page
        draws its trail along the paths it drove, not straight across buildings.
    n_links : int, optional
        Number of links; when given, every array must have this length.
    wall_s : float, optional
        Wall-clock seconds since the run started.
    done : bool
        True on the run's last snapshot.

    Raises
    ------
    ValueError
        An unknown method key or an array of the wrong length (a programming error of the
        publisher, not bad user input).
    """
    out_methods: dict[str, dict[str, list]] = {}
    for name, arrays in methods.items():
        bad = sorted(set(arrays) - set(SNAPSHOT_METHOD_KEYS))
        if bad:
            raise ValueError(f"snapshot method {name!r}: unknown key(s) {bad} "
                             f"(allowed: {', '.join(SNAPSHOT_METHOD_KEYS)})")
        out_methods[str(name)] = {k: _array(v, n_links, f"{name}.{k}")
                                  for k, v in arrays.items()}
    snap: dict[str, Any] = {
        "t_s": float(t_s), "progress": min(1.0, max(0.0, float(progress))),
        "methods": out_methods,
        "shuttles": [_shuttle(*sh) for sh in shuttles],
        "done": bool(done),
    }
    if wall_s is not None:
        snap["wall_s"] = float(wall_s)
    return snap


def _shuttle(vid: str, x: float, y: float, yaw: float, trail: Any = None) -> dict[str, Any]:
    out: dict[str, Any] = {"id": str(vid), "x_m": float(x), "y_m": float(y),
                           "yaw_rad": float(yaw)}
    if trail is not None:
        xy = np.asarray(trail, dtype=float).reshape(-1, 2)
        out["trail"] = np.round(xy, 2).reshape(-1).tolist()
    return out


def _check_snapshot(snap: Mapping[str, Any], n_links: int | None) -> None:
    bad = sorted(set(snap) - set(SNAPSHOT_KEYS))
    if bad:
        raise ValueError(f"snapshot: unknown key(s) {bad} (allowed: {', '.join(SNAPSHOT_KEYS)})")
    if "t_s" not in snap:
        raise ValueError("snapshot: missing 't_s' (simulated time, s)")
    if n_links is not None:
        for name, arrays in (snap.get("methods") or {}).items():
            for k, v in arrays.items():
                if len(v) != n_links:
                    raise ValueError(f"snapshot {name}.{k}: expected {n_links} values "
                                     f"(one per link), got {len(v)}")


class _Hub:
    """The latest encoded snapshot and a condition that wakes the stream threads."""

    def __init__(self) -> None:
        self.cond = threading.Condition()
        self.version = 0
        self.data: bytes | None = None
        self.closed = False
        self.clients = 0


class _Server(ThreadingHTTPServer):
    daemon_threads = True
    allow_reuse_address = True  # only TIME_WAIT reuse on Linux: a live listener still conflicts

    def __init__(self, address: tuple[str, int], page: bytes, hub: _Hub, keepalive_s: float,
                 client_timeout_s: float):
        self.page = page
        self.hub = hub
        self.keepalive_s = keepalive_s
        self.client_timeout_s = client_timeout_s
        super().__init__(address, _Handler)


class _Handler(BaseHTTPRequestHandler):
    server: _Server
    protocol_version = "HTTP/1.1"

    def setup(self) -> None:
        self.timeout = self.server.client_timeout_s
        super().setup()

    def log_message(self, format: str, *args: Any) -> None:
        """Silent: the run's terminal belongs to the run."""

    def _send(self, status: HTTPStatus, body: bytes, ctype: str) -> None:
        self.send_response(status)
        self.send_header("Content-Type", ctype)
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cache-Control", "no-store")
        self.end_headers()
        self.wfile.write(body)

    def do_GET(self) -> None:
        path = self.path.split("?", 1)[0]
        try:
            if path in ("/", "/index.html"):
                self._send(HTTPStatus.OK, self.server.page, "text/html; charset=utf-8")
            elif path == "/snapshot":
                data = self.server.hub.data
                if data is None:
                    self.send_response(HTTPStatus.NO_CONTENT)
                    self.send_header("Content-Length", "0")
                    self.end_headers()
                else:
                    self._send(HTTPStatus.OK, data, "application/json")
            elif path == "/events":
                self._stream()
            else:
                self._send(HTTPStatus.NOT_FOUND, b"not found\n", "text/plain")
        except (BrokenPipeError, ConnectionResetError, TimeoutError):
            self.close_connection = True

    def _stream(self) -> None:
        hub = self.server.hub
        self.send_response(HTTPStatus.OK)
        self.send_header("Content-Type", "text/event-stream")
        self.send_header("Cache-Control", "no-store")
        self.send_header("X-Accel-Buffering", "no")
        self.end_headers()
        self.close_connection = True
        self.wfile.write(b"retry: 1000\n\n")
        self.wfile.flush()
        seen = 0
        with hub.cond:
            hub.clients += 1
        try:
            while True:
                with hub.cond:
                    if hub.version == seen and not hub.closed:
                        hub.cond.wait(timeout=self.server.keepalive_s)
                    version, data, closed = hub.version, hub.data, hub.closed
                if version != seen and data is not None:
                    self.wfile.write(b"id: %d\ndata: %s\n\n" % (version, data))
                    seen = version
                elif closed:
                    self.wfile.write(b"event: end\ndata: {}\n\n")
                    self.wfile.flush()
                    return
                else:
                    self.wfile.write(b": keep-alive\n\n")
                self.wfile.flush()
        finally:
            with hub.cond:
                hub.clients -= 1


class LiveServer:
    """A localhost server of the live page and its server-sent-events stream.

    Parameters
    ----------
    page_html : str
        The page (:func:`campus_scenario.view.live_page`).
    port : int
        TCP port on 127.0.0.1; 0 picks a free one.
    n_links : int, optional
        Number of links; when given, :meth:`publish` checks every array's length.
    keepalive_s : float
        Seconds between keep-alive comments on an idle stream.
    client_timeout_s : float
        A client that accepts no bytes for this long is dropped (s).

    Use as a context manager, or :meth:`start` / :meth:`close`::

        with LiveServer(live_page(net), port=8765, n_links=len(net.links)) as live:
            print(f"live view: {live.url}")
            ... live.publish(build_snapshot(t, done / total, methods, poses)) ...
    """

    def __init__(self, page_html: str, port: int = 0, n_links: int | None = None,
                 keepalive_s: float = KEEPALIVE_S,
                 client_timeout_s: float = CLIENT_TIMEOUT_S) -> None:
        self.page_html = page_html
        self.port = int(port)
        self.n_links = n_links
        self.keepalive_s = keepalive_s
        self.client_timeout_s = client_timeout_s
        self.published = 0
        self._hub = _Hub()
        self._server: _Server | None = None
        self._thread: threading.Thread | None = None

    def start(self) -> LiveServer:
        """Bind and serve on a daemon thread.

        Raises
        ------
        InputError
            The port is in use or not allowed (one line naming it).
        """
        try:
            self._server = _Server((_HOST, self.port), self.page_html.encode("utf-8"),
                                   self._hub, self.keepalive_s, self.client_timeout_s)
        except OSError as exc:
            if exc.errno == errno.EADDRINUSE:
                raise InputError(f"--port {self.port}: {_HOST}:{self.port} is already in use "
                                 "(expected a free port; 0 picks one)") from None
            if exc.errno == errno.EACCES:
                raise InputError(f"--port {self.port}: not allowed to listen on "
                                 f"{_HOST}:{self.port} (expected a port above 1023)") from None
            raise InputError(f"--port {self.port}: cannot listen on {_HOST}:{self.port} "
                             f"({exc.strerror})") from None
        self.port = self._server.server_address[1]
        self._thread = threading.Thread(target=self._server.serve_forever,
                                        kwargs={"poll_interval": 0.2},
                                        name="campus-live", daemon=True)
        self._thread.start()
        return self

    @property
    def url(self) -> str:
        """Address of the page."""
        return f"http://{_HOST}:{self.port}/"

    @property
    def clients(self) -> int:
        """Open event streams."""
        return self._hub.clients

    def publish(self, snapshot: Mapping[str, Any]) -> None:
        """Make ``snapshot`` the latest and wake the streams (never waits for a client).

        Raises
        ------
        ValueError
            Unknown keys, no ``t_s``, arrays of the wrong length.
        """
        _check_snapshot(snapshot, self.n_links)
        data = json.dumps(snapshot, separators=(",", ":"), allow_nan=False).encode("utf-8")
        hub = self._hub
        with hub.cond:
            hub.data = data
            hub.version += 1
            hub.cond.notify_all()
        self.published += 1

    def close(self) -> None:
        """Send ``end`` to the open streams and stop serving."""
        hub = self._hub
        with hub.cond:
            hub.closed = True
            hub.cond.notify_all()
        if self._server is not None:
            self._server.shutdown()
            self._server.server_close()
            self._server = None
        if self._thread is not None:
            self._thread.join()
            self._thread = None

    def __enter__(self) -> LiveServer:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.close()
