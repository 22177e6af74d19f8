#!/usr/bin/env python3
"""Instruction and cache-miss counts of platoonsim runs under valgrind's cachegrind
(docs/performance.md, "Instruction and cache-miss counts"). Wall time on a shared machine swings
by 2x between minutes; these counts are the same in every run, so they show a change of a few
percent that wall time cannot. Each binary runs the same platoonsim arguments once (two at a
time on two cores); writes CSV with one row per binary (instructions, first-level data read and
write misses, last-level misses: totals of the whole process) and, with --functions N, the N
functions with the most instructions in each.

    /usr/bin/python3 bench/counts/cachegrind_counts.py --out /tmp/counts.csv \\
        --binary /tmp/old/platoonsim --binary build/platoonsim \\
        -- run /tmp/scale/10k/run.sumocfg --threads 1 --out /tmp/counts_run

The platoonsim arguments follow `--`; an `--out DIR` among them gets a suffix per binary, so the
runs do not write into one directory. About 4 minutes per binary on the 10k grid of
bench/scale/grid_scale.py. Needs valgrind (scripts/install_deps.sh installs it).
"""
import argparse
import csv
import os
import re
import shutil
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

EVENTS = ("Ir", "D1mr", "D1mw", "DLmr", "DLmw")


def totals_and_functions(out_file):
    """The event totals and the per-function rows of a cachegrind output file."""
    events, totals, functions = [], {}, {}
    fn = None
    with open(out_file) as f:
        for line in f:
            if line.startswith("events:"):
                events = line.split()[1:]
            elif line.startswith("fn="):
                fn = line[3:].strip()
            elif line.startswith("summary:"):
                totals = dict(zip(events, map(int, line.split()[1:])))
            elif fn and line[:1].isdigit():
                counts = list(map(int, line.split()[1:]))
                row = functions.setdefault(fn, [0] * len(events))
                for k, c in enumerate(counts):
                    row[k] += c
    return events, totals, functions


def one(binary, args, index, work):
    args = list(args)
    if "--out" in args:
        k = args.index("--out") + 1
        args[k] = f"{args[k]}_{index}"
    out_file = os.path.join(work, f"cachegrind.{index}.out")
    log = os.path.join(work, f"run.{index}.log")
    cmd = ["valgrind", "--tool=cachegrind", "--cache-sim=yes", f"--cachegrind-out-file={out_file}", binary, *args]
    with open(log, "w") as f:
        status = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT).returncode
    if status != 0:
        sys.exit(f"cachegrind_counts.py: {binary} {' '.join(args)} exited with {status} (see {log})")
    return totals_and_functions(out_file)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--binary", action="append", required=True, help="a platoonsim binary (repeat: A, B, ...)")
    ap.add_argument("--out", required=True, help="CSV file to write")
    ap.add_argument("--functions", type=int, default=0, help="also the N functions with the most instructions")
    ap.add_argument("args", nargs=argparse.REMAINDER, help="-- then the platoonsim arguments")
    a = ap.parse_args()
    args = a.args[1:] if a.args[:1] == ["--"] else a.args
    if not args:
        ap.error("give the platoonsim arguments after --")
    if shutil.which("valgrind") is None:
        print("cachegrind_counts.py: valgrind not found (scripts/install_deps.sh installs it)", file=sys.stderr)
        sys.exit(2)
    for b in a.binary:
        if not os.access(b, os.X_OK):
            print(f"cachegrind_counts.py: --binary {b}: not an executable file", file=sys.stderr)
            sys.exit(2)
    with tempfile.TemporaryDirectory() as work, ThreadPoolExecutor(max_workers=2) as pool:
        results = list(pool.map(lambda ib: one(ib[1], args, ib[0], work), enumerate(a.binary)))
    with open(a.out, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["binary", "function", "instructions", "d1_read_misses", "d1_write_misses", "ll_misses",
                    "instructions_vs_first"])
        first = results[0][1]["Ir"]
        for b, (events, totals, functions) in zip(a.binary, results):
            ll = totals.get("DLmr", 0) + totals.get("DLmw", 0)
            w.writerow([b, "(all)", totals["Ir"], totals["D1mr"], totals["D1mw"], ll, f"{totals['Ir'] / first:.4f}"])
            ir = events.index("Ir")
            top = sorted(functions.items(), key=lambda kv: -kv[1][ir])[: a.functions]
            for name, row in top:
                c = dict(zip(events, row))
                w.writerow([b, re.sub(r"\s+", " ", name), c["Ir"], c.get("D1mr", 0), c.get("D1mw", 0),
                            c.get("DLmr", 0) + c.get("DLmw", 0), ""])
    with open(a.out) as f:
        print(f.read(), end="")


if __name__ == "__main__":
    main()
