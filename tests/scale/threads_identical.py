#!/usr/bin/env python3
"""The step on threads gives byte-identical outputs for 1, 2 and 7 threads (docs/engine.md,
"Threads") on a city grid: the 10 000-vehicle 40x40 netgenerate grid of bench/scale/grid_scale.py
(built with SUMO's tools, once, under --out), its FCD included. Exit 77 (skipped) without
netgenerate."""
import argparse
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "bench" / "scale"))
import grid_scale  # noqa: E402

# summary.json's measures of the machine, not of the run
TIMING = {"wall_s", "updates_per_s"}


def outputs(d):
    """Every file of a run folder but its manifest (which names the command), summary.json
    without its timing."""
    files = {}
    for p in sorted(d.iterdir()):
        if p.name == "manifest.json":
            continue
        if p.name == "summary.json":
            files[p.name] = json.dumps({k: v for k, v in json.loads(p.read_text()).items() if k not in TIMING})
        else:
            files[p.name] = p.read_bytes()
    return files


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--platoonsim", required=True)
    ap.add_argument("--out", required=True, type=Path)
    a = ap.parse_args()
    if not shutil.which("netgenerate"):
        print("netgenerate not found: skipped (scripts/install_deps.sh installs sumo)")
        return 77
    a.out.mkdir(parents=True, exist_ok=True)
    d = a.out / "10k"
    d.mkdir(exist_ok=True)
    grid_scale.vtype_file(d)
    cfg = grid_scale.build("10k", a.out)
    runs = {}
    for threads in (1, 2, 7):
        run_dir = d / f"threads{threads}"
        if run_dir.exists():
            shutil.rmtree(run_dir)
        subprocess.run([a.platoonsim, "run", str(cfg), "--out", str(run_dir), "--threads", str(threads), "--fcd",
                        "--fcd-period", "10", "--fcd-format", "npz"], check=True, stdout=subprocess.DEVNULL)
        runs[threads] = outputs(run_dir)
    failed = False
    for threads in (2, 7):
        for name in sorted(set(runs[1]) | set(runs[threads])):
            if runs[1].get(name) != runs[threads].get(name):
                print(f"{name}: {threads} threads differ from 1")
                failed = True
    summary = json.loads(runs[1]["summary.json"])
    print(f"{len(runs[1])} files, {summary['inserted']} vehicles, {summary['collisions']} collisions: "
          f"{'differ' if failed else 'byte-identical for 1, 2 and 7 threads'}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
