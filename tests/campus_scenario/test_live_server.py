"""The live server (campus_scenario.live_server) over real localhost sockets, fed by a fake
publisher."""

from __future__ import annotations

import json
import socket
import threading
import urllib.error
import urllib.request

import numpy as np
import pytest

from campus_scenario.live_server import LiveServer, build_snapshot
from sumo_net.errors import InputError

PAGE = "<!doctype html><title>live</title><p>page</p>"


def _snap(k: int, n: int = 4) -> dict:
    rate = np.arange(n, dtype=float) + k
    rate[0] = np.nan
    return build_snapshot(10.0 * k, k / 100, {"moving_observer": {"rate_per_min": rate}},
                          shuttles=[("gem0", float(k), 2.0, 0.5)], n_links=n)


class _Stream:
    """A raw server-sent-events client: reads ``data:`` events off a socket."""

    def __init__(self, port: int) -> None:
        self.sock = socket.create_connection(("127.0.0.1", port), timeout=10)
        self.sock.sendall(b"GET /events HTTP/1.1\r\nHost: x\r\nAccept: text/event-stream\r\n\r\n")
        self.buf = b""

    def event(self) -> tuple[str, dict]:
        """The next event (type, data), skipping comments and retry lines."""
        while True:
            while b"\n\n" not in self.buf:
                chunk = self.sock.recv(65536)
                if not chunk:
                    raise EOFError("stream closed")
                self.buf += chunk
            block, self.buf = self.buf.split(b"\n\n", 1)
            kind, data = "message", None
            for line in block.decode().splitlines():
                if line.startswith("event: "):
                    kind = line[7:]
                elif line.startswith("data: "):
                    data = json.loads(line[6:])
            if data is not None:
                return kind, data

    def close(self) -> None:
        self.sock.close()


def test_build_snapshot_turns_nan_into_null_and_checks_lengths():
    s = _snap(3)
    assert s["methods"]["moving_observer"]["rate_per_min"] == [None, 4.0, 5.0, 6.0]
    assert s["shuttles"] == [{"id": "gem0", "x_m": 3.0, "y_m": 2.0, "yaw_rad": 0.5}]
    assert s["progress"] == 0.03 and s["t_s"] == 30.0 and s["done"] is False
    with pytest.raises(ValueError, match="expected 5 values"):
        build_snapshot(0, 0, {"moving_observer": {"rate_per_min": [1.0]}}, n_links=5)
    with pytest.raises(ValueError, match="unknown key"):
        build_snapshot(0, 0, {"moving_observer": {"rate": [1.0]}})


def test_endpoints_serve_the_page_the_latest_snapshot_and_404():
    with LiveServer(PAGE, port=0, n_links=4) as live:
        with urllib.request.urlopen(live.url, timeout=10) as r:
            assert r.read().decode() == PAGE
        with urllib.request.urlopen(live.url + "snapshot", timeout=10) as r:
            assert r.status == 204
        live.publish(_snap(1))
        live.publish(_snap(2))
        with urllib.request.urlopen(live.url + "snapshot", timeout=10) as r:
            assert json.loads(r.read()) == _snap(2)
        with pytest.raises(urllib.error.HTTPError) as e:
            urllib.request.urlopen(live.url + "nothing", timeout=10)
        assert e.value.code == 404
        with pytest.raises(ValueError, match="expected 4 values"):
            live.publish(build_snapshot(0, 0, {"ground_truth": {"rate_per_min": [1.0]}}))
        with pytest.raises(ValueError, match="unknown key"):
            live.publish({"t_s": 0.0, "speed": 1})


def test_stream_sends_the_latest_at_once_then_each_new_snapshot_then_end():
    live = LiveServer(PAGE, port=0, n_links=4).start()
    try:
        live.publish(_snap(1))
        live.publish(_snap(2))
        st = _Stream(live.port)
        assert st.event() == ("message", _snap(2))  # the latest, not the history
        for k in (3, 4, 5):
            live.publish(_snap(k))
            assert st.event() == ("message", _snap(k))
    finally:
        live.close()
    assert st.event() == ("end", {})
    st.close()


def test_a_client_that_never_reads_blocks_neither_the_publisher_nor_other_clients():
    """3,000-link snapshots (about 100 kB each) until far more than the socket buffers hold
    have been published while one client reads nothing. The server would drop that client
    only after an hour, so a publisher that waited for it could not finish in the test."""
    n = 3000
    big = [build_snapshot(k, k / 300, {"moving_observer": {
        "rate_per_min": np.random.default_rng(k).random(n) * 1e3}}, n_links=n)
        for k in range(3)]
    live = LiveServer(PAGE, port=0, n_links=n, client_timeout_s=3600).start()
    stalled = _Stream(live.port)  # connects and then never reads
    try:
        live.publish(big[0])
        done = threading.Event()

        def publisher() -> None:
            for k in range(300):
                snap = dict(big[k % 3], t_s=float(k))
                live.publish(snap)
            done.set()

        th = threading.Thread(target=publisher, daemon=True)
        th.start()
        assert done.wait(60), "publish() blocked behind a client that does not read"
        fresh = _Stream(live.port)
        kind, data = fresh.event()
        assert kind == "message" and data["t_s"] == 299.0
        fresh.close()
        assert live.published == 301
    finally:
        closer = threading.Thread(target=live.close, daemon=True)
        closer.start()
        closer.join(60)
        assert not closer.is_alive(), "close() hung on a client that does not read"
        stalled.close()


def test_a_client_that_goes_away_ends_only_its_own_stream():
    with LiveServer(PAGE, port=0, n_links=4) as live:
        live.publish(_snap(1))
        a, b = _Stream(live.port), _Stream(live.port)
        assert a.event()[1] == _snap(1) and b.event()[1] == _snap(1)
        a.close()
        for k in range(2, 40):
            live.publish(_snap(k))
        last = None
        while last != _snap(39):
            last = b.event()[1]
        b.close()


def test_a_port_in_use_is_one_line_input_error():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        port = s.getsockname()[1]
        with pytest.raises(InputError) as e:
            LiveServer(PAGE, port=port).start()
    msg = str(e.value)
    assert "\n" not in msg and f"--port {port}" in msg and "already in use" in msg
