"""The TraCI domains platoonsim.traci serves (docs/python.md, "TraCI"), with SUMO's function
names, arguments, units and return types. A function of SUMO's API that is not here raises
TraCIException naming it. Values are those after the last step, as SUMO's are."""
from __future__ import annotations

import math
from typing import Callable, Dict, Optional, Tuple

from .. import InputError, _depart
from . import constants as tc
from ._connection import Connection, FatalTraCIError, NotSupported, TraCIException


class Domain:
    """One TraCI domain of the current connection (set by traci.start and traci.switch)."""

    _name = ""
    _default_vars: Tuple[int, ...] = ()

    def __init__(self) -> None:
        self._c: Optional[Connection] = None

    @property
    def _conn(self) -> Connection:
        c = self._c
        if c is None or c.closed:
            raise FatalTraCIError("not connected: call traci.start first")
        return c

    def __getattr__(self, name: str):
        if name.startswith("_"):
            raise AttributeError(name)
        raise NotSupported(f"traci.{self._name}.{name} is not supported by platoonsim.traci "
                             "(docs/python.md lists the functions it has)")

    # -- every domain --------------------------------------------------------------------------
    def getIDList(self):
        return tuple(self._ids())

    def getIDCount(self) -> int:
        return len(self._ids())

    def _ids(self):
        raise NotImplementedError

    def _check(self, obj_id: str) -> None:
        pass

    # -- subscriptions: evaluated on the state after the last step, when asked ------------------
    def _getters(self) -> Dict[int, Callable]:
        return {}

    def subscribe(self, objectID: str, varIDs=None, begin=None, end=None, parameters=None) -> None:
        if parameters:
            raise TraCIException(f"traci.{self._name}.subscribe with parameters is not supported")
        self._check(objectID)
        getters = self._getters()
        ids = tuple(self._default_vars if varIDs is None else varIDs)
        for v in ids:
            if v not in getters:
                raise TraCIException(f"traci.{self._name}.subscribe: variable 0x{v:02x} is not supported "
                                     "(docs/python.md lists the variables)")
        self._conn.subscriptions.setdefault(self._name, {})[objectID] = ids

    def unsubscribe(self, objectID: str) -> None:
        self._conn.subscriptions.get(self._name, {}).pop(objectID, None)

    def getSubscriptionResults(self, objectID: str):
        ids = self._conn.subscriptions.get(self._name, {}).get(objectID)
        if ids is None:
            return {}
        getters = self._getters()
        return {v: getters[v](objectID) for v in ids}

    def getAllSubscriptionResults(self):
        return {o: self.getSubscriptionResults(o) for o in list(self._conn.subscriptions.get(self._name, {}))}


class SimulationDomain(Domain):
    _name = "simulation"
    _default_vars = (tc.VAR_DEPARTED_VEHICLES_IDS,)

    def _ids(self):
        return ()

    def subscribe(self, varIDs=(tc.VAR_DEPARTED_VEHICLES_IDS,), begin=None, end=None, parameters=None) -> None:
        super().subscribe("", varIDs, begin, end, parameters)

    def getSubscriptionResults(self, objectID: str = ""):
        return super().getSubscriptionResults("")

    def _getters(self):
        return {tc.VAR_TIME: lambda _: self.getTime(), tc.VAR_DELTA_T: lambda _: self.getDeltaT(),
                tc.VAR_DEPARTED_VEHICLES_IDS: lambda _: self.getDepartedIDList(),
                tc.VAR_DEPARTED_VEHICLES_NUMBER: lambda _: self.getDepartedNumber(),
                tc.VAR_ARRIVED_VEHICLES_IDS: lambda _: self.getArrivedIDList(),
                tc.VAR_ARRIVED_VEHICLES_NUMBER: lambda _: self.getArrivedNumber(),
                tc.VAR_MIN_EXPECTED_VEHICLES: lambda _: self.getMinExpectedNumber(),
                tc.VAR_COLLIDING_VEHICLES_NUMBER: lambda _: self.getCollidingVehiclesNumber()}

    def getTime(self) -> float:
        return self._conn.core.time

    def getCurrentTime(self) -> int:
        """ms, as SUMO's (deprecated) getCurrentTime."""
        return int(round(self._conn.core.time * 1000.0))

    def getDeltaT(self) -> float:
        return self._conn.core.dt

    def getEndTime(self) -> float:
        return self._conn.opts.end if self._conn.opts.end is not None else -1.0

    def getMinExpectedNumber(self) -> int:
        """Vehicles in the network plus those still to enter (SUMO's meaning)."""
        c = self._conn
        if c.sim.done:
            return 0
        n = c.sim.counts
        return n["in_network"] + n["waiting"] + n["not_yet_due"]

    def getDepartedIDList(self):
        return tuple(self._conn.departed)

    def getDepartedNumber(self) -> int:
        return len(self._conn.departed)

    def getArrivedIDList(self):
        return tuple(self._conn.arrived)

    def getArrivedNumber(self) -> int:
        return len(self._conn.arrived)

    def getCollidingVehiclesNumber(self) -> int:
        return self._conn.collisions_last_step


class VehicleDomain(Domain):
    _name = "vehicle"
    _default_vars = (tc.VAR_ROAD_ID, tc.VAR_LANEPOSITION)

    def _ids(self):
        return self._conn.active_ids()

    def _check(self, vehID: str) -> None:
        self._conn.slot(vehID)

    def _getters(self):
        return {tc.VAR_SPEED: self.getSpeed, tc.VAR_ACCELERATION: self.getAcceleration,
                tc.VAR_POSITION: self.getPosition, tc.VAR_ANGLE: self.getAngle,
                tc.VAR_LANEPOSITION: self.getLanePosition, tc.VAR_LANE_ID: self.getLaneID,
                tc.VAR_LANE_INDEX: self.getLaneIndex, tc.VAR_ROAD_ID: self.getRoadID,
                tc.VAR_ROUTE_ID: self.getRouteID, tc.VAR_EDGES: self.getRoute, tc.VAR_ROUTE_INDEX: self.getRouteIndex,
                tc.VAR_TYPE: self.getTypeID, tc.VAR_LENGTH: self.getLength, tc.VAR_MAXSPEED: self.getMaxSpeed,
                tc.VAR_ALLOWED_SPEED: self.getAllowedSpeed, tc.VAR_SPEED_FACTOR: self.getSpeedFactor,
                tc.VAR_DISTANCE: self.getDistance, tc.VAR_WAITING_TIME: self.getWaitingTime,
                tc.VAR_TIMELOSS: self.getTimeLoss, tc.VAR_LEADER: self.getLeader}

    # -- getters -------------------------------------------------------------------------------
    def getSpeed(self, vehID: str) -> float:
        c = self._conn
        return c.col("speed")[c.slot(vehID)]

    def getAcceleration(self, vehID: str) -> float:
        c = self._conn
        return float(c.col("acceleration")[c.slot(vehID)])

    def getLanePosition(self, vehID: str) -> float:
        c = self._conn
        return float(c.col("position")[c.slot(vehID)])

    def getPosition(self, vehID: str) -> Tuple[float, float]:
        c = self._conn
        p = c.poses()[c.slot(vehID)]
        if math.isnan(p[0]):
            raise TraCIException(f"vehicle.getPosition('{vehID}'): the lane has no shape (scenario files: "
                                 "use getLanePosition)")
        return (float(p[0]), float(p[1]))

    def getAngle(self, vehID: str) -> float:
        c = self._conn
        a = c.poses()[c.slot(vehID)][2]
        return tc.INVALID_DOUBLE_VALUE if math.isnan(a) else float(a)

    def _lane(self, vehID: str) -> int:
        c = self._conn
        return int(c.col("lane")[c.slot(vehID)])

    def getLaneID(self, vehID: str) -> str:
        return self._conn.lane_ids[self._lane(vehID)]

    def getLaneIndex(self, vehID: str) -> int:
        return self._conn.lane_table[self._lane(vehID)][1]

    def getRoadID(self, vehID: str) -> str:
        c = self._conn
        return c.link_ids[c.lane_table[self._lane(vehID)][0]]

    def _route(self, vehID: str) -> int:
        c = self._conn
        return int(c.col("route")[c.slot(vehID)])

    def getRouteID(self, vehID: str) -> str:
        r = self._route(vehID)
        return self._conn.route_ids[r] if r >= 0 else ""

    def getRoute(self, vehID: str):
        c = self._conn
        r = self._route(vehID)
        return tuple(c.link_ids[l] for l in c.core._route_links(r)) if r >= 0 else ()

    def getRouteIndex(self, vehID: str) -> int:
        c = self._conn
        return int(c.col("route_pos")[c.slot(vehID)])

    def _class(self, vehID: str) -> tuple:
        c = self._conn
        return c.classes[int(c.col("class")[c.slot(vehID)])]

    def getTypeID(self, vehID: str) -> str:
        return self._class(vehID)[0]

    def getLength(self, vehID: str) -> float:
        c = self._conn
        return float(c.col("length")[c.slot(vehID)])

    def getMaxSpeed(self, vehID: str) -> float:
        c = self._conn
        return min(float(c.col("max_speed")[c.slot(vehID)]), self._class(vehID)[2])

    def getSpeedFactor(self, vehID: str) -> float:
        c = self._conn
        return float(c.col("speed_factor")[c.slot(vehID)])

    def getAllowedSpeed(self, vehID: str) -> float:
        """The lane's speed limit for this vehicle (times its speed factor, as SUMO's)."""
        c = self._conn
        return c.lane_table[self._lane(vehID)][3] * self.getSpeedFactor(vehID)

    def getDistance(self, vehID: str) -> float:
        c = self._conn
        return float(c.col("distance")[c.slot(vehID)])

    def getWaitingTime(self, vehID: str) -> float:
        """s it has stood (below 0.1 m/s) since it last drove, as SUMO's getWaitingTime."""
        c = self._conn
        return float(c.col("standing")[c.slot(vehID)]) * c.core.dt

    def getTimeLoss(self, vehID: str) -> float:
        c = self._conn
        return float(c.col("time_loss")[c.slot(vehID)])

    def getLeader(self, vehID: str, dist: float = 0.0):
        """(leader id, gap from this vehicle's front plus its minimal gap to the leader's tail),
        or None, as SUMO's getLeader; only a vehicle is a leader (not a red line)."""
        c = self._conn
        s = c.slot(vehID)
        lead = int(c.col("leader")[s])
        if lead < 0:
            return None
        gap = float(c.col("gap")[s]) - self._class(vehID)[6]
        return (c.slot_ids[lead], gap)

    # -- commands (sim/commands.cpp) -----------------------------------------------------------
    def _command(self, fn, *args) -> None:
        try:
            fn(*args)
        except InputError as e:
            raise TraCIException(str(e)) from None

    def setSpeed(self, vehID: str, speed: float) -> None:
        """Drive at ``speed`` m/s from the next step, within the class's limits and the safe bound;
        -1 gives the vehicle back to its model."""
        c = self._conn
        self._command(c.core._set_speed, c.slot(vehID), float(speed))

    def slowDown(self, vehID: str, speed: float, duration: float) -> None:
        """Change the speed linearly to ``speed`` over ``duration`` s, then the model drives again."""
        c = self._conn
        self._command(c.core._slow_down, c.slot(vehID), float(speed), float(duration))

    def setMaxSpeed(self, vehID: str, speed: float) -> None:
        c = self._conn
        self._command(c.core._set_max_speed, c.slot(vehID), float(speed))

    def changeLane(self, vehID: str, laneIndex: int, duration: float) -> None:
        c = self._conn
        self._command(c.core._change_lane, c.slot(vehID), int(laneIndex), float(duration))

    def add(self, vehID: str, routeID: str, typeID: str = "DEFAULT_VEHTYPE", depart="now", departLane="first",
            departPos="base", departSpeed="0", arrivalLane="current", arrivalPos="max", arrivalSpeed="current",
            fromTaz="", toTaz="", line="", personCapacity=0, personNumber=0) -> None:
        """Add a vehicle (it enters at ``depart``, or later while its entry is occupied). The
        arrival, TAZ, line and person arguments are not supported beyond their defaults."""
        c = self._conn
        extra = {"arrivalLane": (arrivalLane, "current"), "arrivalPos": (arrivalPos, "max"),
                 "arrivalSpeed": (arrivalSpeed, "current"), "fromTaz": (fromTaz, ""), "toTaz": (toTaz, ""),
                 "line": (line, ""), "personCapacity": (personCapacity, 0), "personNumber": (personNumber, 0)}
        for name, (value, default) in extra.items():
            if value != default:
                raise NotSupported(f"traci.vehicle.add: {name}={value!r} is not supported")
        r = c.route_index.get(routeID)
        if r is None:
            raise TraCIException(f"Invalid route '{routeID}' for vehicle '{vehID}'")
        k = c.class_index.get(typeID)
        if k is None:
            raise TraCIException(f"Invalid type '{typeID}' for vehicle '{vehID}'; the types are "
                                 + ", ".join(row[0] for row in c.classes))
        when = -1.0 if str(depart) in ("now", "triggered") or depart is None else float(depart)
        if str(depart) == "triggered":
            raise NotSupported("traci.vehicle.add: depart='triggered' is not supported")
        try:
            c.core._add_vehicle(str(vehID), r, k, when, *_depart.lane(departLane), *_depart.position(departPos),
                                *_depart.speed(departSpeed))
        except InputError as e:
            raise TraCIException(str(e)) from None

    def _api(self):
        return self._conn.sim

    def setRoute(self, vehID: str, edgeList) -> None:
        """A new route; its first edge is the one the vehicle is on."""
        self._conn.slot(vehID)
        edges = [edgeList] if isinstance(edgeList, str) else list(edgeList)
        self._command(self._api().set_route, vehID, edges)

    def setRouteID(self, vehID: str, routeID: str) -> None:
        c = self._conn
        k = c.route_index.get(routeID)
        if k is None:
            raise TraCIException(f"Route '{routeID}' is not known")
        self.setRoute(vehID, [c.link_ids[l] for l in c.core._route_links(k)])

    def changeTarget(self, vehID: str, edgeID: str) -> None:
        """The fastest route from the edge it is on to ``edgeID``."""
        self._conn.slot(vehID)
        self._command(self._api().change_target, vehID, edgeID)

    def setType(self, vehID: str, typeID: str) -> None:
        """A new vehicle type (platoonsim class): model, length and platoon role from the next step."""
        self._conn.slot(vehID)
        self._command(self._api().set_class, vehID, typeID)

    def remove(self, vehID: str, reason: int = tc.REMOVE_VAPORIZED) -> None:
        c = self._conn
        self._command(c.core._remove, c.slot(vehID))
        c.subscriptions.get("vehicle", {}).pop(vehID, None)


class Phase:
    """One phase of a signal program (SUMO's traci.trafficlight.Phase)."""

    def __init__(self, duration: float, state: str, minDur: float = -1.0, maxDur: float = -1.0) -> None:
        self.duration, self.state, self.minDur, self.maxDur = duration, state, minDur, maxDur

    def __repr__(self) -> str:
        return f"Phase(duration={self.duration}, state='{self.state}', minDur={self.minDur}, maxDur={self.maxDur})"


class Logic:
    """A signal program (SUMO's traci.trafficlight.Logic): type 0 static, 3 actuated."""

    def __init__(self, programID: str, type: int, currentPhaseIndex: int, phases=()) -> None:
        self.programID, self.type, self.currentPhaseIndex, self.phases = programID, type, currentPhaseIndex, list(phases)

    def getPhases(self):
        return self.phases

    def __repr__(self) -> str:
        return f"Logic(programID='{self.programID}', type={self.type}, phases={self.phases})"


class TrafficLightDomain(Domain):
    _name = "trafficlight"
    _default_vars = (tc.TL_CURRENT_PHASE,)

    def _ids(self):
        return self._conn.signal_ids

    def _index(self, tlsID: str) -> int:
        k = self._conn.signal_index.get(tlsID)
        if k is None:
            raise TraCIException(f"Traffic light '{tlsID}' is not known")
        return k

    _check = _index

    def _getters(self):
        return {tc.TL_RED_YELLOW_GREEN_STATE: self.getRedYellowGreenState, tc.TL_CURRENT_PHASE: self.getPhase,
                tc.TL_PHASE_DURATION: self.getPhaseDuration, tc.TL_NEXT_SWITCH: self.getNextSwitch,
                tc.TL_CURRENT_PROGRAM: self.getProgram}

    def getRedYellowGreenState(self, tlsID: str) -> str:
        return self._conn.core._signal(self._index(tlsID))[1]

    def getPhase(self, tlsID: str) -> int:
        return int(self._conn.core._signal(self._index(tlsID))[0])

    def getPhaseDuration(self, tlsID: str) -> float:
        """The current phase's duration in the program, s."""
        k = self._index(tlsID)
        phases, _, _ = self._conn.core._signal_timing(k)
        return float(phases[self.getPhase(tlsID)][1])

    def getNextSwitch(self, tlsID: str) -> float:
        """Simulation time (s) of the next phase change (an actuated phase: of its next look)."""
        return float(self._conn.core._signal_timing(self._index(tlsID))[1])

    def getSpentDuration(self, tlsID: str) -> float:
        k = self._index(tlsID)
        phases, nxt, _ = self._conn.core._signal_timing(k)
        return float(phases[self.getPhase(tlsID)][1]) - (nxt - self._conn.core.time)

    def getProgram(self, tlsID: str) -> str:
        self._index(tlsID)
        return "0"

    def setProgram(self, tlsID: str, programID: str) -> None:
        self._index(tlsID)
        if str(programID) != "0":
            raise TraCIException(f"trafficlight.setProgram('{tlsID}', '{programID}'): platoonsim keeps one "
                                 "program per signal, '0'")

    def getAllProgramLogics(self, tlsID: str):
        """The signal's one program ("0") with its phases."""
        k = self._index(tlsID)
        phases, _, actuated = self._conn.core._signal_timing(k)
        return (Logic("0", 3 if actuated else 0, self.getPhase(tlsID),
                      [Phase(d, s, mn, mx) for s, d, mn, mx in phases]),)

    getCompleteRedYellowGreenDefinition = getAllProgramLogics

    def getControlledLinks(self, tlsID: str):
        """Per link index, the list of (incoming lane, outgoing lane, junction lane) it controls."""
        c = self._conn
        rows = c.core._signal_links(self._index(tlsID))
        n = 1 + max((r[0] for r in rows), default=-1)
        links = [[] for _ in range(n)]
        for idx, fr, to, via in rows:
            links[idx].append((c.lane_ids[fr], c.lane_ids[to], c.lane_ids[via] if via >= 0 else ""))
        return links

    def getControlledLanes(self, tlsID: str):
        return tuple(l[0][0] for l in self.getControlledLinks(tlsID) if l)

    def setPhase(self, tlsID: str, index: int) -> None:
        """Show phase ``index`` from now for its duration (an actuated phase: its minimum)."""
        k = self._index(tlsID)
        try:
            self._conn.core._set_signal_phase(k, int(index), -1.0)
        except InputError as e:
            raise TraCIException(str(e)) from None

    def setPhaseDuration(self, tlsID: str, phaseDuration: float) -> None:
        """The current phase lasts ``phaseDuration`` s more from now."""
        k = self._index(tlsID)
        try:
            self._conn.core._set_signal_phase(k, self.getPhase(tlsID), float(phaseDuration))
        except InputError as e:
            raise TraCIException(str(e)) from None


class InductionLoopDomain(Domain):
    _name = "inductionloop"
    _default_vars = (tc.LAST_STEP_VEHICLE_NUMBER,)

    def _ids(self):
        return self._conn.detector_ids

    def _read(self, loopID: str):
        c = self._conn
        k = c.detector_index.get(loopID)
        if k is None:
            raise TraCIException(f"Induction loop '{loopID}' is not known")
        return c.core._detector_last_step(k)

    _check = _read

    def _getters(self):
        return {tc.LAST_STEP_VEHICLE_NUMBER: self.getLastStepVehicleNumber,
                tc.LAST_STEP_MEAN_SPEED: self.getLastStepMeanSpeed,
                tc.LAST_STEP_VEHICLE_ID_LIST: self.getLastStepVehicleIDs,
                tc.LAST_STEP_OCCUPANCY: self.getLastStepOccupancy}

    def getLastStepVehicleNumber(self, loopID: str) -> int:
        return len(self._read(loopID)[0])

    def getLastStepMeanSpeed(self, loopID: str) -> float:
        return float(self._read(loopID)[1])

    def getLastStepVehicleIDs(self, loopID: str):
        c = self._conn
        return tuple(c.slot_ids[k] for k in self._read(loopID)[0])

    def getLastStepOccupancy(self, loopID: str) -> float:
        return float(self._read(loopID)[2])


class _LanesDomain(Domain):
    """lane and edge: a set of lanes' vehicles after the last step."""

    _default_vars = (tc.LAST_STEP_VEHICLE_NUMBER,)

    def _lanes(self, obj_id: str):
        raise NotImplementedError

    _check = lambda self, obj_id: self._lanes(obj_id)

    def _read(self, obj_id: str):
        return self._conn.core._lanes_last_step(self._lanes(obj_id))

    def _getters(self):
        return {tc.LAST_STEP_VEHICLE_NUMBER: self.getLastStepVehicleNumber,
                tc.LAST_STEP_MEAN_SPEED: self.getLastStepMeanSpeed,
                tc.LAST_STEP_VEHICLE_HALTING_NUMBER: self.getLastStepHaltingNumber,
                tc.LAST_STEP_OCCUPANCY: self.getLastStepOccupancy,
                tc.LAST_STEP_VEHICLE_ID_LIST: self.getLastStepVehicleIDs}

    def getLastStepVehicleNumber(self, obj_id: str) -> int:
        return int(self._read(obj_id)[0])

    def getLastStepMeanSpeed(self, obj_id: str) -> float:
        return float(self._read(obj_id)[1])

    def getLastStepHaltingNumber(self, obj_id: str) -> int:
        return int(self._read(obj_id)[2])

    def getLastStepOccupancy(self, obj_id: str) -> float:
        """% of the length covered by vehicle bodies."""
        return float(self._read(obj_id)[3])

    def getLastStepVehicleIDs(self, obj_id: str):
        c = self._conn
        return tuple(c.slot_ids[k] for k in self._read(obj_id)[4])


class LaneDomain(_LanesDomain):
    _name = "lane"

    def _ids(self):
        return self._conn.lane_ids

    def _lane(self, laneID: str) -> int:
        k = self._conn.lane_index.get(laneID)
        if k is None:
            raise TraCIException(f"Lane '{laneID}' is not known")
        return k

    def _lanes(self, laneID: str):
        return [self._lane(laneID)]

    def getLength(self, laneID: str) -> float:
        return float(self._conn.lane_table[self._lane(laneID)][2])

    def getMaxSpeed(self, laneID: str) -> float:
        return float(self._conn.lane_table[self._lane(laneID)][3])

    def getEdgeID(self, laneID: str) -> str:
        c = self._conn
        return c.link_ids[c.lane_table[self._lane(laneID)][0]]


class EdgeDomain(_LanesDomain):
    _name = "edge"

    def _ids(self):
        return self._conn.link_ids

    def _lanes(self, edgeID: str):
        k = self._conn.link_index.get(edgeID)
        if k is None:
            raise TraCIException(f"Edge '{edgeID}' is not known")
        return self._conn.link_lanes[k]

    def getLaneNumber(self, edgeID: str) -> int:
        return len(self._lanes(edgeID))


class RouteDomain(Domain):
    _name = "route"

    def _ids(self):
        return self._conn.route_ids

    def add(self, routeID: str, edges) -> None:
        c = self._conn
        if routeID in c.route_index:
            raise TraCIException(f"Could not add route '{routeID}': it exists already")
        unknown = [e for e in edges if e not in c.link_index]
        if unknown:
            raise TraCIException(f"Could not add route '{routeID}': edge '{unknown[0]}' is not known")
        try:
            c.sim.add_route(str(routeID), list(edges))
        except InputError as e:
            raise TraCIException(str(e)) from None

    def getEdges(self, routeID: str):
        c = self._conn
        k = c.route_index.get(routeID)
        if k is None:
            raise TraCIException(f"Route '{routeID}' is not known")
        return tuple(c.link_ids[l] for l in c.core._route_links(k))


class VehicleTypeDomain(Domain):
    _name = "vehicletype"

    def _ids(self):
        return [row[0] for row in self._conn.classes]

    def _row(self, typeID: str) -> tuple:
        c = self._conn
        k = c.class_index.get(typeID)
        if k is None:
            raise TraCIException(f"Vehicle type '{typeID}' is not known")
        return c.classes[k]

    def getLength(self, typeID: str) -> float:
        return float(self._row(typeID)[1])

    def getMaxSpeed(self, typeID: str) -> float:
        return float(self._row(typeID)[2])

    def getAccel(self, typeID: str) -> float:
        return float(self._row(typeID)[3])

    def getDecel(self, typeID: str) -> float:
        return float(self._row(typeID)[4])

    def getEmergencyDecel(self, typeID: str) -> float:
        return float(self._row(typeID)[5])

    def getMinGap(self, typeID: str) -> float:
        return float(self._row(typeID)[6])

    def getTau(self, typeID: str) -> float:
        return float(self._row(typeID)[7])

