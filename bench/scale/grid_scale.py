#!/usr/bin/env python3
"""City scale beside SUMO (docs/performance.md, "City scale"): netgenerate grids with
randomTrips.py demand, run by SUMO and by platoonsim on the same files, side by side, one case
after the other. Writes CSV: case, grid, vehicles, sumo_wall_s, platoonsim_wall_s,
ratio (SUMO / platoonsim), peak resident memory of each (MiB), trips arrived in each.

    SUMO_HOME=/usr/share/sumo /usr/bin/python3 bench/scale/grid_scale.py --platoonsim build/platoonsim \\
        --out /tmp/scale --cases 1k 10k [50k 200k]

Cases: 1k, 10k, 50k on a 40x40 grid (100 m blocks, one lane each way, a signal at every junction),
200k on an 80x80 grid; trips at least 3 km long (30 blocks and more), all departing in the first
300 s, which is the run; a 1 s step; IDM (tau 1, accel 2.6, decel 4.5) in both simulators.
The scenario files are built once per case under --out and reused.
"""
import argparse
import csv
import os
import re
import resource
import subprocess
import sys
import time
from pathlib import Path

CASES = {  # name -> (grid size, vehicles)
    "1k": (40, 1000), "10k": (40, 10000), "50k": (40, 50000), "200k": (80, 200000),
}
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
    run([sys.executable, str(tools / "randomTrips.py"), "-n", str(net), "-e", str(END), "--period", f"{period:.6f}",
         "--seed", "14", "--min-distance", "3000", "--trip-attributes", 'type="idm"', "--additional-file", str(d / "vtype.add.xml"),
         "-o", str(d / "trips.trips.xml"), "-r", str(d / "routes.rou.xml")], log=d / "randomTrips.log")
    cfg.write_text(f"""<configuration>
  <input>
    <net-file value="net.net.xml"/>
    <route-files value="routes.rou.xml"/>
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


def counts(text):
    m = re.search(r"(\d+) arrived", text)
    return int(m.group(1)) if m else -1


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--platoonsim", required=True)
    ap.add_argument("--out", required=True, type=Path)
    ap.add_argument("--cases", nargs="+", default=["1k", "10k"], choices=list(CASES))
    a = ap.parse_args()
    w = csv.writer(sys.stdout)
    w.writerow(["case", "grid", "vehicles", "sumo_wall_s", "platoonsim_wall_s", "ratio", "sumo_peak_mib",
                "platoonsim_peak_mib", "sumo_arrived", "platoonsim_arrived"])
    for case in a.cases:
        d = a.out / case
        d.mkdir(parents=True, exist_ok=True)
        vtype_file(d)
        cfg = build(case, a.out)
        sumo_log, ps_log = d / "sumo.log", d / "platoonsim.log"
        sw, sm = run(["sumo", "-c", str(cfg), "--duration-log.statistics"], log=sumo_log)
        pw, pm = run([a.platoonsim, "run", str(cfg), "--out", str(d / "platoonsim")], log=ps_log)
        sumo_text, ps_text = sumo_log.read_text(), ps_log.read_text()
        ins, running = re.search(r"Inserted: (\d+)", sumo_text), re.search(r"Running: (\d+)", sumo_text)
        sumo_arrived = int(ins.group(1)) - int(running.group(1)) if ins and running else ""
        w.writerow([case, f"{CASES[case][0]}x{CASES[case][0]}", CASES[case][1], f"{sw:.2f}", f"{pw:.2f}",
                    f"{sw / pw:.2f}", f"{sm:.0f}", f"{pm:.0f}", sumo_arrived, counts(ps_text)])
        sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
