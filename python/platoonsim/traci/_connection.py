"""One running simulation behind platoonsim.traci: the platoonsim.Simulation, the vehicle ids by
slot, the columns of the current step, and what the last step inserted and ended."""
from __future__ import annotations

import os
import shutil
import tempfile
from typing import Dict, List, Optional

from .. import InputError, Simulation
from . import _options


class TraCIException(Exception):
    """An error in a call (SUMO's traci.TraCIException): an unknown id, a bad value, a function or
    option platoonsim.traci does not support."""

    def __init__(self, desc: str, command=None, errorType=None) -> None:
        super().__init__(desc)
        self._desc = desc
        self._command = command
        self._type = errorType

    def getCommand(self):
        return self._command

    def getType(self):
        return self._type


class NotSupported(TraCIException, AttributeError):
    """A TraCI function or variable platoonsim.traci does not have (also an AttributeError, so
    that hasattr() answers False)."""


class FatalTraCIError(Exception):
    """The simulation is over or closed (SUMO's traci.FatalTraCIError)."""

    def __init__(self, desc: str) -> None:
        super().__init__(desc)
        self._desc = desc


class Connection:
    def __init__(self, cmd: List[str]) -> None:
        try:
            self.opts = _options.parse(cmd)
        except _options.UnsupportedOption as e:
            raise TraCIException(str(e)) from None
        self._out = tempfile.mkdtemp(prefix="platoonsim-traci-") if (self.opts.tripinfo or self.opts.fcd) else None
        try:
            self.sim = Simulation(self.opts.config, end=self.opts.end, step_length=self.opts.step_length,
                                  seed=self.opts.seed, out=self._out, fcd=self.opts.fcd is not None,
                                  fcd_period=self.opts.fcd_period)
        except InputError as e:
            self._cleanup()
            raise TraCIException(str(e)) from None
        self.core = self.sim._sim
        # the Simulation's tables and vehicle ids, under the names the domains use
        t = self.sim._tables
        self.lane_ids, self.lane_index, self.lane_table = t.lane_ids, t.lane_index, t.lane_table
        self.link_ids, self.link_index, self.link_lanes = t.link_ids, t.link_index, t.link_lanes
        self.route_ids, self.route_index = t.route_ids, t.route_index
        self.classes, self.class_index = t.class_table, t.class_index
        self.signal_ids, self.signal_index = t.signal_ids, t.signal_index
        self.detector_ids, self.detector_index = t.detector_ids, t.detector_index
        self.ids: Dict[str, int] = self.sim._vids.slot
        self.slot_ids: List[str] = self.sim._vids.by_slot
        # the last step's events
        self.departed: List[str] = []
        self.arrived: List[str] = []
        self.collisions_last_step = 0
        self._arrived_seen = 0
        self._cols: Dict[str, memoryview] = {}
        self._poses = None
        self._active: Optional[List[str]] = None
        self.subscriptions: Dict[str, Dict[str, tuple]] = {}
        self.closed = False
        self._index_new_slots()

    # -- the state of the current step ---------------------------------------------------------
    def col(self, name: str):
        c = self._cols.get(name)
        if c is None:
            c = self._cols[name] = self.core._column(name)
        return c

    def active_ids(self) -> List[str]:
        """The ids of the vehicles on lanes now (cached for the step)."""
        if self._active is None:
            ids = self.slot_ids
            self._active = [ids[k] for k in self.core._active_slots()]
        return self._active

    def poses(self):
        if self._poses is None:
            self._poses = self.core._poses()
        return self._poses

    def slot(self, veh_id: str) -> int:
        s = self.ids.get(veh_id)
        if s is None or not self.col("active")[s]:
            raise TraCIException(f"Vehicle '{veh_id}' is not known")
        return s

    def _index_new_slots(self) -> List[str]:
        return self.sim._vids.update()

    def step(self, until: float = 0.0) -> None:
        if self.closed:
            raise FatalTraCIError("the simulation is closed")
        if self.sim.done:
            raise FatalTraCIError("the simulation has reached its end")
        departed: List[str] = []
        collisions = self.sim.counts["collisions"]
        target = max(until, 0.0)
        while True:
            self.core.step(1)
            self._cols.clear()
            self._poses = None
            self._active = None
            departed.extend(self._index_new_slots())
            if self.sim.done or self.core.time >= target - 1e-9:
                break
        self.departed = departed
        arrivals = self.core._arrivals_since(self._arrived_seen)
        self._arrived_seen += len(arrivals)
        self.arrived = [self.slot_ids[k] for k in arrivals]
        self.collisions_last_step = self.sim.counts["collisions"] - collisions
        for name in self.arrived:
            self.subscriptions.get("vehicle", {}).pop(name, None)

    def close(self) -> None:
        if self.closed:
            return
        self.closed = True
        try:
            self.sim.close()
            if self._out:
                if self.opts.tripinfo:
                    shutil.copyfile(os.path.join(self._out, "tripinfo.xml"), self.opts.tripinfo)
                if self.opts.fcd:
                    shutil.copyfile(os.path.join(self._out, "fcd.xml"), self.opts.fcd)
        finally:
            self._cleanup()

    def _cleanup(self) -> None:
        if self._out:
            shutil.rmtree(self._out, ignore_errors=True)
        if self.opts.made_config:
            try:
                os.unlink(self.opts.made_config)
            except OSError:
                pass
