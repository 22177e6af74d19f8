#!/usr/bin/python3
"""The embedded coordinated arterial in SUMO and in platoonsim, side by side at several step sizes.

    tools/sumo/green_wave.py --out DIR [--classes FILE] [--steps 1,0.5,0.1] [--platoonsim BIN]
                             [--tolerance F] [--spread F]

Exports the arterial (`platoonsim export-sumo arterial --classes FILE`; default: the ordinary
class as IDM, tests/data/sumo/idm_ordinary.toml), builds its network with netconvert, and runs
tools/sumo/side_by_side.py on it with the same class file, so that both simulators drive the same
car-following model. Prints the through route (eb_0 -> eb_13, the movement the green wave
serves) and the all-trip mean per simulator and step (docs/sumo.md, "Side by side at several
step sizes").

With --tolerance F the exit status is 1 unless, at every step size, the through route's mean
duration and the all-trip mean are within F of SUMO's and no vehicle collided; with --spread S,
also unless platoonsim's through-route times at the step sizes are within S of each other.
Exit status 77 (skipped) where sumo or netconvert is not installed.
"""
import argparse
import csv
import os
import shutil
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
THROUGH = "eb_0->eb_13"


def fail(msg):
    print(f"green_wave.py: {msg}", file=sys.stderr)
    sys.exit(2)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True, type=Path)
    ap.add_argument("--classes", type=Path, default=ROOT / "tests" / "data" / "sumo" / "idm_ordinary.toml")
    ap.add_argument("--steps", default="1,0.5,0.1")
    ap.add_argument("--platoonsim", default=str(ROOT / "build" / "platoonsim"))
    ap.add_argument("--tolerance", type=float, default=None)
    ap.add_argument("--spread", type=float, default=None)
    a = ap.parse_args()
    if not shutil.which("sumo") or not shutil.which("netconvert"):
        print("green_wave.py: sumo or netconvert not installed, skipped", file=sys.stderr)
        sys.exit(77)
    if not a.classes.is_file():
        fail(f"--classes {a.classes}: no such file")
    a.out.mkdir(parents=True, exist_ok=True)
    exp = a.out / "export"
    shutil.rmtree(exp, ignore_errors=True)  # this script's own export, from an earlier call
    subprocess.run([a.platoonsim, "export-sumo", "arterial", "--classes", str(a.classes), "--out", str(exp)],
                   check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["netconvert", "-c", str(exp / "arterial.netccfg")], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    env = dict(os.environ, SUMO_HOME=os.environ.get("SUMO_HOME", "/usr/share/sumo"))
    sbs = a.out / "side_by_side"
    r = subprocess.run([sys.executable, str(HERE / "side_by_side.py"), str(exp / "run.sumocfg"), "--out", str(sbs),
                        "--steps", a.steps, "--classes", str(a.classes), "--platoonsim", a.platoonsim], env=env)
    if r.returncode != 0:
        fail(f"side_by_side.py failed (exit {r.returncode})")

    rows = list(csv.DictReader(open(sbs / "side_by_side.csv")))
    def value(table, sim, step, movement=""):
        for row in rows:
            if row["table"] == table and row["simulator"] == sim and float(row["step"]) == step and row["movement"] == movement:
                return float(row["duration"]), row
        fail(f"no {table} row for {sim} at {step} s {movement}")
    steps = [float(s) for s in a.steps.split(",")]
    bad, through = [], []
    print(f"\n{'step s':>6} {'through SUMO':>12} {'platoonsim':>10} {'ratio':>6} {'all SUMO':>9} {'platoonsim':>10} {'ratio':>6}")
    for dt in steps:
        ts, _ = value("movement", "SUMO", dt, THROUGH)
        tp, _ = value("movement", "platoonsim", dt, THROUGH)
        ms, _ = value("all", "SUMO", dt)
        mp, row = value("all", "platoonsim", dt)
        through.append(tp)
        print(f"{dt:>6g} {ts:>12.1f} {tp:>10.1f} {tp / ts:>6.3f} {ms:>9.1f} {mp:>10.1f} {mp / ms:>6.3f}")
        if a.tolerance is not None:
            if abs(tp / ts - 1) > a.tolerance:
                bad.append(f"{dt:g} s: through route {tp:.1f} s against SUMO's {ts:.1f} s")
            if abs(mp / ms - 1) > a.tolerance:
                bad.append(f"{dt:g} s: all-trip mean {mp:.1f} s against SUMO's {ms:.1f} s")
            if int(row["collisions"]) > 0:
                bad.append(f"{dt:g} s: {row['collisions']} collisions")
    spread = max(through) / min(through) - 1
    print(f"platoonsim's through route over the step sizes: {min(through):.1f}-{max(through):.1f} s ({100 * spread:.1f} %)")
    if a.spread is not None and spread > a.spread:
        bad.append(f"through route varies by {100 * spread:.1f} % over the step sizes")
    if bad:
        print("outside the tolerance:\n  " + "\n  ".join(bad))
        sys.exit(1)


if __name__ == "__main__":
    main()
