"""The World: one SUMO simulation (through libsumo or TraCI) seen and moved through plain arrays.

This is the only module that talks to SUMO (it imports libsumo and traci). A World is created without
side effects; ``start()`` launches SUMO for (town, density, seed), spawns background traffic, and
``step()`` advances it by ``step_s`` and returns a ``Snapshot``. The ego vehicle is added with
``add_ego`` and moved from outside every step with ``set_ego_pose`` so that the traffic reacts to it.

Two ways to run SUMO (``backend``), the same simulation bit for bit:

* ``libsumo`` (the default): SUMO inside this process, the fastest; libsumo is a process-wide
  singleton, so one running libsumo World per process (``libsumo_busy()`` says whether one runs).
* ``traci``: a SUMO process of its own (the ``sumo`` binary of the ``eclipse-sumo`` package, the
  same SUMO version as libsumo: checked at start) driven over a TraCI socket on localhost; any
  number per process (a Gymnasium ``SyncVectorEnv``), each a few ms per step slower.
"""

from __future__ import annotations

import contextlib
import io
import logging
import math
import os
import shutil
import subprocess
from importlib.metadata import PackageNotFoundError, version

import numpy as np

from sumodrive.harness.core.config import density_counts
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.core.types import Snapshot
from sumodrive.harness.maps.mapinfo import MapInfo, Route, load_map
from sumodrive.harness.maps.towns import net_file
from sumodrive.harness.sim.actors import BICYCLE, CAR, PERSON, VAN, ScriptedActor, actor_arrays
from sumodrive.harness.sim.traffic import EGO_ID, Traffic
from sumodrive.sumo_scenarios import ROOT as SCENARIO_ROOT

log = logging.getLogger(__name__)

EGO_LENGTH_M, EGO_WIDTH_M, EGO_HEIGHT_M = 4.9, 2.1, 1.5
_ACTIVE: list[World] = []  # the World currently owning libsumo in this process
BACKENDS = ("libsumo", "traci")
TRACI_CONNECT_TRIES = 3  # [tries] a new free port each (another process may take the one picked)
TRACI_CONNECT_WAIT_S = 0.02  # [s] between attempts to reach a starting SUMO's socket
TRACI_CONNECT_TIMEOUT_S = 30.0  # [s] how long a starting SUMO may take to open its socket


def _libsumo():
    import libsumo

    return libsumo


def libsumo_busy() -> bool:
    """Whether a World runs on libsumo in this process (the one libsumo simulation a process has)."""
    return bool(_ACTIVE)


def sumo_binary() -> str:
    """The ``sumo`` binary the TraCI backend runs: the ``eclipse-sumo`` package's, else ``sumo`` on PATH."""
    try:
        import sumo as eclipse_sumo  # the eclipse-sumo package: its binaries under SUMO_HOME/bin
    except ImportError:
        eclipse_sumo = None
    if eclipse_sumo is not None:
        path = os.path.join(eclipse_sumo.SUMO_HOME, "bin", "sumo")
        if os.path.isfile(path):
            return path
    path = shutil.which("sumo")
    if path is None:
        raise SumodriveError(f"the traci backend runs SUMO's own binary and none is installed (no eclipse-sumo, "
                             f"no sumo on PATH); pip install eclipse-sumo=={_libsumo_version()}")  # fmt: skip
    return path


def _libsumo_version() -> str:
    try:
        return version("libsumo")
    except PackageNotFoundError:
        return _libsumo().getVersion()[1].removeprefix("SUMO ").removeprefix("v")


class TraciSumo:
    """A SUMO process over TraCI with libsumo's interface (``vehicle``, ``simulation``, ...,
    ``simulationStep``, ``TraCIException``): what the World and the traffic call, on a connection
    of its own (traci's module-level default connection is never touched)."""

    def __init__(self) -> None:
        import traci

        self.TraCIException = traci.TraCIException
        self._conn = None

    def start(self, args: list[str]) -> None:
        import traci
        from traci.main import getFreeSocketPort

        binary = sumo_binary()
        tries = max(1, round(TRACI_CONNECT_TIMEOUT_S / TRACI_CONNECT_WAIT_S))
        for attempt in range(TRACI_CONNECT_TRIES):
            port = getFreeSocketPort()
            proc = subprocess.Popen([binary, *args[1:], "--remote-port", str(port)], stdout=subprocess.DEVNULL)
            try:
                with contextlib.redirect_stdout(io.StringIO()):  # traci prints every retry
                    self._conn = traci.connect(port, numRetries=tries, proc=proc,
                                               waitBetweenRetries=TRACI_CONNECT_WAIT_S)  # fmt: skip
                break
            except (traci.TraCIException, traci.FatalTraCIError, OSError) as exc:
                proc.kill()
                proc.wait()
                if attempt == TRACI_CONNECT_TRIES - 1:
                    raise SumodriveError(f"the SUMO binary {binary} did not answer over TraCI ({exc}); "
                                         "run it by hand to see why, or use the libsumo backend") from exc  # fmt: skip
        got = self._conn.getVersion()[1].removeprefix("SUMO ").removeprefix("v")
        want = _libsumo_version()
        if got != want:
            self.close()
            raise SumodriveError(f"the SUMO binary {binary} is SUMO {got}, libsumo is {want} (trajectories would "
                                 f"differ); pip install eclipse-sumo=={want}")  # fmt: skip

    def __getattr__(self, name: str):
        conn = self.__dict__.get("_conn")
        if conn is None:
            raise AttributeError(name)
        return getattr(conn, name)

    def close(self) -> None:
        """End the SUMO process (killed if it does not take the close command)."""
        conn, self._conn = self._conn, None
        if conn is None:
            return
        try:
            conn.close()
        except Exception:  # the socket or the process went already: make sure the process is gone
            proc = getattr(conn, "_process", None)
            if proc is not None and proc.poll() is None:
                proc.kill()
                proc.wait()


class World:
    """A running SUMO town. Use as a context manager or call ``start()`` / ``close()``.

    Args:
        town: town name (``sumodrive towns``).
        density: named density (empty, regular, dense, busy) or ``(vehicles, pedestrians)``.
        seed: the episode seed.
        stream: a second seed component (the route id): traffic is seeded from (seed, stream).
        step_s: simulation step [s].
        keep_clear: (x, y, radius_m) where no background vehicle spawns (the ego's start).
        backend: how SUMO runs, ``libsumo`` (in this process, one World at a time) or ``traci`` (a
            SUMO process of its own; the same simulation bit for bit): see the module docstring.
    """

    def __init__(
        self,
        town: str,
        density: str | tuple[int, int] = "empty",
        seed: int = 0,
        stream: int = 0,
        step_s: float = 0.1,
        keep_clear: tuple[float, float, float] | None = None,
        backend: str = "libsumo",
    ):
        if backend not in BACKENDS:
            raise SumodriveError(f"unknown SUMO backend {backend!r}; valid: {', '.join(BACKENDS)}")
        self.backend = backend
        self.town = town
        if isinstance(density, str):
            self.n_vehicles, self.n_pedestrians = density_counts(town, density)
        else:
            self.n_vehicles, self.n_pedestrians = (int(density[0]), int(density[1]))
        self.density = density
        self.seed = int(seed)
        self.stream = int(stream)
        self.step_s = float(step_s)
        self.keep_clear = keep_clear
        self._sumo = None
        self._traffic: Traffic | None = None
        self._ego_added = False
        self._tls: list[tuple[str, list[tuple[int, str, np.ndarray]]]] = []
        self._light_static = None
        self._light_raw: list[str] | None = None
        self._light_state: np.ndarray | None = None
        self._actors: dict[str, ScriptedActor] = {}
        self._forced_lights: dict[str, tuple[str, int]] = {}  # tls -> (program, phase) before forcing

    # ------------------------------------------------------------------ lifecycle
    @property
    def map(self) -> MapInfo:
        return load_map(self.town)

    def start(self) -> World:
        if self.backend == "libsumo" and _ACTIVE:
            raise SumodriveError("a World is already running on libsumo in this process; close it first (libsumo "
                                 "runs one simulation per process), or use backend='traci'")  # fmt: skip
        rng = np.random.default_rng([self.seed, self.stream])
        sumo_seed = int(rng.integers(0, 2**31 - 1))
        args = [
            "sumo",
            "-n", str(net_file(self.town)),
            "-a", str(SCENARIO_ROOT / "vtypes.add.xml"),
            "--step-length", f"{self.step_s}",
            "--seed", str(sumo_seed),
            "--begin", "0",
            "--no-step-log", "true",
            "--no-warnings", "true",
            "--collision.action", "warn",
            "--intermodal-collision.action", "warn",
            "--collision.check-junctions", "true",
            "--collision.mingap-factor", "0",
            "--time-to-teleport", "-1",
            "--pedestrian.model", "striping",
            "--threads", "1",
            "--duration-log.disable", "true",
        ]  # fmt: skip
        if self.backend == "libsumo":
            sumo = _libsumo()
            sumo.start(args)
            _ACTIVE.append(self)
        else:
            sumo = TraciSumo()
            sumo.start(args)
        self._sumo = sumo
        self._read_lights()
        self._traffic = Traffic(sumo, self.map, rng, keep_clear=self.keep_clear)
        self._traffic.spawn(self.n_vehicles, self.n_pedestrians)
        return self

    def close(self) -> None:
        if self._sumo is not None:
            try:
                if self.backend == "libsumo" and self._ego_added and EGO_ID in self._sumo.vehicle.getIDList():
                    # a pending moveToXY must not outlive the simulation (libsumo keeps it statically)
                    self._sumo.vehicle.remove(EGO_ID)
                self._sumo.close()
            finally:
                self._sumo = None
                if self in _ACTIVE:
                    _ACTIVE.remove(self)

    def __enter__(self) -> World:
        return self.start()

    def __exit__(self, *exc) -> None:
        self.close()

    def _require(self):
        if self._sumo is None:
            raise SumodriveError("the World is not running; call start() first")
        return self._sumo

    @property
    def sumo(self):
        """The running libsumo module (or its TraCI stand-in), for tools that talk to SUMO directly
        (``benchmarks/sumo_pace.py`` hands the ego back to SUMO's own driver)."""
        return self._require()

    # ------------------------------------------------------------------ stepping
    @property
    def time_s(self) -> float:
        return float(self._require().simulation.getTime())

    def step(self) -> Snapshot:
        """Advance the simulation by one step and return the new snapshot."""
        sumo = self._require()
        sumo.simulationStep()
        self._traffic.after_step()
        for actor in self._actors.values():
            actor.step(self.step_s)
        return self.snapshot()

    def snapshot(self) -> Snapshot:
        sumo = self._require()
        tr = self._traffic
        veh = tr.vehicle_arrays()
        ped = tr.pedestrian_arrays()
        tls_ids, link_idx, in_lanes, stop_lines = self._light_static
        raw = [sumo.trafficlight.getRedYellowGreenState(tls) for tls, _links in self._tls]
        if raw != self._light_raw:  # a light changed: the link states again (else the last array)
            states = [s[i] for s, (_tls, links) in zip(raw, self._tls, strict=True) for i, _lane, _seg in links]
            self._light_state = np.asarray(states, dtype="<U1")
            self._light_state.setflags(write=False)
            self._light_raw = raw
        collisions = tuple((c.collider, c.victim, c.type) for c in sumo.simulation.getCollisions())
        if self._actors:
            actors = list(self._actors.values())
            veh = tuple(_join(a, b) for a, b in zip(veh, actor_arrays(actors, (BICYCLE, VAN, CAR)), strict=True))
            extra = actor_arrays(actors, (PERSON,))
            extra = (extra[0], extra[2], extra[3], extra[5], extra[4])  # ids, xyz, heading, speed, size
            ped = tuple(_join(a, b) for a, b in zip(ped, extra, strict=True))
        return Snapshot(
            time_s=float(sumo.simulation.getTime()),
            vehicle_ids=veh[0],
            vehicle_types=veh[1],
            vehicle_xyz=veh[2],
            vehicle_heading=veh[3],
            vehicle_size=veh[4],
            vehicle_speed=veh[5],
            vehicle_color=veh[6],
            pedestrian_ids=ped[0],
            pedestrian_xyz=ped[1],
            pedestrian_heading=ped[2],
            pedestrian_speed=ped[3],
            pedestrian_size=ped[4],
            light_tls=tls_ids,
            light_link_index=link_idx,
            light_in_lane=in_lanes,
            light_state=self._light_state,
            light_stop_line=stop_lines,
            collisions=collisions,
        )

    def _read_lights(self) -> None:
        sumo = self._sumo
        stop = {sl.lane: sl.segment for sl in self.map.stop_lines}
        self._tls = []
        self._light_raw = None
        tls_col, idx_col, lane_col, seg_col = [], [], [], []
        for tls in sorted(sumo.trafficlight.getIDList()):
            links = []
            for i, group in enumerate(sumo.trafficlight.getControlledLinks(tls)):
                if not group:
                    continue
                in_lane = group[0][0]
                if in_lane not in stop:  # crosswalk signals have no vehicle stop line
                    continue
                links.append((i, in_lane, stop[in_lane]))
                tls_col.append(tls)
                idx_col.append(i)
                lane_col.append(in_lane)
                seg_col.append(stop[in_lane])
            self._tls.append((tls, links))
        self._light_static = (
            np.asarray(tls_col, dtype=object),
            np.asarray(idx_col, dtype=np.int32),
            np.asarray(lane_col, dtype=object),
            np.asarray(seg_col, dtype=float).reshape(-1, 2, 2),
        )
        for a in self._light_static:  # handed to every snapshot: the same arrays, read-only
            a.setflags(write=False)

    # ------------------------------------------------------------------ ego
    def add_ego(self, route: Route, start_lane: str, start_pos_m: float) -> None:
        """Insert the ego (4.9 m x 2.1 m sedan) at the start of ``route``; it appears after one step."""
        sumo = self._require()
        sumo.route.add("ego_route", list(route.edges))
        lane_index = int(start_lane.rsplit("_", 1)[1])
        front = min(start_pos_m + EGO_LENGTH_M / 2.0, self.map.lane(start_lane).length_m)
        sumo.vehicle.add(
            EGO_ID, "ego_route", typeID="ego", depart="now", departLane=str(lane_index),
            departPos=f"{front:.2f}", departSpeed="0",
        )  # fmt: skip
        sumo.vehicle.setSpeedMode(EGO_ID, 32)
        sumo.vehicle.setLaneChangeMode(EGO_ID, 0)
        self._ego_added = True

    def insert_ego(self, route: Route, start_lane: str, start_pos_m: float, max_steps: int = 2) -> Snapshot:
        """``add_ego`` and step until SUMO has inserted it (one step, a second if the lane was busy);
        returns the snapshot of that step."""
        self.add_ego(route, start_lane, start_pos_m)
        snapshot = self.step()
        for _ in range(max_steps - 1):
            if self.ego_present():
                break
            snapshot = self.step()
        return snapshot

    def ego_present(self) -> bool:
        return self._ego_added and EGO_ID in self._require().vehicle.getIDList()

    def set_ego_pose(self, x_m: float, y_m: float, heading_rad: float, speed_mps: float) -> None:
        """Place the ego's centre at (x, y) with a heading; SUMO sees it there from the next step."""
        sumo = self._require()
        fx = x_m + math.cos(heading_rad) * EGO_LENGTH_M / 2.0
        fy = y_m + math.sin(heading_rad) * EGO_LENGTH_M / 2.0
        angle = (90.0 - math.degrees(heading_rad)) % 360.0
        # keepRoute=3: exact position (bit 2), mapped only onto the ego's own route (bit 1). With 2
        # alone SUMO maps it onto any nearby lane (the opposite internal lane of a junction, a
        # crossing road) and replaces its route, and getNextLinks goes empty for the rest of it.
        sumo.vehicle.moveToXY(EGO_ID, "", -1, fx, fy, angle, keepRoute=3)
        sumo.vehicle.setSpeed(EGO_ID, max(float(speed_mps), 0.0))
        in_junction = sumo.vehicle.getLaneID(EGO_ID).startswith(":")
        self._traffic.yield_to_ego(
            x_m, y_m, heading_rad, EGO_LENGTH_M, EGO_WIDTH_M, self.time_s, speed_mps, in_junction
        )

    def ego_lane(self) -> tuple[str, float]:
        """The lane SUMO maps the ego onto and its position along it (front bumper)."""
        sumo = self._require()
        return sumo.vehicle.getLaneID(EGO_ID), float(sumo.vehicle.getLanePosition(EGO_ID))

    def ego_route(self) -> tuple[str, ...]:
        """The edges of the ego's route as SUMO holds it now."""
        return tuple(self._require().vehicle.getRoute(EGO_ID))

    def ego_next_tls(self) -> list[tuple[str, int, float, str]]:
        """SUMO's next traffic lights for the ego: (tls id, link index, distance m, state)."""
        return [tuple(x) for x in self._require().vehicle.getNextTLS(EGO_ID)]

    def ego_next_links(self) -> list[tuple]:
        """SUMO's upcoming links for the ego, as libsumo 1.28 orders them: (lane, hasPriority, isOpen,
        hasFoe, via lane, state, direction, length)."""
        return [tuple(x) for x in self._require().vehicle.getNextLinks(EGO_ID)]

    def ego_collisions(self, snapshot: Snapshot) -> list[tuple[str, str]]:
        """SUMO's collision events involving the ego in this step: (other id, SUMO type)."""
        out = []
        for collider, victim, kind in snapshot.collisions:
            if collider == EGO_ID:
                out.append((victim, kind))
            elif victim == EGO_ID:
                out.append((collider, kind))
        return out

    # ------------------------------------------------------------------ helpers for tests and tools
    def add_vehicle(self, vid: str, edges: list[str], lane_index: int, pos_m: float, type_id: str = "car",
                    speed_mps: float | None = 0.0) -> None:  # fmt: skip
        """Insert one extra vehicle with a fixed route (scripted scenes, scenarios and tests); at
        ``speed_mps``, or (None) the highest speed SUMO finds safe there."""
        self._traffic.add_scripted_vehicle(vid, edges, lane_index, pos_m, type_id, speed_mps)

    def pedestrian_lanes(self) -> dict[str, str]:
        """The lane (sidewalk, walking area or crossing) each pedestrian is on: {person id: lane id}."""
        return self._traffic.pedestrian_lanes()

    def add_person(self, pid: str, edge: str, pos_m: float, to_pos_m: float) -> None:
        """Insert one extra person walking along ``edge`` (scripted scenes and tests)."""
        self._traffic.add_scripted_person(pid, edge, pos_m, to_pos_m)

    def vehicle_speed(self, vid: str) -> float:
        return float(self._require().vehicle.getSpeed(vid))

    def stop_vehicle(self, vid: str) -> None:
        """Hold a vehicle still where it is (parked obstacles in tests)."""
        sumo = self._require()
        sumo.vehicle.setSpeedMode(vid, 0)
        sumo.vehicle.setSpeed(vid, 0.0)

    # ------------------------------------------------------------------ scenarios
    def add_actor(self, actor: ScriptedActor) -> None:
        """Add a scripted actor (``harness.sim.actors``): in every snapshot from the next one on."""
        if actor.id in self._actors:
            raise ValueError(f"a scripted actor {actor.id!r} exists already")
        self._actors[actor.id] = actor

    def remove_actor(self, actor_id: str) -> None:
        self._actors.pop(actor_id, None)

    def actor(self, actor_id: str) -> ScriptedActor | None:
        return self._actors.get(actor_id)

    def drive_vehicle(self, vid: str, speed_mps: float, ignore_rules: bool, blind: bool = False) -> None:
        """Set a (scripted) SUMO vehicle's speed; with ``ignore_rules`` it keeps its gap to the car
        ahead but no longer stops for lights or yields at junctions (SUMO speed mode 7); ``blind``:
        it keeps the speed whatever is in its way (speed mode 0: through a junction the ego is in)."""
        sumo = self._require()
        sumo.vehicle.setSpeedMode(vid, 0 if blind else 7 if ignore_rules else 31)
        sumo.vehicle.setSpeed(vid, max(float(speed_mps), 0.0))

    def clear_lanes(self, lanes: dict[str, float]) -> list[str]:
        """Replace the background vehicles on each lane at or past its position (lane -> metres)."""
        return self._traffic.clear_lanes(lanes, "scenario")

    def vehicle_lane_position(self, vid: str) -> tuple[str, float]:
        sumo = self._require()
        return sumo.vehicle.getLaneID(vid), float(sumo.vehicle.getLanePosition(vid))

    def has_vehicle(self, vid: str) -> bool:
        return vid in self._require().vehicle.getIDList()

    def force_light(self, tls: str, states: dict[int, str], others: str = "r") -> None:
        """Hold light ``tls`` in a fixed state: link index -> state char, every other link ``others``
        (a scenario's conflicting green); ``release_light`` gives it back its program."""
        sumo = self._require()
        if tls not in self._forced_lights:
            self._forced_lights[tls] = (sumo.trafficlight.getProgram(tls), int(sumo.trafficlight.getPhase(tls)))
        n = len(sumo.trafficlight.getRedYellowGreenState(tls))
        sumo.trafficlight.setRedYellowGreenState(tls, "".join(states.get(i, others) for i in range(n)))

    def release_light(self, tls: str) -> None:
        if tls in self._forced_lights:
            program, phase = self._forced_lights.pop(tls)
            sumo = self._require()
            sumo.trafficlight.setProgram(tls, program)
            sumo.trafficlight.setPhase(tls, phase)

    @staticmethod
    def sumo_version() -> str:
        return _libsumo().getVersion()[1]


def _join(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Two snapshot arrays of the same kind, one after the other (scripted actors after SUMO's)."""
    if not len(b):
        return a
    return np.concatenate([a, b])
