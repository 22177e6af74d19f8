#!/usr/bin/env python3
"""Generated networks beside SUMO: netgenerate grid, spider and random networks with
randomTrips.py demand, each run by SUMO and platoonsim at several step sizes (side_by_side.py).

    tools/sumo/generated_networks.py --out DIR [--steps 1,0.5,0.1] [--platoonsim BIN]
                                     [--only grid,spider,random,grid40] [--tolerance F]

Every network and its demand are made from fixed seeds into DIR/<name>/ (the commands are in
NETWORKS below and in DIR/<name>/make.log), then DIR/<name>/side_by_side/ holds both
simulators' outputs. The table (docs/sumo.md, "Generated networks") lists per network and
step the mean duration, waiting time and time loss of the trips that arrived, arrivals and
collisions, and platoonsim's duration over SUMO's; it is also written to DIR/generated.csv.
With --tolerance F the exit status is 1 if a mean duration differs from SUMO's by more than
the fraction F or platoonsim counts a collision (the slow test uses it).
Needs sumo, netgenerate and SUMO's tools (randomTrips.py, SUMO_HOME=/usr/share/sumo).
"""
import argparse
import csv
import os
import shutil
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent

# name -> (netgenerate arguments, randomTrips.py arguments): 1 h of demand, fixed seeds
NETWORKS = {
    "grid": (["--grid", "--grid.number", "5", "--grid.length", "200", "--default.lanenumber", "2",
              "--tls.guess", "true", "--seed", "1"],
             ["--period", "1.5", "--fringe-factor", "5", "--seed", "11"]),
    "spider": (["--spider", "--spider.arm-number", "6", "--spider.circle-number", "4",
                "--spider.space-radius", "100", "--default.lanenumber", "1", "--seed", "2"],
               ["--period", "2", "--seed", "12"]),
    "random": (["--rand", "--rand.iterations", "150", "--default.lanenumber", "1", "--tls.guess", "true",
                "--seed", "3"],
               ["--period", "2", "--seed", "13"]),
    # the city-scale collision check: 40x40 blocks, 50 000 vehicles (not in the default list:
    # SUMO takes several minutes per step size)
    "grid40": (["--grid", "--grid.number", "40", "--grid.length", "100", "--default.lanenumber", "1",
                "--tls.guess", "true", "--seed", "4"],
               ["--period", "0.072", "--seed", "14"]),
}
DEFAULT = ["grid", "spider", "random"]
END = {"grid40": 3600}  # s, where a run stops instead of when every vehicle has arrived


def fail(msg):
    sys.exit(f"generated_networks.py: {msg}")


def make(name, out, log):
    """The network, its routes and a configuration in out/."""
    net_args, trip_args = NETWORKS[name]
    out.mkdir(parents=True, exist_ok=True)
    tools = Path(os.environ.get("SUMO_HOME", "/usr/share/sumo")) / "tools" / "randomTrips.py"
    cmds = [["netgenerate", *net_args, "-o", "net.net.xml"],
            [sys.executable, str(tools), "-n", "net.net.xml", "-e", "3600", *trip_args, "--validate",
             "-o", "trips.trips.xml", "-r", "routes.rou.xml"]]
    with open(log, "w") as f:
        for c in cmds:
            f.write(" ".join(c) + "\n")
            f.flush()
            if subprocess.run(c, cwd=out, stdout=f, stderr=subprocess.STDOUT).returncode != 0:
                fail(f"{' '.join(c)} failed, see {log}")
    (out / "run.sumocfg").write_text(
        "<configuration>\n  <input>\n    <net-file value=\"net.net.xml\"/>\n"
        "    <route-files value=\"routes.rou.xml\"/>\n  </input>\n</configuration>\n")
    return out / "run.sumocfg"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True, type=Path)
    ap.add_argument("--steps", default="1,0.5,0.1")
    ap.add_argument("--platoonsim", default="build/platoonsim")
    ap.add_argument("--only", default=",".join(DEFAULT),
                    help=f"networks to run, comma-separated (default {','.join(DEFAULT)}; also: grid40)")
    ap.add_argument("--tolerance", type=float, default=None)
    a = ap.parse_args()
    missing = [b for b in ("sumo", "netgenerate") if shutil.which(b) is None]
    tools = Path(os.environ.get("SUMO_HOME", "/usr/share/sumo")) / "tools" / "randomTrips.py"
    if missing or not tools.is_file():
        print(f"generated_networks.py: needs {', '.join(missing) or tools} (scripts/install_deps.sh installs "
              "Debian's sumo and sumo-tools)")
        sys.exit(77)
    names = [n for n in a.only.split(",") if n]
    for n in names:
        if n not in NETWORKS:
            fail(f"--only: unknown network '{n}' (known: {', '.join(NETWORKS)})")
    os.environ.setdefault("SUMO_HOME", "/usr/share/sumo")
    rows, bad = [], []
    for name in names:
        d = a.out / name
        cfg = make(name, d, d / "make.log")
        sbs = d / "side_by_side"
        end = ["--end", str(END[name])] if name in END else []
        if name in END:  # the city grid: its FCD would take longer to read than to run
            end.append("--no-edges")
        r = subprocess.run([sys.executable, str(HERE / "side_by_side.py"), str(cfg), "--out", str(sbs),
                            "--steps", a.steps, "--platoonsim", a.platoonsim, "--movements", "0", *end],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if r.returncode != 0:
            fail(f"side_by_side.py on {name} failed:\n{r.stdout}")
        by = {}
        with open(sbs / "side_by_side.csv") as f:
            for row in csv.DictReader(f):
                if row["table"] == "all":
                    by[(row["simulator"], float(row["step"]))] = row
        for step in sorted({s for _, s in by}, reverse=True):
            s, p = by[("SUMO", step)], by[("platoonsim", step)]
            ratio = float(p["duration"]) / float(s["duration"])
            rows.append({"network": name, "step": step, "sumo_arrived": s["arrived"], "arrived": p["arrived"],
                         "sumo_duration": float(s["duration"]), "duration": float(p["duration"]),
                         "sumo_waiting": float(s["waitingTime"]), "waiting": float(p["waitingTime"]),
                         "sumo_time_loss": float(s["timeLoss"]), "time_loss": float(p["timeLoss"]),
                         "ratio": ratio, "collisions": int(p["collisions"]), "sumo_collisions": int(s["collisions"])})
            if a.tolerance is not None and (abs(ratio - 1) > a.tolerance or int(p["collisions"]) > 0):
                bad.append(f"{name} at {step} s: duration ratio {ratio:.3f}, {p['collisions']} collisions")
    print(f"{'network':8} {'step':>5} {'arrived S/P':>13} {'duration S/P s':>16} {'ratio':>6} "
          f"{'waiting S/P s':>15} {'time loss S/P s':>17} {'coll. S/P':>9}")
    for r in rows:
        print(f"{r['network']:8} {r['step']:>5g} {r['sumo_arrived']:>6}/{r['arrived']:<6} "
              f"{r['sumo_duration']:>7.1f}/{r['duration']:<8.1f} {r['ratio']:>6.3f} "
              f"{r['sumo_waiting']:>7.1f}/{r['waiting']:<7.1f} {r['sumo_time_loss']:>8.1f}/{r['time_loss']:<8.1f} "
              f"{r['sumo_collisions']:>4}/{r['collisions']:<4}")
    with open(a.out / "generated.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print(f"wrote {a.out / 'generated.csv'}")
    if bad:
        print("outside the tolerance:\n  " + "\n  ".join(bad))
        sys.exit(1)


if __name__ == "__main__":
    main()
