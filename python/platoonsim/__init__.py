"""platoonsim from Python: run a scenario step by step and read its state (docs/python.md).

    import platoonsim
    with platoonsim.Simulation("arterial", share=40, equipped="cacc") as sim:
        while not sim.done:
            sim.step()
            v = sim.vehicles.speed[sim.vehicles.active]   # numpy, no copy
    print(sim.result.summary["trip_means"]["duration"])

A scenario is a scenario file (TOML), a SUMO configuration (.sumocfg) or an embedded scenario
("arterial"), with the options of `platoonsim run` (docs/usage.md). Bad input raises
InputError with the message the command line prints (file:line where there is one); a run that
breaks an invariant (a gridlock, a collision check) raises InvariantViolation.
"""
from __future__ import annotations

import json
import os
from typing import TYPE_CHECKING, Any, Callable, Dict, List, Optional

if TYPE_CHECKING:
    import numpy as np

from . import _core, _depart
from ._core import InputError, InvariantViolation

__all__ = ["Simulation", "Vehicles", "Result", "InputError", "InvariantViolation", "ROLES", "COLUMNS"]

#: Platoon roles of the ``role`` column (docs/platoons.md): index -> name.
ROLES = ("standalone", "joining", "follower", "leaving")

#: The vehicle columns: the attributes of Vehicles, and the names ``Vehicles.buffer`` takes.
COLUMNS = ("position", "speed", "acceleration", "gap", "length", "lane", "class", "leader", "trip", "active",
            "platoon", "role", "route", "route_pos", "distance", "waiting", "time_loss", "max_speed", "speed_factor",
           "depart_step", "removed", "standing")


class Vehicles:
    """The vehicle table of a running simulation, one slot per inserted vehicle.

    Every attribute is a read-only numpy array over the engine's own memory (no copy), indexed
    by slot: ``position`` (m from the start of the lane), ``speed`` (m/s), ``acceleration``
    (m/s^2, applied during the last step), ``gap`` (m to the leader's tail, inf: none),
    ``length`` (m), ``lane`` (index into Simulation.lane_ids), ``class_`` (index into
    Simulation.class_names), ``leader`` (slot, -1: none), ``trip`` (demand index, -1: placed at
    t = 0), ``active`` (bool: in the network now; slots of vehicles that left stay, inactive),
    ``platoon`` (platoon id, -1: none) and ``role`` (index into ROLES).

    The arrays are valid until the next step: a step may insert vehicles, which can move the
    columns. Copy what you keep (``np.array(sim.vehicles.speed)``).

    ``buffer(name)`` gives the same column as a read-only memoryview, without numpy (its import
    alone takes about 0.2 s): ``buffer("speed")[k]`` is a Python float.
    """

    def __init__(self, sim: "_core.Simulation", owner: "Simulation") -> None:
        self._sim = sim
        self._owner = owner
        self._views: Dict[str, Any] = {}
        self._slots = -1

    def __len__(self) -> int:
        return self._sim.slot_count

    def buffer(self, name: str) -> memoryview:
        """Column ``name`` (one of COLUMNS) as a read-only memoryview over the engine's memory."""
        return self._sim._column(name)

    def _get(self, name: str) -> "np.ndarray":
        # a column moves only when a vehicle is added (the slot count grows): until then the
        # view made last is still over the engine's memory
        n = self._sim.slot_count
        if n != self._slots:
            self._views.clear()
            self._slots = n
        view = self._views.get(name)
        if view is None:
            import numpy as np
            view = self._views[name] = np.asarray(self._sim._column(name))
            if name == "active":
                view = self._views[name] = view.view(np.bool_)
        return view

    position = property(lambda self: self._get("position"))
    speed = property(lambda self: self._get("speed"))
    acceleration = property(lambda self: self._get("acceleration"))
    gap = property(lambda self: self._get("gap"))
    length = property(lambda self: self._get("length"))
    lane = property(lambda self: self._get("lane"))
    class_ = property(lambda self: self._get("class"))
    leader = property(lambda self: self._get("leader"))
    trip = property(lambda self: self._get("trip"))
    platoon = property(lambda self: self._get("platoon"))
    role = property(lambda self: self._get("role"))

    @property
    def active(self) -> "np.ndarray":
        return self._get("active")

    def ids(self) -> List[str]:
        """The ids of the vehicles in the network now (SUMO: the input's ids; else trip indexes)."""
        return self._owner._vids.names(self._sim._active_slots())


class _Tables:
    """The scenario's names and their indexes (lanes, links, routes, classes, signals, detectors),
    read from the core once; routes added while the run goes are appended."""

    def __init__(self, core: "_core.Simulation") -> None:
        def index(ids):
            return {name: k for k, name in enumerate(ids)}
        self.lane_ids: List[str] = core.lane_ids
        self.lane_index = index(self.lane_ids)
        self.lane_table = core._lane_table  # per lane: (link, index on it, length, speed limit)
        self.link_ids: List[str] = core.link_ids
        self.link_index = index(self.link_ids)
        self.link_lanes: List[List[int]] = [[] for _ in self.link_ids]
        for k, row in enumerate(self.lane_table):
            self.link_lanes[row[0]].append(k)
        self.route_ids: List[str] = core.route_ids
        self.route_index = index(self.route_ids)
        self.class_table = core._class_table  # per class: (name, length, v_max, a_max, b, b_max, g_min, tau)
        self.class_names: List[str] = [row[0] for row in self.class_table]
        self.class_index = index(self.class_names)
        self.signal_ids: List[str] = core.signal_ids
        self.signal_index = index(self.signal_ids)
        self.detector_ids: List[str] = core.detector_ids
        self.detector_index = index(self.detector_ids)

    def add_route(self, route_id: str) -> None:
        self.route_index[route_id] = len(self.route_ids)
        self.route_ids.append(route_id)


class _VehicleIds:
    """Vehicle ids by slot and slots by id, extended as vehicles enter (slots are never reused)."""

    def __init__(self, core: "_core.Simulation") -> None:
        self._core = core
        self.by_slot: List[str] = []
        self.slot: Dict[str, int] = {}

    def update(self) -> List[str]:
        """The ids of the slots added since the last call."""
        first, n = len(self.by_slot), self._core.slot_count
        new = [self._core.vehicle_id(k) for k in range(first, n)]
        for k, name in enumerate(new, start=first):
            self.slot[name] = k
        self.by_slot.extend(new)
        return new

    def names(self, slots) -> List[str]:
        if len(self.by_slot) < self._core.slot_count:
            self.update()
        ids = self.by_slot
        return [ids[k] for k in slots]


class Result:
    """A finished run: ``summary`` is summary.json as a dict (docs/outputs.md); ``trips`` one dict per
    arrived trip with SUMO's tripinfo meanings (id, class, depart, arrival, duration, route_length,
    time_loss, waiting, ...), made when first read."""

    def __init__(self, summary: Dict[str, Any], trips: Callable[[], List[Dict[str, Any]]]) -> None:
        self.summary = summary
        self._make_trips = trips
        self._trips: Optional[List[Dict[str, Any]]] = None

    @property
    def trips(self) -> List[Dict[str, Any]]:
        if self._trips is None:
            self._trips = self._make_trips()
        return self._trips

    def __repr__(self) -> str:
        return f"Result(arrived={self.summary.get('arrived')}, trip_means={self.summary.get('trip_means')})"


class Simulation:
    """One run of a scenario, stepped from Python.

    Args:
        path: a scenario file (TOML), a SUMO configuration (.sumocfg) or an embedded scenario name.
        classes: a class file (TOML, docs/classes.md) applied over the defaults and the preset.
        share: percent of equipped vehicles, 0-100 (default: the scenario's).
        equipped: the equipped class or mix: "acc", "cacc", "acc=1,cacc=1".
        platoons: platoon management on or off (default: the scenario's).
        seed: demand seed, a whole number in [0, 2^53] (default: the scenario's).
        end: end of the run, s (default: the scenario's or configuration's end).
        step_length: s; TOML scenarios [0.001, 1], SUMO configurations [0.001, 10].
        out: folder for the outputs of `platoonsim run` (trips.csv, tripinfo.xml, summary.json,
            ...), written when the simulation closes.
        fcd: also write out/fcd.xml (SUMO's FCD), out/fcd.npz (columns: ``read_fcd``) and
            out/network.json, every ``fcd_period`` s (docs/outputs.md).
        keep_other_files: write into an ``out`` folder that holds files platoonsim did not
            write (they are kept); else such a folder is refused.
        threads: threads of the step and of routing a SUMO file's trips, 1-1024 (default: all
            cores); the results are the same for any number (docs/engine.md, "Threads").

    Raises:
        InputError: a bad file, name or option, with the command line's message.
    """

    def __init__(self, path: str | os.PathLike, *, classes: Optional[str | os.PathLike] = None,
                 share: Optional[float] = None, equipped: Optional[str] = None, platoons: Optional[bool] = None,
                 seed: Optional[int] = None, end: Optional[float] = None, step_length: Optional[float] = None,
                 out: Optional[str | os.PathLike] = None, fcd: bool = False, fcd_period: float = 1.0,
                 keep_other_files: bool = False, threads: Optional[int] = None) -> None:
        o = _core.Options()
        o.classes = None if classes is None else os.fspath(classes)
        o.share = share
        o.equipped = equipped
        o.platoons = platoons
        o.seed = seed
        o.end = end
        o.step_length = step_length
        o.out = None if out is None else os.fspath(out)
        o.fcd = fcd
        o.fcd_period = fcd_period
        o.keep_other_files = keep_other_files
        o.threads = threads
        self._sim = _core.Simulation(os.fspath(path), o)
        self._result: Optional[Result] = None
        self._vids = _VehicleIds(self._sim)
        self._table: Optional[_Tables] = None
        self.vehicles = Vehicles(self._sim, self)

    @property
    def _tables(self) -> _Tables:
        if self._table is None:
            self._table = _Tables(self._sim)
        return self._table

    def _names(self, slots) -> List[str]:
        return self._vids.names(slots)

    # -- stepping -------------------------------------------------------------------------
    def step(self, n: int = 1) -> int:
        """Advance n steps, or fewer if the run ends first; returns the steps done."""
        return self._sim.step(n)

    def run(self, until: Optional[float] = None) -> "Simulation":
        """Step until simulated time ``until`` (s), or to the end of the run when None."""
        self._sim.run_until(until)
        return self

    @property
    def time(self) -> float:
        """Simulated time, s."""
        return self._sim.time

    @property
    def step_count(self) -> int:
        return self._sim.step_count

    @property
    def step_length(self) -> float:
        """The step length, s."""
        return self._sim.dt

    @property
    def done(self) -> bool:
        """True once the end is reached, or every vehicle has arrived (scenarios that stop then)."""
        return self._sim.done

    # -- what is in the network -----------------------------------------------------------
    @property
    def counts(self) -> Dict[str, int]:
        """inserted, arrived, in_network, waiting (due, no room to enter), not_yet_due, collisions, teleports."""
        return self._sim.counts

    @property
    def lane_ids(self) -> List[str]:
        return list(self._tables.lane_ids)

    @property
    def class_names(self) -> List[str]:
        return list(self._tables.class_names)

    @property
    def signal_ids(self) -> List[str]:
        return list(self._tables.signal_ids)

    def _signal_index(self, signal_id: str) -> int:
        t = self._tables
        k = t.signal_index.get(signal_id)
        if k is None:
            ids = t.signal_ids
            raise InputError(f"no signal '{signal_id}'; the scenario has {len(ids)}" +
                             (f", e.g. '{ids[0]}'" if ids else ""))
        return k

    def signal(self, signal_id: str) -> Dict[str, Any]:
        """A signal's phase index and state string now (one SUMO state character per link index)."""
        phase, state = self._sim._signal(self._signal_index(signal_id))
        return {"phase": phase, "state": state}

    def set_signal_phase(self, signal_id: str, phase: int, duration: Optional[float] = None) -> None:
        """Show phase ``phase`` of the signal's program from now, for ``duration`` s (default: the
        phase's own duration, an actuated phase's minimum), then run its phases in order from
        there, as SUMO's trafficlight.setPhase and setPhaseDuration do."""
        self._sim._set_signal_phase(self._signal_index(signal_id), int(phase),
                                    -1.0 if duration is None else float(duration))

    @property
    def detector_ids(self) -> List[str]:
        """The point detectors of the scenario (a signal's own detectors are not listed)."""
        return list(self._tables.detector_ids)

    def detector(self, detector_id: str) -> Dict[str, Any]:
        """What a point detector saw in the last step, with SUMO's induction-loop meanings:
        ``vehicles`` (on it at some time during the step: fronts that crossed, bodies over it,
        tails that left), their ``ids`` and ``mean_speed`` (m/s; -1 when none), ``occupancy`` (%
        of the step it was covered) and ``crossed`` (fronts that crossed it: summed over a run,
        the rows of detectors.csv)."""
        k = self._tables.detector_index.get(str(detector_id))
        if k is None:
            raise InputError(f"no detector '{detector_id}'")
        slots, speed, occupancy, crossed = self._sim._detector_last_step(k)
        return {"vehicles": len(slots), "ids": self._names(slots), "mean_speed": speed,
                "occupancy": occupancy, "crossed": crossed}

    def _lanes_reading(self, lanes: List[int]) -> Dict[str, Any]:
        n, speed, halting, occupancy, slots = self._sim._lanes_last_step(lanes)
        return {"vehicles": n, "ids": self._names(slots), "mean_speed": speed,
                "halting": halting, "occupancy": occupancy}

    def lane(self, lane_id: str) -> Dict[str, Any]:
        """A lane now, with SUMO's lane last-step meanings: ``vehicles`` on it and their ``ids``,
        ``mean_speed`` (m/s; the speed limit when empty), ``halting`` (below 0.1 m/s) and
        ``occupancy`` (% of its length under vehicle bodies)."""
        k = self._tables.lane_index.get(lane_id)
        if k is None:
            raise InputError(f"no lane '{lane_id}'")
        return self._lanes_reading([k])

    def link(self, link_id: str) -> Dict[str, Any]:
        """A link (SUMO: an edge) now, over all its lanes, as lane() reads one."""
        k = self._tables.link_index.get(link_id)
        if k is None:
            raise InputError(f"no link '{link_id}'")
        return self._lanes_reading(self._tables.link_lanes[k])

    @property
    def link_ids(self) -> List[str]:
        """The links (SUMO: edges, junction-internal ones included)."""
        return list(self._tables.link_ids)

    def positions(self) -> "np.ndarray":
        """x, y (m) and angle (degrees clockwise from north, as SUMO's) of every slot, an (n, 3)
        copy; NaN for vehicles not in the network, and on lanes without a shape (scenario files)."""
        return self._sim._poses()

    # -- control (docs/python.md, "Control") ------------------------------------------------
    def _slot(self, vehicle_id: str) -> int:
        vehicle_id = str(vehicle_id)
        vids = self._vids
        k = vids.slot.get(vehicle_id)
        if k is None and len(vids.by_slot) < self._sim.slot_count:
            vids.update()
            k = vids.slot.get(vehicle_id)
        if k is None:
            raise InputError(f"no vehicle '{vehicle_id}' has entered the network")
        return k

    def _link_indexes(self, what: str, links: List[str]) -> List[int]:
        index = self._tables.link_index
        missing = [l for l in links if l not in index]
        if missing or not links:
            raise InputError(f"{what}: " + (f"no link '{missing[0]}'" if missing else "no links"))
        return [index[l] for l in links]

    def _class_index(self, what: str, vehicle_class: str) -> int:
        k = self._tables.class_index.get(vehicle_class)
        if k is None:
            raise InputError(f"{what}: no class '{vehicle_class}'; the classes are " +
                             ", ".join(self._tables.class_names))
        return k

    def set_speed(self, vehicle_id: str, speed: float) -> None:
        """Drive the vehicle at ``speed`` m/s from the next step, within its class's acceleration
        and comfortable deceleration and the safe bound (SUMO's setSpeed); a negative speed gives
        it back to its model."""
        self._sim._set_speed(self._slot(vehicle_id), float(speed))

    def slow_down(self, vehicle_id: str, speed: float, duration: float) -> None:
        """Change its speed linearly to ``speed`` over ``duration`` s, then its model drives again
        (SUMO's slowDown)."""
        self._sim._slow_down(self._slot(vehicle_id), float(speed), float(duration))

    def set_max_speed(self, vehicle_id: str, speed: float) -> None:
        """Cap its desired speed at ``speed`` m/s (SUMO's setMaxSpeed); its model drives to it."""
        self._sim._set_max_speed(self._slot(vehicle_id), float(speed))

    def change_lane(self, vehicle_id: str, lane_index: int, duration: float) -> None:
        """Move to lane ``lane_index`` (0 = rightmost) of each link when it is safe, and keep to it
        for ``duration`` s (SUMO's changeLane)."""
        self._sim._change_lane(self._slot(vehicle_id), int(lane_index), float(duration))

    def add_vehicle(self, vehicle_id: str, route: str, vehicle_class: str, *, depart: Optional[float] = None,
                    lane: "str | int" = "best", position: "str | float" = "base", speed: "str | float" = "max") -> None:
        """Add a vehicle of class ``vehicle_class`` on route ``route`` (an id of route_ids) that
        enters at ``depart`` s (default: now), or later while its entry is occupied, as a demand
        vehicle does; ``lane``, ``position`` and ``speed`` take SUMO's departLane, departPos and
        departSpeed values (docs/sumo.md, "Departures"). Its trip is in the result."""
        r = self._tables.route_index.get(route)
        if r is None:
            raise InputError(f"add_vehicle '{vehicle_id}': no route '{route}'")
        cls = self._class_index(f"add_vehicle '{vehicle_id}'", vehicle_class)
        self._sim._add_vehicle(str(vehicle_id), r, cls,
                               -1.0 if depart is None else float(depart), *_depart.lane(lane),
                               *_depart.position(position), *_depart.speed(speed))

    def add_route(self, route_id: str, links: List[str]) -> None:
        """A route over ``links`` (ids of link_ids, not junction-internal ones) for add_vehicle."""
        if route_id in self._tables.route_index:
            raise InputError(f"add_route: route '{route_id}' exists already")
        self._add_route(str(route_id), self._link_indexes(f"add_route '{route_id}'", links))

    def _add_route(self, route_id: str, links: List[int]) -> int:
        r = self._sim._add_route(route_id, links)
        self._tables.add_route(route_id)
        return r

    @property
    def route_ids(self) -> List[str]:
        return list(self._tables.route_ids)

    def set_route(self, vehicle_id: str, links: List[str]) -> None:
        """Give the vehicle a new route over ``links`` (link ids), the first being the link it is
        on (SUMO's setRoute). Not inside a junction, nor with stops ahead."""
        k = self._slot(vehicle_id)
        indexes = self._link_indexes(f"set_route '{vehicle_id}'", links)
        name = f"!{vehicle_id}#{len(self._tables.route_ids)}"
        self._sim._set_route(k, self._add_route(name, indexes))

    def change_target(self, vehicle_id: str, link: str) -> None:
        """Route the vehicle by the fastest way from the link it is on to ``link`` (SUMO's changeTarget)."""
        k = self._slot(vehicle_id)
        t = self._tables
        target = t.link_index.get(link)
        if target is None:
            raise InputError(f"change_target '{vehicle_id}': no link '{link}'")
        ids = t.link_ids
        here = t.lane_table[int(self._sim._column("lane")[k])][0]
        path = self._sim._shortest_links(here, target)
        if not path:
            raise InputError(f"change_target '{vehicle_id}': '{link}' cannot be reached from '{ids[here]}'")
        self.set_route(vehicle_id, [ids[l] for l in path])

    def set_class(self, vehicle_id: str, vehicle_class: str) -> None:
        """Change the vehicle's class (its model, length and platoon role) from the next step (SUMO's setType)."""
        cls = self._class_index(f"set_class '{vehicle_id}'", vehicle_class)
        self._sim._set_class(self._slot(vehicle_id), cls)

    def platoon_leave(self, vehicle_id: str, hold: float = 0.0) -> None:
        """The vehicle leaves its platoon now (those behind it form their own) and starts no join
        for ``hold`` s (docs/platoons.md)."""
        self._sim._platoon_leave(self._slot(vehicle_id), float(hold))

    def platoon_join(self, vehicle_id: str) -> None:
        """End a hold of platoon_leave: the vehicle joins the platoon ahead when the join rules allow."""
        self._sim._platoon_join(self._slot(vehicle_id))

    def platoons(self, min_size: int = 1) -> Dict[int, List[str]]:
        """The platoons of at least ``min_size`` members now (every cooperative vehicle is in one,
        if only of itself): platoon id -> member ids, the leader first."""
        names = self._vids.names
        return {p: names(slots) for p, slots in self._sim._platoons(max(1, int(min_size)))}

    def platoon_sizes(self, min_size: int = 1) -> Dict[int, int]:
        """Platoon id -> members, of the platoons of at least ``min_size`` members."""
        return {p: len(slots) for p, slots in self._sim._platoons(max(1, int(min_size)))}

    def remove(self, vehicle_id: str) -> None:
        """Take the vehicle out of the network now; it has no trip record (counts["removed"])."""
        self._sim._remove(self._slot(vehicle_id))

    def vehicle(self, vehicle_id: str) -> Dict[str, Any]:
        """One vehicle's state by id: lane, position, speed, acceleration, gap, leader, class, platoon, role."""
        k = self._slot(str(vehicle_id))
        col = self._sim._column
        leader = int(col("leader")[k])
        return {
            "id": str(vehicle_id),
            "active": bool(col("active")[k]),
            "lane": self._tables.lane_ids[int(col("lane")[k])],
            "position": float(col("position")[k]),
            "speed": float(col("speed")[k]),
            "acceleration": float(col("acceleration")[k]),
            "gap": float(col("gap")[k]),
            "leader": self._names([leader])[0] if leader >= 0 else None,
            "class": self._tables.class_names[int(col("class")[k])],
            "platoon": int(col("platoon")[k]),
            "role": ROLES[int(col("role")[k])],
        }

    @property
    def warnings(self) -> str:
        """What reading the scenario warned about (SUMO: also in out/warnings.txt)."""
        return self._sim.warnings

    # -- the end --------------------------------------------------------------------------
    def close(self) -> Result:
        """Finish the run (final checks, trip statistics, the output folder) and return its result.

        Further calls return the same result; stepping a closed simulation raises InputError.
        """
        if self._result is None:
            self._result = Result(json.loads(self._sim.close()), self._sim._trips)
        return self._result

    @property
    def result(self) -> Result:
        """The result; closes the simulation if it is still open."""
        return self.close()

    def __enter__(self) -> "Simulation":
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        if exc_type is None:
            self.close()
