#!/usr/bin/env python3
"""Why SUMO's vehicles change lanes on given edges: LC2013's own reasons, read through TraCI.

    tools/sumo/lane_change_reasons.py CONFIG.sumocfg --edges E1,E2,... [--begin S] [--end S]
                                      [--sumo BIN] [--csv FILE]

Runs CONFIG in SUMO under TraCI to --end (default 3600 s). From --begin on (default 0), every
step, it notes the lane of each vehicle on the given edges and on the junction lanes into them.
A change is a vehicle seen on another lane of the same edge than one step before, or on another
lane than the one its junction lane of one step before leads into (a change as it enters). It
is counted under its edge, its direction (L: to a higher lane index, R: to a lower one) and the
state of the vehicle's lane-change model towards that direction read right after the change
(`traci.vehicle.getLaneChangeStatePretty`, after TraCI's own changes): the decision of the step
that made it, such as "left, cooperative" or "right, strategic, urgent", without the words that
say what blocked it ("blocked by left follower", ..., "overlapping").
Prints the counts, most first (docs/sumo.md uses it on Bologna's acosta); --csv writes them as
edge, direction, reasons, changes. Needs sumo and SUMO's Python tools (SUMO_HOME, default
/usr/share/sumo).
"""
import argparse
import collections
import csv
import os
import sys
from pathlib import Path

BLOCKING = {"blocked by left leader", "blocked by left follower", "blocked by right leader",
            "blocked by right follower", "overlapping"}


def fail(msg):
    """Bad input: the message on stderr, exit status 2."""
    print(f"lane_change_reasons.py: {msg}", file=sys.stderr)
    sys.exit(2)


def split_lane(lane):
    """('56a', 1) for '56a_1' (edge ids may hold '_': the index is after the last one)."""
    edge, _, index = lane.rpartition("_")
    return edge, int(index)


class ChangeCounter:
    """Counts changes from per-step observations of (vehicle, lane); `state(direction)` gives the
    vehicle's state towards "L" or "R" as a list of words, and is asked only when the vehicle
    has just changed lanes. `leads_to` maps a junction lane to the lane it leads into."""

    def __init__(self, leads_to=None):
        self.leads_to = leads_to or {}
        self.last = {}  # vehicle -> its lane one step before
        self.counts = collections.Counter()

    def observe(self, vehicle, lane, state):
        before = self.last.get(vehicle)
        self.last[vehicle] = lane
        if before is None or lane.startswith(":"):
            return
        before = self.leads_to.get(before, before)
        (e0, i0), (e1, i1) = split_lane(before), split_lane(lane)
        if e0 != e1 or i0 == i1:
            return
        d = "L" if i1 > i0 else "R"
        reasons = [w for w in state(d) if w not in BLOCKING]
        self.counts[(e1, d, ", ".join(reasons))] += 1

    def rows(self):
        return sorted(((e, d, r, n) for (e, d, r), n in self.counts.items()), key=lambda x: (-x[3], x[0], x[1], x[2]))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("config", type=Path)
    ap.add_argument("--edges", required=True, help="comma-separated edge ids")
    ap.add_argument("--begin", type=float, default=0.0)
    ap.add_argument("--end", type=float, default=3600.0)
    ap.add_argument("--sumo", default="sumo")
    ap.add_argument("--csv", type=Path)
    a = ap.parse_args()
    if not a.config.is_file():
        fail(f"{a.config}: no such configuration file")
    if not a.end > a.begin >= 0.0:
        fail(f"--begin {a.begin} and --end {a.end}: need 0 <= begin < end")
    edges = [e for e in a.edges.split(",") if e]
    if not edges:
        fail("--edges names no edge")
    home = os.environ.setdefault("SUMO_HOME", "/usr/share/sumo")
    sys.path.append(str(Path(home) / "tools"))
    try:
        import traci
    except ImportError:
        fail(f"SUMO's traci is not under {home}/tools (set SUMO_HOME)")
    traci.start([a.sumo, "-c", str(a.config), "--no-step-log", "true", "--no-warnings", "true",
                 "--end", str(a.end)])
    known = set(traci.edge.getIDList())
    missing = [e for e in edges if e not in known]
    if missing:
        traci.close()
        fail(f"{a.config}: no edge {', '.join(missing)} in the network")
    # the junction lanes into the edges, and the lane each leads into
    leads_to = {}
    for lane in traci.lane.getIDList():
        if lane.startswith(":"):
            for link in traci.lane.getLinks(lane):
                if split_lane(link[0])[0] in edges:
                    leads_to[lane] = link[0]
    counter = ChangeCounter(leads_to)

    def observe(v):
        counter.observe(v, traci.vehicle.getLaneID(v),
                        lambda d: traci.vehicle.getLaneChangeStatePretty(v, 1 if d == "L" else -1)[1])

    while traci.simulation.getTime() < a.end and traci.simulation.getMinExpectedNumber() > 0:
        traci.simulationStep()
        if traci.simulation.getTime() < a.begin:
            continue
        for e in edges:
            for v in traci.edge.getLastStepVehicleIDs(e):
                observe(v)
        for lane in leads_to:
            for v in traci.lane.getLastStepVehicleIDs(lane):
                observe(v)
    traci.close()
    rows = counter.rows()
    print(f"lane changes on {', '.join(edges)}, {a.begin:g}-{a.end:g} s: edge, direction, LC2013's state after it")
    for e, d, r, n in rows:
        print(f"{n:6d}  {e:16s} {d}  {r or '(none)'}")
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["edge", "direction", "reasons", "changes"])
            w.writerows(rows)


if __name__ == "__main__":
    main()
