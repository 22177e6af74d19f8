#!/usr/bin/env python3
"""City scale beside SUMO (docs/performance.md, "City scale"): netgenerate grids with
randomTrips.py demand, run by SUMO and by platoonsim on the same files, side by side, one case
after the other. Writes CSV: case, grid, vehicles, threads (of platoonsim's step), sumo_wall_s,
platoonsim_wall_s, ratio (SUMO / platoonsim), peak resident memory of each (MiB), platoonsim's
memory per vehicle beyond the network's own (KiB: its peak less the peak of a run of the same
network without vehicles, over the vehicles), trips arrived in each, and platoonsim's step loop
alone (its summary.json: wall seconds, vehicle-updates, millions of them per second: how the
cost grows with the vehicles). SUMO runs once per case.

    SUMO_HOME=/usr/share/sumo /usr/bin/python3 bench/scale/grid_scale.py --platoonsim build/platoonsim \\
        --out /tmp/scale --cases 1k 10k [50k 200k] [--threads 1 2] [--no-sumo]

Cases: 1k, 10k, 50k on a 40x40 grid (100 m blocks, one lane each way, a signal at every junction),
200k on an 80x80 grid; trips at least 3 km long (30 blocks and more), all departing in the first
300 s, which is the run; a 1 s step; IDM (tau 1, accel 2.6, decel 4.5) in both simulators.
The routes of 1k-50k are duarouter's (randomTrips.py -r), read by both. The 200k case is given as
trips (from and to edges), which each simulator routes itself: duarouter had written no route
of it after 40 minutes on this machine. The scenario files are built once per case under --out
and reused.
"""
import argparse
import csv
import json
import os
import re
import resource
import shutil
import subprocess
import sys
import time
from pathlib import Path

CASES = {  # name -> (grid size, vehicles)
    "1k": (40, 1000), "10k": (40, 10000), "50k": (40, 50000), "200k": (80, 200000),
}
AS_TRIPS = {"200k"}  # cases whose demand is trips, routed by each simulator
END = 300


def run(cmd, cwd=None, log=None):
    """Wall seconds and peak resident MiB of one process (its own accounting, via wait4)."""
    t0 = time.monotonic()
    with open(log or os.devnull, "w") as out:
        p = subprocess.Popen(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT)
        _, status, usage = os.wait4(p.pid, 0)
    wall = time.monotonic() - t0
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"grid_scale.py: {' '.join(map(str, cmd))} failed (see {log})")
    return wall, usage.ru_maxrss / 1024.0


def build(case, out):
    """net.net.xml, routes.rou.xml (IDM vType) and run.sumocfg for a case, in out/case."""
    n, vehicles = CASES[case]
    d = out / case
    cfg = d / "run.sumocfg"
    if cfg.exists():
        return cfg
    d.mkdir(parents=True, exist_ok=True)
    tools = Path(os.environ.get("SUMO_HOME", "/usr/share/sumo")) / "tools"
    net = d / "net.net.xml"
    if not net.exists():
        run(["netgenerate", "--grid", "--grid.number", str(n), "--grid.length", "100", "--default.lanenumber", "1",
             "--default-junction-type", "traffic_light", "--seed", "4", "-o", str(net)], log=d / "netgenerate.log")
    # all vehicles depart in the first `END` s: the period spreads them evenly
    period = END / vehicles
    trips = case in AS_TRIPS
    run([sys.executable, str(tools / "randomTrips.py"), "-n", str(net), "-e", str(END), "--period", f"{period:.6f}",
         "--seed", "14", "--min-distance", "3000", "--trip-attributes", 'type="idm"', "--additional-file", str(d / "vtype.add.xml"),
         "-o", str(d / "trips.trips.xml")] + ([] if trips else ["-r", str(d / "routes.rou.xml")]),
        log=d / "randomTrips.log")
    # (duarouter copies the vType into its routes; trips need it beside them)
    demand = ('<route-files value="trips.trips.xml"/>\n    <additional-files value="vtype.add.xml"/>' if trips
              else '<route-files value="routes.rou.xml"/>')
    cfg.write_text(f"""<configuration>
  <input>
    <net-file value="net.net.xml"/>
    {demand}
  </input>
  <time><begin value="0"/><end value="{END}"/><step-length value="1"/></time>
  <processing><time-to-teleport value="300"/></processing>
  <report><no-step-log value="true"/></report>
</configuration>
""")
    return cfg


def vtype_file(d):
    (d / "vtype.add.xml").write_text(
        '<additional>\n  <vType id="idm" carFollowModel="IDM" accel="2.6" decel="4.5" tau="1" minGap="2.5" '
        'length="5" maxSpeed="13.89"/>\n</additional>\n')


def network_only(case, out):
    """A configuration of the case's network with no vehicles (the network's own memory)."""
    d = out / case
    cfg = d / "empty.sumocfg"
    if not cfg.exists():
        (d / "empty.rou.xml").write_text("<routes/>\n")
        cfg.write_text(f"""<configuration>
  <input><net-file value="net.net.xml"/><route-files value="empty.rou.xml"/></input>
  <time><begin value="0"/><end value="{END}"/><step-length value="1"/></time>
</configuration>
""")
    return cfg


def counts(text):
    m = re.search(r"(\d+) arrived", text)
    return int(m.group(1)) if m else -1


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--platoonsim", required=True)
    ap.add_argument("--out", required=True, type=Path)
    ap.add_argument("--cases", nargs="+", default=["1k", "10k"], choices=list(CASES))
    ap.add_argument("--threads", nargs="+", type=int, default=[1], help="platoonsim's step threads, one row each")
    ap.add_argument("--no-sumo", action="store_true", help="platoonsim only (the SUMO columns empty)")
    a = ap.parse_args()
    w = csv.writer(sys.stdout)
    w.writerow(["case", "grid", "vehicles", "threads", "sumo_wall_s", "platoonsim_wall_s", "ratio", "sumo_peak_mib",
                "platoonsim_peak_mib", "platoonsim_kib_per_vehicle", "sumo_arrived", "platoonsim_arrived",
                "platoonsim_step_s", "vehicle_updates", "m_updates_per_s"])
    for case in a.cases:
        d = a.out / case
        d.mkdir(parents=True, exist_ok=True)
        vtype_file(d)
        cfg = build(case, a.out)
        sw = sm = sumo_arrived = ""
        if not a.no_sumo:
            sumo_log = d / "sumo.log"
            sw, sm = run(["sumo", "-c", str(cfg), "--duration-log.statistics"], log=sumo_log)
            sumo_text = sumo_log.read_text()
            ins, running = re.search(r"Inserted: (\d+)", sumo_text), re.search(r"Running: (\d+)", sumo_text)
            sumo_arrived = int(ins.group(1)) - int(running.group(1)) if ins and running else ""
        _, net_peak = run([a.platoonsim, "run", str(network_only(case, a.out)), "--threads", "1"],
                          log=d / "platoonsim_network.log")
        for threads in a.threads:
            ps_log = d / f"platoonsim_{threads}t.log"
            out = d / f"platoonsim_{threads}t"
            if out.exists():
                shutil.rmtree(out)
            pw, pm = run([a.platoonsim, "run", str(cfg), "--out", str(out), "--threads", str(threads)], log=ps_log)
            per_vehicle = (pm - net_peak) * 1024.0 / CASES[case][1]
            summary = json.loads((out / "summary.json").read_text())
            step_s, updates = summary["wall_s"], summary["vehicle_updates"]
            w.writerow([case, f"{CASES[case][0]}x{CASES[case][0]}", CASES[case][1], threads,
                        f"{sw:.2f}" if sw != "" else "", f"{pw:.2f}", f"{sw / pw:.2f}" if sw != "" else "",
                        f"{sm:.0f}" if sm != "" else "", f"{pm:.0f}", f"{per_vehicle:.2f}", sumo_arrived,
                        counts(ps_log.read_text()), f"{step_s:.2f}", updates, f"{1e-6 * updates / step_s:.2f}"])
            sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
