"""The libsumo session adapter: the ONLY module of the project that imports libsumo.

libsumo runs one simulation per process and silently replaces a running one when ``start`` is
called again, so :class:`SumoSession` is a context manager that refuses a second live session
in the same process. Every read happens through it and returns numpy arrays; each getter is
read at most once per step (cached until the next :meth:`SumoSession.step`).

Positions are SUMO's network x/y (m). Yaw is radians counter-clockwise from +x; SUMO's angle is
degrees clockwise from north, so ``yaw = radians(90 - angle)``. A vehicle's position is its
front bumper.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass
from itertools import chain
from operator import itemgetter
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np

from sumo_net.build import sumo_binary
from sumo_net.errors import InputError

_LIVE: SumoSession | None = None
#: Variables of the person context subscription: libsumo's VAR_POSITION, VAR_SPEED, VAR_ANGLE
#: (TraCI protocol constants, fixed: 0x42, 0x40, 0x43).
CONTEXT_VARS: tuple[int, int, int] = (0x42, 0x40, 0x43)
_GET_POSITION, _GET_SPEED, _GET_ANGLE = (itemgetter(k) for k in CONTEXT_VARS)


class SumoError(InputError):
    """SUMO refused to start or failed while running; the message is SUMO's own."""


def _libsumo() -> ModuleType:
    import libsumo

    return libsumo


def _not_running(*_args: object) -> Any:
    raise RuntimeError("the SUMO session is not running")


#: The libsumo functions the per-step loop calls, bound once per session (``name`` -> the
#: domain and function of libsumo): each call then costs SUMO's own work and no Python
#: attribute lookups or wrapper frames (a few hundred nanoseconds per call, a dozen calls
#: per step).
_BOUND: dict[str, tuple[str, str]] = {
    "_time": ("simulation", "getTime"),
    "_departed_persons": ("simulation", "getDepartedPersonIDList"),
    "_arrived_persons": ("simulation", "getArrivedPersonIDList"),
    "_arrived_vehicles": ("simulation", "getArrivedIDList"),
    "_vehicle_list": ("vehicle", "getIDList"),
    "_vehicle_position": ("vehicle", "getPosition"),
    "_vehicle_angle": ("vehicle", "getAngle"),
    "_vehicle_route_index": ("vehicle", "getRouteIndex"),
    "_context": ("vehicle", "getContextSubscriptionResults"),
    "_person_road": ("person", "getRoadID"),
    "_person_lane": ("person", "getLaneID"),
    "_person_lane_position": ("person", "getLanePosition"),
    "_person_speed_factor": ("person", "getSpeedFactor"),
}


def angle_to_yaw(angle_deg: np.ndarray | float) -> np.ndarray | float:
    """SUMO angle (deg, clockwise from north) -> yaw (rad, counter-clockwise from +x)."""
    return np.radians(90.0 - np.asarray(angle_deg, dtype=float))


def yaw_to_angle(yaw_rad: np.ndarray | float) -> np.ndarray | float:
    """Yaw (rad, counter-clockwise from +x) -> SUMO angle (deg, clockwise from north)."""
    return np.mod(90.0 - np.degrees(np.asarray(yaw_rad, dtype=float)), 360.0)


@dataclass(frozen=True)
class Snapshot:
    """Everything the controller reads from one SUMO step.

    Attributes
    ----------
    t_s : float
        Simulation time after the step (s).
    person_ids : ndarray of str, shape (n,)
        Persons walking now (departed, not arrived).
    person_xy : ndarray, shape (n, 2)
        Positions (m).
    person_speed : ndarray, shape (n,)
        Speeds (m/s).
    person_road : ndarray of str, shape (n,)
        Road ids; ``":..."`` on walkingareas and crossings.
    person_lanepos : ndarray, shape (n,)
        Position along the current lane (m).
    vehicle_ids : ndarray of str, shape (k,)
    vehicle_pose : ndarray, shape (k, 3)
        x (m), y (m), yaw (rad) of each vehicle's front bumper.
    """

    t_s: float
    person_ids: np.ndarray
    person_xy: np.ndarray
    person_speed: np.ndarray
    person_road: np.ndarray
    person_lanepos: np.ndarray
    vehicle_ids: np.ndarray
    vehicle_pose: np.ndarray


class NearbyPersons:
    """Persons near one vehicle after a step, from its context subscription.

    Built from SUMO's raw context result (:meth:`from_context`), it keeps that result and
    makes the arrays only when they are first read: the per-step loop hands it on without
    numpy calls, and a batch consumer converts many steps at once with :func:`stack_nearby`
    (the same values, element for element).

    Attributes
    ----------
    ids : tuple of str, shape (m,)
        Person ids, sorted (SUMO's result order is not stable across runs).
    xy : ndarray, shape (m, 2)
        Positions (m).
    speed : ndarray, shape (m,)
        Speeds (m/s).
    yaw : ndarray, shape (m,)
        Walking directions (rad, counter-clockwise from +x).
    """

    __slots__ = ("_raw", "_speed", "_xy", "_yaw", "ids")

    def __init__(self, ids: Sequence[str], xy: np.ndarray, speed: np.ndarray,
                 yaw: np.ndarray) -> None:
        self.ids: tuple[str, ...] = tuple(ids)
        self._raw: dict[str, Any] | None = None
        self._xy, self._speed, self._yaw = xy, speed, yaw

    @classmethod
    def from_context(cls, res: dict[str, Any]) -> NearbyPersons:
        """From ``getContextSubscriptionResults`` over :data:`CONTEXT_VARS` (not empty)."""
        self = cls.__new__(cls)
        self.ids = tuple(sorted(res))
        self._raw = res
        self._xy = self._speed = self._yaw = None
        return self

    def _materialise(self) -> None:
        _, self._xy, self._speed, self._yaw = stack_nearby((self,))
        self._raw = None

    @property
    def xy(self) -> np.ndarray:
        if self._raw is not None:
            self._materialise()
        return self._xy

    @property
    def speed(self) -> np.ndarray:
        if self._raw is not None:
            self._materialise()
        return self._speed

    @property
    def yaw(self) -> np.ndarray:
        if self._raw is not None:
            self._materialise()
        return self._yaw

    def __len__(self) -> int:
        return len(self.ids)

    def __repr__(self) -> str:
        return f"NearbyPersons(ids={self.ids!r})"

    @property
    def vxy(self) -> np.ndarray:
        """Velocities (m/s), shape (m, 2), from speed and walking direction."""
        return np.column_stack([self.speed * np.cos(self.yaw), self.speed * np.sin(self.yaw)])


def stack_nearby(items: Sequence[NearbyPersons]
                 ) -> tuple[list[str], np.ndarray, np.ndarray, np.ndarray]:
    """Several results concatenated in order: ids, xy (n, 2) m, speed (n,) m/s, yaw (n,) rad.

    Results still holding SUMO's raw rows are converted together (each variable gathered from
    every person's record by one C-level ``map``, one array and one angle conversion for all
    of them) instead of one small array per step.
    """
    ids: list[str] = []
    chunks: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []
    records: list[dict[int, Any]] = []

    def flush() -> None:
        if records:
            n = len(records)
            xy = np.fromiter(chain.from_iterable(map(_GET_POSITION, records)), float, 2 * n)
            speed = np.fromiter(map(_GET_SPEED, records), float, n)
            angle = np.fromiter(map(_GET_ANGLE, records), float, n)
            chunks.append((xy.reshape(n, 2), speed, np.radians(90.0 - angle)))
            records.clear()

    for p in items:
        ids.extend(p.ids)
        if p._raw is not None:
            records.extend(map(p._raw.__getitem__, p.ids))
        elif len(p):
            flush()
            chunks.append((np.asarray(p.xy, float).reshape(-1, 2),
                           np.asarray(p.speed, float), np.asarray(p.yaw, float)))
    flush()
    if not chunks:
        return ids, np.empty((0, 2)), np.empty(0), np.empty(0)
    if len(chunks) == 1:
        return ids, *chunks[0]
    xy, speed, yaw = (np.concatenate(c) for c in zip(*chunks, strict=True))
    return ids, xy, speed, yaw


#: The result for a vehicle with nobody near (shared: it is immutable).
NOBODY = NearbyPersons((), np.empty((0, 2)), np.empty(0), np.empty(0))


class SumoSession:
    """A headless libsumo simulation as a context manager.

    Parameters
    ----------
    net : str or Path
        The ``.net.xml``.
    routes : sequence of str or Path
        Route files (persons, vehicle types, flows).
    additional : sequence of str or Path
        Additional files (detectors, polygons).
    step_s : float
        Step length (s).
    seed : int
        SUMO's random seed (draw it from the run's numpy Generator).
    options : sequence of str
        Further SUMO options, e.g. ``("--pedestrian.striping.dawdling", "0")``.

    Examples
    --------
    >>> with SumoSession("campus.net.xml", routes=["demand.rou.xml"]) as s:  # doctest: +SKIP
    ...     while s.time_s < 60:
    ...         s.step()
    ...         snap = s.snapshot()
    """

    def __init__(
        self,
        net: str | Path,
        routes: Sequence[str | Path] = (),
        additional: Sequence[str | Path] = (),
        step_s: float = 0.1,
        seed: int = 42,
        options: Sequence[str] = (),
    ) -> None:
        self.net = Path(net)
        self.routes = [Path(r) for r in routes]
        self.additional = [Path(a) for a in additional]
        self.step_s = float(step_s)
        self.seed = int(seed)
        self.options = list(options)
        self._ls: ModuleType | None = None
        self._step: Any = None
        self._bind(None)
        self._cache: dict[str, Any] = {}
        self._contexts: dict[str, float] = {}
        self.time_s = 0.0
        self._step_wall_s = 0.0
        self._stepper: ModuleType | None = None
        self.sumo_start_wall_s = 0.0

    # -- lifecycle ------------------------------------------------------------------------
    def command(self) -> list[str]:
        """The SUMO command line this session starts."""
        cmd = [str(sumo_binary("sumo")), "-n", str(self.net)]
        if self.routes:
            cmd += ["-r", ",".join(str(r) for r in self.routes)]
        if self.additional:
            cmd += ["-a", ",".join(str(a) for a in self.additional)]
        cmd += [
            "--step-length", repr(self.step_s), "--seed", str(self.seed),
            "--no-step-log", "true", "--no-warnings", "true", "--duration-log.disable", "true",
            *self.options,
        ]
        return cmd

    def __enter__(self) -> SumoSession:
        global _LIVE
        if _LIVE is not None:
            raise RuntimeError(
                "a SUMO session is already running in this process (libsumo allows one; "
                "close it first or use another process)"
            )
        for f in (self.net, *self.routes, *self.additional):
            if not f.is_file():
                raise InputError(f"{f}: no such file (needed to start SUMO)")
        ls = _libsumo()
        t0 = time.perf_counter()
        try:
            ls.start(self.command())
        except Exception as exc:  # libsumo.TraCIException / FatalTraCIError carry SUMO's text
            raise SumoError(f"{self.net}: SUMO failed to start: {_sumo_message(exc)}") from None
        # SUMO loading its inputs (the network, the demand: it expands every personFlow into its
        # persons here), the part of SUMO's own cost that is not a step
        self.sumo_start_wall_s = time.perf_counter() - t0
        self._ls = ls
        # SUMO's own step: libsumo's module-level simulationStep only adds traci-style step
        # listeners (none are used here) around it
        raw = getattr(ls, "_libsumo", None)
        self._step = getattr(raw, "simulation_step", None) or ls.simulation.step
        self._bind(ls)
        _LIVE = self
        self.time_s = float(ls.simulation.getTime())
        return self

    def _bind(self, ls: ModuleType | None) -> None:
        """Bind the per-step libsumo functions (:data:`_BOUND`), or, with None, make them
        raise as :attr:`_sumo` does."""
        raw = getattr(ls, "_libsumo", None)
        for name, (domain, fn) in _BOUND.items():
            if ls is None:
                setattr(self, name, _not_running)
                continue
            # the compiled function itself where libsumo has one (its Python-level
            # ``ls.domain.fn`` only passes the arguments on), else libsumo's public one
            setattr(self, name, getattr(raw, f"{domain}_{fn}", None)
                    or getattr(getattr(ls, domain), fn))

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        """End the simulation (idempotent). Output files are complete after this."""
        global _LIVE
        if self._ls is not None:
            if self._stepper is not None:  # its steps' time stays with this session
                self._step_wall_s = self.sumo_step_wall_s
                self._stepper = None  # (the next session's start resets it)
            try:
                self._ls.close()
            finally:
                self._ls = None
                self._step = _not_running
                self._bind(None)
                if _LIVE is self:
                    _LIVE = None

    @property
    def _sumo(self) -> ModuleType:
        """The libsumo module, for what this adapter does not wrap (keep such use rare)."""
        if self._ls is None:
            raise RuntimeError("the SUMO session is not running")
        return self._ls

    # -- stepping -------------------------------------------------------------------------
    def step(self) -> float:
        """Advance one step; returns the new simulation time (s).

        The wall time spent inside SUMO's step accumulates in :attr:`sumo_step_wall_s` (the
        floor any run's cost is measured against).
        """
        if self._ls is None:
            raise RuntimeError("the SUMO session is not running")
        try:
            t0 = time.perf_counter()
            self._step(0.0)
            self._step_wall_s += time.perf_counter() - t0
        except Exception as exc:
            raise self.failure(exc) from None
        if self._cache:
            self._cache.clear()
        t = self.time_s = float(self._time())
        return t

    @property
    def sumo_step_wall_s(self) -> float:
        """Wall time spent inside SUMO's steps so far (s), through :meth:`step` and the
        compiled stepper alike."""
        return self._step_wall_s + (self._stepper.step_seconds() if self._stepper else 0.0)

    def stepper(self) -> ModuleType | None:
        """The compiled stepper (:mod:`sumo_net.stepper`) on this running session, or None
        where it is off or cannot be built.

        Its ``step()`` advances SUMO one step and returns ``(t, departed persons, arrived
        persons, arrived vehicles, running vehicles, their route indices)``, keeping the
        vehicles' poses and the persons near every vehicle given to ``watch(vid)`` (after
        :meth:`subscribe_persons_near`) for ``drain_poses()`` / ``drain_near()``. Its errors
        (``Error``) become :class:`SumoError` through :meth:`failure`; the time spent in its
        steps counts in :attr:`sumo_step_wall_s`. Call :meth:`stepped` after each of its steps.
        """
        if self._ls is None:
            raise RuntimeError("the SUMO session is not running")
        if self._stepper is None:
            from sumo_net import stepper

            mod = stepper.load()
            if mod is None:
                return None
            mod.reset()
            self._stepper = mod
        return self._stepper

    def stepped(self, t_s: float) -> None:
        """The compiled stepper advanced SUMO to ``t_s`` (s): this step's cached reads are
        forgotten, as after :meth:`step`."""
        self.time_s = t_s
        if self._cache:
            self._cache.clear()

    def failure(self, exc: BaseException) -> SumoError:
        """The error of a failed step, with SUMO's message and the time it failed at."""
        return SumoError(f"{self.net}: SUMO failed at t={self.time_s:.1f} s: "
                         f"{_sumo_message(exc)}")

    def _cached(self, key: str, fn: Any) -> Any:
        if key not in self._cache:
            self._cache[key] = fn()
        return self._cache[key]

    # -- persons ----------------------------------------------------------------------------
    def person_ids(self) -> np.ndarray:
        """Ids of walking persons, shape (n,), str."""
        return self._cached("pid", lambda: np.array(self._sumo.person.getIDList(), dtype=object))

    def departed_person_ids(self) -> tuple[str, ...]:
        """Persons that departed in the last step (SUMO's tuple: read every step, kept cheap)."""
        return self._departed_persons()

    def arrived_person_ids(self) -> tuple[str, ...]:
        """Persons that arrived in the last step (SUMO's tuple)."""
        return self._arrived_persons()

    def person_roads(self) -> np.ndarray:
        """Road id of every walking person (order of :meth:`person_ids`), shape (n,)."""
        get = self._person_road
        return self._cached("proad",
                            lambda: np.array([get(p) for p in self.person_ids()], dtype=object))

    def person_xy(self) -> np.ndarray:
        """Positions of every walking person, shape (n, 2), m."""
        get = self._sumo.person.getPosition
        return self._cached("pxy", lambda: np.array([get(p) for p in self.person_ids()],
                                                    dtype=float).reshape(-1, 2))

    def person_speed(self) -> np.ndarray:
        """Speeds of every walking person, shape (n,), m/s."""
        get = self._sumo.person.getSpeed
        return self._cached("pv", lambda: np.array([get(p) for p in self.person_ids()],
                                                   dtype=float))

    def person_lanepos(self) -> np.ndarray:
        """Lane positions of every walking person, shape (n,), m."""
        get = self._person_lane_position
        return self._cached("plp", lambda: np.array([get(p) for p in self.person_ids()],
                                                    dtype=float))

    def person_road(self, pid: str) -> str:
        """Road id of one person (``":..."`` on walkingareas and crossings)."""
        return self._person_road(pid)

    def person_lane(self, pid: str) -> str:
        """Lane id of one person (an edge may have several pedestrian lanes)."""
        return self._person_lane(pid)

    def person_lane_position(self, pid: str) -> float:
        """Position of one person along its current lane (m)."""
        return float(self._person_lane_position(pid))

    def person_speed_factor(self, pid: str) -> float:
        """The speed factor SUMO drew for one person (its speed / the vType's desired speed)."""
        return float(self._person_speed_factor(pid))

    def set_person_speed(self, pid: str, speed_mps: float) -> None:
        """Set one person's walking speed (m/s) from now on."""
        self._sumo.person.setSpeed(pid, float(speed_mps))

    def person_values(self, ids: Sequence[str], what: str) -> np.ndarray:
        """One variable for selected persons.

        Parameters
        ----------
        ids : sequence of str
        what : {"xy", "speed", "lanepos", "angle", "road"}
        """
        p = self._sumo.person
        if what == "xy":
            return np.array([p.getPosition(i) for i in ids], dtype=float).reshape(-1, 2)
        getter = {"speed": p.getSpeed, "lanepos": p.getLanePosition, "angle": p.getAngle,
                  "road": p.getRoadID}[what]
        dtype = object if what == "road" else float
        return np.array([getter(i) for i in ids], dtype=dtype)

    # -- vehicles -------------------------------------------------------------------------
    def vehicle_ids(self) -> np.ndarray:
        """Ids of running vehicles, shape (k,)."""
        return self._cached("vid", lambda: np.array(self._vehicle_list(), dtype=object))

    def vehicle_poses(self) -> np.ndarray:
        """Front-bumper poses x, y (m), yaw (rad) of running vehicles, shape (k, 3)."""

        def read() -> np.ndarray:
            return np.array([self.vehicle_pose(v) for v in self.vehicle_ids()],
                            dtype=float).reshape(-1, 3)

        return self._cached("vpose", read)

    def vehicle_id_list(self) -> tuple[str, ...]:
        """Ids of running vehicles as SUMO returns them (no array: for the per-step loop)."""
        return self._vehicle_list()

    def vehicle_pose(self, vid: str) -> tuple[float, float, float]:
        """Front-bumper pose of one vehicle: x (m), y (m), yaw (rad)."""
        x, y = self._vehicle_position(vid)
        return x, y, math.radians(90.0 - self._vehicle_angle(vid))

    def vehicle_road(self, vid: str) -> str:
        """Road id of a vehicle (``":..."`` inside junctions)."""
        return self._sumo.vehicle.getRoadID(vid)

    def vehicle_route_index(self, vid: str) -> int:
        """Index of the vehicle's current edge in its route (SUMO keeps the passed edges at the
        front of the route, also after :meth:`set_route`; inside a junction: the edge before)."""
        return int(self._vehicle_route_index(vid))

    def vehicle_route(self, vid: str) -> tuple[str, ...]:
        """The vehicle's whole route (SUMO edge ids): the edges it has passed, its current one
        and those ahead (:meth:`vehicle_route_index` indexes it)."""
        try:
            return tuple(self._sumo.vehicle.getRoute(vid))
        except Exception as exc:
            raise SumoError(f"{self.net}: no route of vehicle {vid!r}: "
                            f"{_sumo_message(exc)}") from None

    def arrived_vehicle_ids(self) -> tuple[str, ...]:
        """Vehicles that arrived (or were removed) in the last step (SUMO's tuple)."""
        return self._arrived_vehicles()

    def vehicle_speed(self, vid: str) -> float:
        """Current speed of a vehicle (m/s)."""
        return float(self._sumo.vehicle.getSpeed(vid))

    def add_vehicle(self, vid: str, edges: Sequence[str], type_id: str = "DEFAULT_VEHTYPE",
                    depart_pos: float = 0.0, speed_mps: float | None = None) -> None:
        """Insert a vehicle now on a route, optionally held at a constant speed.

        Parameters
        ----------
        vid : str
        edges : sequence of str
            Initial route (SUMO edge ids).
        type_id : str
            A vType defined in the route files.
        depart_pos : float
            Position on the first edge (m).
        speed_mps : float, optional
            If given, ``setSpeed`` holds this speed (SUMO keeps it safe around persons).
        """
        ls = self._sumo
        rid = f"route_{vid}"
        try:
            ls.route.add(rid, list(edges))
            ls.vehicle.add(vid, rid, typeID=type_id, depart="now", departPos=str(depart_pos),
                           departSpeed="0")
            if speed_mps is not None:
                ls.vehicle.setSpeed(vid, float(speed_mps))
        except Exception as exc:
            raise SumoError(f"{self.net}: cannot add vehicle {vid!r} on {list(edges)}: "
                            f"{_sumo_message(exc)}") from None

    def set_route(self, vid: str, edges: Sequence[str]) -> None:
        """Replace a vehicle's route; it must begin with the vehicle's current edge."""
        try:
            self._sumo.vehicle.setRoute(vid, list(edges))
        except Exception as exc:
            raise SumoError(f"{self.net}: cannot route {vid!r} along {list(edges)}: "
                            f"{_sumo_message(exc)}") from None

    def set_speed(self, vid: str, speed_mps: float) -> None:
        """Hold a vehicle at a speed (m/s); -1 gives control back to SUMO."""
        self._sumo.vehicle.setSpeed(vid, float(speed_mps))

    # -- context subscriptions (cheap candidate lists around a vehicle) -------------------
    def subscribe_persons_near(self, vid: str, radius_m: float) -> None:
        """Subscribe to persons within ``radius_m`` of vehicle ``vid`` (position, speed, angle)."""
        c = self._sumo.constants
        self._sumo.vehicle.subscribeContext(
            vid, c.CMD_GET_PERSON_VARIABLE, float(radius_m), list(CONTEXT_VARS))
        self._contexts[vid] = float(radius_m)

    def persons_near(self, vid: str) -> NearbyPersons:
        """Persons near a subscribed vehicle after this step (sorted by id)."""
        res = self._context(vid)
        if not res:
            return NOBODY
        return NearbyPersons.from_context(res)

    # -- detectors ----------------------------------------------------------------------------
    def loop_last_interval_count(self, det_id: str) -> int:
        """Persons/vehicles an E1 detector counted in its last completed interval."""
        return int(self._sumo.inductionloop.getLastIntervalVehicleNumber(det_id))

    def loop_interval_count(self, det_id: str) -> int:
        """Persons/vehicles an E1 detector counted in its current interval."""
        return int(self._sumo.inductionloop.getIntervalVehicleNumber(det_id))

    # -- whole snapshot -------------------------------------------------------------------------
    def snapshot(self) -> Snapshot:
        """Every person and vehicle now (reads each getter once per step)."""
        return Snapshot(
            t_s=self.time_s,
            person_ids=self.person_ids(),
            person_xy=self.person_xy(),
            person_speed=self.person_speed(),
            person_road=self.person_roads(),
            person_lanepos=self.person_lanepos(),
            vehicle_ids=self.vehicle_ids(),
            vehicle_pose=self.vehicle_poses(),
        )

    def min_expected_persons(self) -> int:
        """Persons still to depart or walking (0 when all demand is done)."""
        return int(self._sumo.simulation.getMinExpectedNumber())


def _sumo_message(exc: BaseException) -> str:
    text = str(exc).strip() or type(exc).__name__
    return " ".join(text.split())
