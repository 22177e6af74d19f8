#!/usr/bin/env python3
"""The cost of the FCD output (docs/performance.md, "FCD output"): `platoonsim run SCENARIO`
with and without --fcd, in turn, pair by pair, whole processes. Writes CSV: one row per
--fcd-format with the median wall times and the median of the pairwise ratios.

    /usr/bin/python3 bench/fcd/fcd_cost.py --platoonsim build/platoonsim [--scenario arterial] [--pairs 7]
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time


def wall(cmd):
    t0 = time.monotonic()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return time.monotonic() - t0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--platoonsim", required=True)
    ap.add_argument("--scenario", default="arterial")
    ap.add_argument("--pairs", type=int, default=7)
    ap.add_argument("--formats", nargs="+", default=["both", "npz", "xml"])
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        base = [args.platoonsim, "run", args.scenario, "--out", os.path.join(tmp, "b")]
        print("format,pairs,with_fcd_s,without_s,ratio")
        for fmt in args.formats:
            fcd = [args.platoonsim, "run", args.scenario, "--fcd", "--fcd-format", fmt, "--out", os.path.join(tmp, "a")]
            wall(fcd), wall(base)  # warm-up: caches, page cache
            a, b = [], []
            for _ in range(args.pairs):
                a.append(wall(fcd))
                b.append(wall(base))
            ratio = statistics.median(x / y for x, y in zip(a, b))
            print(f"{fmt},{args.pairs},{statistics.median(a):.3f},{statistics.median(b):.3f},{ratio:.3f}")
            sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
