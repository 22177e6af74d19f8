#!/usr/bin/env python3
"""Run one platoonsim scenario in platoonsim and in SUMO, and tabulate the differences.

    tools/sumo/compare.py SCENARIO --out DIR [--classes FILE] [--share PCT] [--platoonsim BIN]

Steps (docs/sumo.md, "Round trip"):
  1. platoonsim export-sumo SCENARIO --out DIR/export   plain XML, routes, configurations
  2. netconvert -c DIR/export/NAME.netccfg              DIR/export/NAME.net.xml
  3. sumo -c DIR/export/run.sumocfg                     DIR/sumo/tripinfo.xml
  4. platoonsim run SCENARIO                            DIR/platoonsim/tripinfo.xml
  5. platoonsim run DIR/export/run.sumocfg              DIR/platoonsim_on_sumo_net/tripinfo.xml
DIR/export, DIR/platoonsim and DIR/platoonsim_on_sumo_net are this script's own: made anew.
Writes DIR/comparison.csv (one row per simulator and figure) and prints the table, with
each simulator's wall time. Needs only the Python standard library, sumo and netconvert.
"""
import argparse
import shutil
import csv
import statistics
import subprocess
import sys
import time
import xml.etree.ElementTree as ET
from pathlib import Path


def run(cmd, log):
    start = time.monotonic()
    with open(log, "w") as f:
        r = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        sys.exit(f"compare.py: {' '.join(map(str, cmd))} failed (exit {r.returncode}), see {log}")
    return time.monotonic() - start


def tripinfos(path):
    return {t.get("id"): {k: float(t.get(k)) for k in ("duration", "timeLoss", "waitingTime", "routeLength")}
            for t in ET.parse(path).getroot().iter("tripinfo")}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenario")
    ap.add_argument("--out", required=True, type=Path)
    ap.add_argument("--classes", help="class file: the classes must use krauss or idm")
    ap.add_argument("--share", type=float, default=0.0)
    ap.add_argument("--platoonsim", default="build/platoonsim")
    ap.add_argument("--tolerance", type=float, default=None,
                    help="fail (exit 1) unless every simulator's arrivals equal SUMO's and its mean duration "
                         "is within this fraction of SUMO's")
    a = ap.parse_args()
    for tool in ("sumo", "netconvert"):
        if shutil.which(tool) is None:
            print(f"compare.py: {tool} is not installed (scripts/install_deps.sh installs Debian's sumo)")
            sys.exit(77)  # "skipped" for ctest
    out = a.out
    out.mkdir(parents=True, exist_ok=True)
    cls = ["--classes", a.classes] if a.classes else []
    ps = a.platoonsim
    # the export, netconvert's network and SUMO's inputs in a folder of this script's own (made anew)
    exp = out / "export"
    shutil.rmtree(exp, ignore_errors=True)
    run([ps, "export-sumo", a.scenario, "--out", exp, "--share", str(a.share)] + cls, out / "export.log")
    cfg = next(exp.glob("*.netccfg"))
    nc = subprocess.run(["netconvert", "-c", cfg.name], cwd=exp, capture_output=True, text=True)
    if nc.returncode != 0:
        sys.exit(f"compare.py: netconvert failed:\n{nc.stdout}{nc.stderr}")
    walls = {}
    (out / "sumo").mkdir(exist_ok=True)
    walls["sumo"] = run(["sumo", "-c", exp / "run.sumocfg", "--tripinfo-output", out / "sumo/tripinfo.xml",
                         "--no-step-log", "--duration-log.statistics"], out / "sumo/log.txt")
    for own in ("platoonsim", "platoonsim_on_sumo_net"):  # this script's own output folders, from an earlier call
        shutil.rmtree(out / own, ignore_errors=True)
    walls["platoonsim"] = run([ps, "run", a.scenario, "--share", str(a.share), "--no-trajectories", "--out",
                               out / "platoonsim"] + cls, out / "platoonsim.log")
    walls["platoonsim_on_sumo_net"] = run([ps, "run", exp / "run.sumocfg", "--out", out / "platoonsim_on_sumo_net"]
                                          + cls, out / "platoonsim_on_sumo_net.log")
    trips = {k: tripinfos(out / k / "tripinfo.xml") for k in walls}
    ref = trips["sumo"]
    rows = []
    for k, t in trips.items():
        common = sorted(set(t) & set(ref))
        diff = [t[i]["duration"] - ref[i]["duration"] for i in common]
        row = {"simulator": k, "wall_s": round(walls[k], 3), "arrived": len(t),
               "mean_duration": statistics.fmean(x["duration"] for x in t.values()),
               "mean_time_loss": statistics.fmean(x["timeLoss"] for x in t.values()),
               "mean_waiting": statistics.fmean(x["waitingTime"] for x in t.values()),
               "mean_route_length": statistics.fmean(x["routeLength"] for x in t.values()),
               "trips_in_common": len(common),
               "duration_diff_mean": statistics.fmean(diff) if diff else float("nan"),
               "duration_diff_median": statistics.median(diff) if diff else float("nan"),
               "duration_diff_abs_p90": sorted(abs(d) for d in diff)[int(0.9 * (len(diff) - 1))] if diff else float("nan")}
        rows.append(row)
    with open(out / "comparison.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    cols = list(rows[0])
    print("| " + " | ".join(cols) + " |")
    print("|" + "---|" * len(cols))
    for r in rows:
        print("| " + " | ".join(f"{v:.2f}" if isinstance(v, float) else str(v) for v in r.values()) + " |")
    print(f"wrote {out / 'comparison.csv'}")
    if a.tolerance is not None:
        sumo = rows[0]
        for r in rows[1:]:
            rel = r["mean_duration"] / sumo["mean_duration"] - 1.0
            if r["arrived"] != sumo["arrived"] or abs(rel) > a.tolerance:
                sys.exit(f"compare.py: {r['simulator']}: {r['arrived']} arrived (SUMO {sumo['arrived']}), mean "
                         f"duration {rel:+.1%} from SUMO's, tolerance {a.tolerance:.0%}")


if __name__ == "__main__":
    main()
