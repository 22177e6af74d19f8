"""SUMO's TraCI Python API on platoonsim (docs/python.md, "TraCI"): a control script written for
SUMO runs with one change, ``import platoonsim.traci as traci``.

    import platoonsim.traci as traci
    traci.start(["sumo", "-c", "cross.sumocfg", "--tripinfo-output", "tripinfo.xml"])
    while traci.simulation.getMinExpectedNumber() > 0:
        traci.simulationStep()
        if traci.inductionloop.getLastStepVehicleNumber("0") > 0:
            traci.trafficlight.setPhase("0", 3)
    traci.close()

The simulation runs in this process (no socket, no SUMO binary): the binary named in the
command is ignored, and SUMO's options are read as docs/python.md lists. A function, option or
variable that is not supported raises TraCIException naming it.
"""
from __future__ import annotations

from typing import Dict, List, Optional

from . import constants
from ._connection import Connection, FatalTraCIError, NotSupported, TraCIException
from ._domains import (EdgeDomain, InductionLoopDomain, LaneDomain, RouteDomain, SimulationDomain,
                       TrafficLightDomain, VehicleDomain, VehicleTypeDomain)

__all__ = ["start", "load", "close", "simulationStep", "switch", "getLabel", "getVersion", "isLoaded",
           "TraCIException", "FatalTraCIError", "constants", "simulation", "vehicle", "trafficlight",
           "inductionloop", "lane", "edge", "route", "vehicletype"]

simulation = SimulationDomain()
vehicle = VehicleDomain()
trafficlight = TrafficLightDomain()
inductionloop = InductionLoopDomain()
lane = LaneDomain()
edge = EdgeDomain()
route = RouteDomain()
vehicletype = VehicleTypeDomain()
_DOMAINS = (simulation, vehicle, trafficlight, inductionloop, lane, edge, route, vehicletype)

_connections: Dict[str, Connection] = {}
_label: Optional[str] = None


def _bind(label: Optional[str]) -> None:
    global _label
    _label = label
    c = _connections.get(label) if label is not None else None
    for d in _DOMAINS:
        d._c = c


def start(cmd: List[str], port=None, numRetries=None, label: str = "default", verbose: bool = False,
          traceFile=None, traceGetters: bool = True, stdout=None, doSwitch: bool = True):
    """Load the scenario SUMO's command line ``cmd`` names and make it current under ``label``.
    Returns (TraCI version, "platoonsim") as SUMO's start returns its version."""
    if label in _connections:
        raise TraCIException(f"connection '{label}' is already active")
    _connections[label] = Connection(cmd)
    if doSwitch:
        _bind(label)
    return getVersion()


def load(args: List[str]) -> None:
    """Restart the current connection with SUMO's options ``args`` (no binary, as SUMO's load)."""
    label = _label if _label is not None else "default"
    old = _connections.pop(label, None)
    if old is not None:
        old.close()
    _connections[label] = Connection(["sumo"] + [str(a) for a in args])
    _bind(label)


def _current() -> Connection:
    c = _connections.get(_label) if _label is not None else None
    if c is None:
        raise FatalTraCIError("not connected: call traci.start first")
    return c


def simulationStep(step: float = 0.0) -> None:
    """One step; with ``step`` > 0, steps until the simulation time reaches ``step`` s."""
    _current().step(float(step))


def close(wait: bool = True) -> None:
    """End the run: the outputs asked for (--tripinfo-output, --fcd-output) are written."""
    global _label
    label = _label
    c = _current()
    del _connections[label]
    _bind(None)
    c.close()


def switch(label: str) -> None:
    if label not in _connections:
        raise TraCIException(f"connection '{label}' is not known")
    _bind(label)


def getLabel() -> str:
    return _label if _label is not None else ""


def getConnection(label: str = "default"):
    if label not in _connections:
        raise TraCIException(f"connection '{label}' is not known")
    return _connections[label]


def isLoaded() -> bool:
    return _label is not None and _label in _connections


def getVersion():
    return (constants.TRACI_VERSION, "platoonsim")


def __getattr__(name: str):
    if name.startswith("__"):
        raise AttributeError(name)
    raise NotSupported(f"traci.{name} is not supported by platoonsim.traci (docs/python.md lists what is)")
