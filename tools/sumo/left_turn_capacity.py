#!/usr/bin/python3
"""Left turns that yield to oncoming traffic, in SUMO and in platoonsim, side by side.

    tools/sumo/left_turn_capacity.py --out DIR [--flows 150,300,600,900] [--left 1000]
                                     [--sigma 0,0.5] [--seeds 4] [--steps 1] [--junction priority]
                                     [--platoonsim BIN] [--sumo BIN]

Builds one junction with netconvert (docs/sumo.md, "Left turns against oncoming traffic"): a
major road north-south, one lane each way (400 m, 13.89 m/s), and a minor road to the west. The
northbound vehicles all turn left (`--left` vehicles an hour, more than the turn can take), and
must let the southbound through vehicles pass (`--flows`, vehicles an hour); the turn waits
inside the junction, at SUMO's internal junction. Both demands are flows of one vType (Krauss,
accel 2.6, decel 4.5, length 5, minGap 1.5, Bologna's passenger cars) with dawdling `--sigma`,
run for one hour at each step length of `--steps` and each seed 1..`--seeds`. `--junction
traffic_light` makes the junction a signal with netconvert's own program, in which the turn
is a permitted one ('g').

Prints per sigma, step and opposing flow the left turns that arrived in the hour and their mean
duration, and the through vehicles, in both simulators (means over the seeds), and the ratio of
platoonsim's left turns to SUMO's: the capacity of the turn against that flow. DIR/
left_turn_capacity.csv holds the same. Exit status 77 (skipped) where sumo or netconvert is not
installed, 2 on a bad argument.
"""
import argparse
import csv
import os
import shutil
import statistics
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent.parent

NODES = """<nodes>
  <node id="C" x="0" y="0" type="{junction}"/>
  <node id="N" x="0" y="400"/>
  <node id="S" x="0" y="-400"/>
  <node id="W" x="-400" y="0"/>
</nodes>
"""
EDGES = """<edges>
  <edge id="sc" from="S" to="C" numLanes="1" speed="13.89" priority="2"/>
  <edge id="cn" from="C" to="N" numLanes="1" speed="13.89" priority="2"/>
  <edge id="nc" from="N" to="C" numLanes="1" speed="13.89" priority="2"/>
  <edge id="cs" from="C" to="S" numLanes="1" speed="13.89" priority="2"/>
  <edge id="cw" from="C" to="W" numLanes="1" speed="13.89" priority="1"/>
  <edge id="wc" from="W" to="C" numLanes="1" speed="13.89" priority="1"/>
</edges>
"""


def fail(msg):
    print(f"left_turn_capacity.py: {msg}", file=sys.stderr)
    sys.exit(2)


def numbers(text, what, kind=float):
    try:
        values = [kind(x) for x in text.split(",") if x.strip()]
    except ValueError:
        fail(f"--{what} {text!r}: not a comma-separated list of numbers")
    if not values:
        fail(f"--{what} {text!r}: empty")
    return values


def trips(path):
    """(left turns, through vehicles): lists of tripinfo durations, by the flow's id."""
    left, through = [], []
    for ti in ET.parse(path).getroot().iter("tripinfo"):
        (left if ti.get("id").startswith("left") else through).append(float(ti.get("duration")))
    return left, through


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True, type=Path)
    ap.add_argument("--flows", default="150,300,600,900")
    ap.add_argument("--left", type=float, default=1000.0)
    ap.add_argument("--sigma", default="0,0.5")
    ap.add_argument("--seeds", type=int, default=4)
    ap.add_argument("--steps", default="1")
    ap.add_argument("--junction", default="priority", choices=["priority", "traffic_light"])
    ap.add_argument("--platoonsim", default=str(ROOT / "build" / "platoonsim"))
    ap.add_argument("--sumo", default="sumo")
    a = ap.parse_args()
    flows = numbers(a.flows, "flows")
    sigmas = numbers(a.sigma, "sigma")
    steps = numbers(a.steps, "steps")
    if a.seeds < 1:
        fail(f"--seeds {a.seeds}: at least 1")
    if not a.left > 0 or any(not f >= 0 for f in flows) or any(not 0 <= s <= 1 for s in sigmas) or \
            any(not s > 0 for s in steps):
        fail("--left and --steps must be > 0, --flows >= 0, --sigma within [0, 1]")
    if not shutil.which(a.sumo) or not shutil.which("netconvert"):
        print("left_turn_capacity.py: sumo or netconvert not installed, skipped", file=sys.stderr)
        sys.exit(77)
    if not Path(a.platoonsim).is_file():
        fail(f"--platoonsim {a.platoonsim}: no such file (build it first)")
    env = dict(os.environ, SUMO_HOME=os.environ.get("SUMO_HOME", "/usr/share/sumo"))
    a.out.mkdir(parents=True, exist_ok=True)
    (a.out / "junction.nod.xml").write_text(NODES.format(junction=a.junction))
    (a.out / "junction.edg.xml").write_text(EDGES)
    net = a.out / "junction.net.xml"
    subprocess.run(["netconvert", "--node-files", str(a.out / "junction.nod.xml"), "--edge-files",
                    str(a.out / "junction.edg.xml"), "--no-turnarounds", "-o", str(net)],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)

    rows = []
    print(f"{'sigma':>5} {'step s':>6} {'flow/h':>6} | {'left SUMO':>9} {'platoonsim':>10} {'ratio':>6} | "
          f"{'left duration s':>16} | {'through SUMO':>12} {'platoonsim':>10}")
    for sigma in sigmas:
        for dt in steps:
            for flow in flows:
                case = a.out / f"sigma{sigma:g}_step{dt:g}_flow{flow:g}"
                case.mkdir(exist_ok=True)
                (case / "demand.rou.xml").write_text(
                    "<routes>\n"
                    f'  <vType id="car" accel="2.6" decel="4.5" sigma="{sigma:g}" length="5" minGap="1.5" maxSpeed="70"/>\n'
                    f'  <flow id="left" type="car" begin="0" end="3600" vehsPerHour="{a.left:g}" from="sc" to="cw" '
                    'departSpeed="max"/>\n'
                    + (f'  <flow id="through" type="car" begin="0" end="3600" vehsPerHour="{flow:g}" from="nc" to="cs" '
                       'departSpeed="max"/>\n' if flow > 0 else "")
                    + "</routes>\n")
                (case / "run.sumocfg").write_text(
                    f'<configuration><input><net-file value="{net.resolve()}"/><route-files value="demand.rou.xml"/>'
                    f'</input><time><begin value="0"/><end value="3600"/><step-length value="{dt:g}"/></time>'
                    "</configuration>\n")
                got = {"SUMO": [], "platoonsim": []}
                for seed in range(1, a.seeds + 1):
                    subprocess.run([a.sumo, "-c", str(case / "run.sumocfg"), "--seed", str(seed), "--tripinfo-output",
                                    str(case / "sumo_tripinfo.xml"), "--no-step-log", "--no-warnings"],
                                   check=True, stdout=subprocess.DEVNULL, env=env)
                    subprocess.run([a.platoonsim, "run", str(case / "run.sumocfg"), "--seed", str(seed), "--out",
                                    str(case / "platoonsim")], check=True, stdout=subprocess.DEVNULL,
                                   stderr=subprocess.DEVNULL)
                    got["SUMO"].append(trips(case / "sumo_tripinfo.xml"))
                    got["platoonsim"].append(trips(case / "platoonsim" / "tripinfo.xml"))
                mean = {}
                for sim, runs in got.items():
                    mean[sim] = (statistics.mean(len(l) for l, _ in runs),
                                 statistics.mean(statistics.mean(l) if l else 0.0 for l, _ in runs),
                                 statistics.mean(len(t) for _, t in runs))
                    rows.append({"simulator": sim, "sigma": sigma, "step": dt, "flow": flow, "seeds": a.seeds,
                                 "left_arrived": mean[sim][0], "left_duration": round(mean[sim][1], 2),
                                 "through_arrived": mean[sim][2]})
                s, p = mean["SUMO"], mean["platoonsim"]
                ratio = p[0] / s[0] if s[0] else float("nan")
                print(f"{sigma:>5g} {dt:>6g} {flow:>6g} | {s[0]:>9.1f} {p[0]:>10.1f} {ratio:>6.3f} | "
                      f"{s[1]:>7.1f} / {p[1]:>6.1f} | {s[2]:>12.1f} {p[2]:>10.1f}")
    with open(a.out / "left_turn_capacity.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print(f"\nwrote {a.out / 'left_turn_capacity.csv'}")


if __name__ == "__main__":
    main()
