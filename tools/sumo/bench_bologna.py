#!/usr/bin/env python3
"""Wall time of SUMO and of platoonsim on the Bologna scenarios, side by side in one run.

    tools/sumo/bench_bologna.py DATA_DIR [--repeats N] [--platoonsim BIN] [--out CSV]

DATA_DIR holds acosta/ and pasubio/ (shared/data/bologna). Each scenario runs one hour
(-e 3600, step length 1 s as in its configuration) N times in each simulator, alternating;
SUMO runs on a copy (it writes e1_output.xml beside its configuration). Prints the medians
and their ratio and writes one CSV row per run. Standard library only.
"""
import argparse
import csv
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def timed(cmd, cwd=None):
    start = time.monotonic()
    r = subprocess.run(cmd, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    if r.returncode != 0:
        sys.exit(f"bench_bologna.py: {' '.join(map(str, cmd))} failed (exit {r.returncode})")
    return time.monotonic() - start


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("data", type=Path)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--platoonsim", default="build/platoonsim")
    ap.add_argument("--out", type=Path, default=Path("bench/bologna.csv"))
    a = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for s in ("acosta", "pasubio"):
            copy = Path(tmp) / s
            shutil.copytree(a.data / s, copy)
            for p in copy.iterdir():
                p.chmod(0o644)
            walls = {"sumo": [], "platoonsim": []}
            for k in range(a.repeats):
                walls["sumo"].append(timed(["sumo", "-c", "run.sumocfg", "-e", "3600", "--no-step-log",
                                            "--tripinfo-output", "tripinfos.xml"], cwd=copy))
                walls["platoonsim"].append(timed([a.platoonsim, "run", str(a.data / s / "run.sumocfg"), "--end", "3600",
                                                  "--out", str(Path(tmp) / f"ps_{s}_{k}")]))
                for sim in walls:
                    rows.append({"scenario": s, "simulator": sim, "run": k, "wall_s": round(walls[sim][-1], 4)})
            ms, mp = statistics.median(walls["sumo"]), statistics.median(walls["platoonsim"])
            print(f"{s}: SUMO median {ms:.2f} s, platoonsim median {mp:.3f} s, ratio {ms / mp:.1f}x "
                  f"(runs: SUMO {', '.join(f'{w:.2f}' for w in walls['sumo'])}; platoonsim "
                  f"{', '.join(f'{w:.3f}' for w in walls['platoonsim'])})")
    a.out.parent.mkdir(parents=True, exist_ok=True)
    with open(a.out, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["scenario", "simulator", "run", "wall_s"])
        w.writeheader()
        w.writerows(rows)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
