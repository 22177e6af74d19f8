#!/usr/bin/env python3
"""SUMO's own tools read platoonsim's fcd.xml (docs/outputs.md, "FCD").

A scenario file run with --fcd; SUMO's xml2csv.py (validating against SUMO's fcd_file.xsd)
turns fcd.xml into CSV; every row of it must be a row of fcd.npz, with the same id, lane,
time, position and speed. Exit 77 (skipped) when SUMO's tools are not installed.
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile

import numpy as np


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--platoonsim", required=True)
    ap.add_argument("--scenario", required=True)
    args = ap.parse_args()
    sumo_home = os.environ.get("SUMO_HOME", "/usr/share/sumo")
    xml2csv = os.path.join(sumo_home, "tools", "xml", "xml2csv.py")
    xsd = os.path.join(sumo_home, "data", "xsd", "fcd_file.xsd")
    if not os.path.exists(xml2csv):
        print(f"skipped: {xml2csv} not found (Debian's sumo-tools)")
        return 77
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "run")
        subprocess.run([args.platoonsim, "run", args.scenario, "--end", "120", "--fcd", "--out", out],
                       check=True, stdout=subprocess.DEVNULL)
        cmd = [sys.executable, xml2csv, os.path.join(out, "fcd.xml"), "-o", os.path.join(tmp, "fcd.csv")]
        if os.path.exists(xsd):
            cmd += ["-x", xsd]
        subprocess.run(cmd, check=True, env=dict(os.environ, SUMO_HOME=sumo_home))
        with open(os.path.join(tmp, "fcd.csv"), newline="") as f:
            rows = list(csv.DictReader(f, delimiter=";"))
        d = np.load(os.path.join(out, "fcd.npz"))
        rows = [r for r in rows if r.get("vehicle_id")]
        if len(rows) != d["t"].size or len(rows) == 0:
            print(f"FAIL: xml2csv read {len(rows)} vehicle rows, fcd.npz has {d['t'].size}")
            return 1
        ids = d["vehicle_ids"][d["vehicle"]]
        lanes = d["lane_ids"][d["lane"]]
        for k, r in enumerate(rows):
            same = (r["vehicle_id"] == ids[k] and r["vehicle_lane"] == lanes[k] and
                    abs(float(r["timestep_time"]) - d["t"][k]) < 0.006 and
                    abs(float(r["vehicle_x"]) - d["x"][k]) < 0.006 and
                    abs(float(r["vehicle_y"]) - d["y"][k]) < 0.006 and
                    abs(float(r["vehicle_speed"]) - d["speed"][k]) < 0.006 and
                    abs(float(r["vehicle_pos"]) - d["pos"][k]) < 0.006)
            if not same:
                print(f"FAIL: row {k}: fcd.xml {r} against fcd.npz id {ids[k]} lane {lanes[k]} t {d['t'][k]} "
                      f"x {d['x'][k]} y {d['y'][k]} speed {d['speed'][k]} pos {d['pos'][k]}")
                return 1
        print(f"ok: SUMO's xml2csv read {len(rows)} vehicle records, each equal to fcd.npz's")
    return 0


if __name__ == "__main__":
    sys.exit(main())
