#!/usr/bin/python3
"""Two left turners and one gap in the oncoming stream, in SUMO and in platoonsim, side by side.

    tools/sumo/left_turn_gaps.py --out DIR [--gaps 5,6,7,8,11] [--steps 1,0.5,0.1,0.05]
                                 [--platoonsim BIN] [--sumo BIN]

On the junction of tests/data/sumo/left_turn_junction.net.xml (left_turn_capacity.py's, made by
its netconvert call; docs/sumo.md, "Left turns against oncoming traffic"), two left turners
stand 8 m apart near the line from the south (departPos 380 and 372, at rest), and through
vehicles come from the north at 13.89 m/s, three and three, 3 s apart but for one gap of G s
between the third and the fourth. Krauss without dawdling or speed spread. The fast test
JunctionWaitPoint.ALeftTurnerBehindAnotherYieldsWhereItsLeaderPassed runs G = 7 s with a fourth
through vehicle after the gap.

Prints per gap and step length the time each turner passes its wait point (SUMO's internal
junction), SUMO / platoonsim, from the FCD of both at every step; DIR/left_turn_gaps.csv holds
the same. Exit status 77 (skipped) where sumo is not installed, 2 on a bad argument.
"""
import argparse
import csv
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent.parent
NET = ROOT / "tests" / "data" / "sumo" / "left_turn_junction.net.xml"
FIRST_STAGE, SECOND_STAGE, EXIT = ":C_3_0", ":C_6_0", "cw_0"  # the left turn's lanes in NET
SPEED = 13.89  # m/s, the through vehicles'


def fail(msg):
    print(f"left_turn_gaps.py: {msg}", file=sys.stderr)
    sys.exit(2)


def numbers(text, what):
    try:
        values = [float(x) for x in text.split(",") if x.strip()]
    except ValueError:
        fail(f"--{what} {text!r}: not a comma-separated list of numbers")
    if not values or any(not v > 0 for v in values):
        fail(f"--{what} {text!r}: give numbers above 0")
    return values


def demand(gap):
    """The route file: the two turners, three through vehicles, the gap, three more."""
    first = [330.0 - k * SPEED * 3.0 for k in range(3)]
    after = first[-1] - SPEED * gap
    through = first + [after - k * SPEED * 3.0 for k in range(3)]
    if through[-1] < 0.0:
        fail(f"--gaps {gap:g}: the through vehicles would not fit on their 392.8 m edge (at most 11.7 s)")
    rows = "".join(f'  <trip id="T{k}" type="car" depart="0" departPos="{p:.2f}" departSpeed="{SPEED}" '
                   'from="nc" to="cs"/>\n' for k, p in enumerate(through))
    return ("<routes>\n"
            '  <vType id="car" accel="2.6" decel="4.5" sigma="0" speedDev="0" length="5" minGap="2.5" '
            'maxSpeed="70"/>\n'
            '  <trip id="L1" type="car" depart="0" departPos="380" departSpeed="0" from="sc" to="cw"/>\n'
            '  <trip id="L2" type="car" depart="0" departPos="372" departSpeed="0" from="sc" to="cw"/>\n'
            + rows + "</routes>\n")


def passed(fcd, first_stage_length):
    """When L1 and L2 first stand beyond the wait point: on the second stage or after it, or
    beyond the first stage's length on a first-stage lane that holds both stages."""
    when = {}
    for ts in ET.parse(fcd).getroot().iter("timestep"):
        for v in ts.iter("vehicle"):
            vid, lane = v.get("id"), v.get("lane")
            if vid in when or vid not in ("L1", "L2"):
                continue
            if lane in (SECOND_STAGE, EXIT) or (lane == FIRST_STAGE and float(v.get("pos")) > first_stage_length):
                when[vid] = float(ts.get("time"))
    return when.get("L1"), when.get("L2")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True, type=Path)
    ap.add_argument("--gaps", default="5,6,7,8,11")
    ap.add_argument("--steps", default="1,0.5,0.1,0.05")
    ap.add_argument("--platoonsim", default=str(ROOT / "build" / "platoonsim"))
    ap.add_argument("--sumo", default="sumo")
    a = ap.parse_args()
    gaps, steps = numbers(a.gaps, "gaps"), numbers(a.steps, "steps")
    if not shutil.which(a.sumo):
        print("left_turn_gaps.py: sumo not installed, skipped", file=sys.stderr)
        sys.exit(77)
    if not Path(a.platoonsim).is_file():
        fail(f"--platoonsim {a.platoonsim}: no such file (build it first)")
    first_stage_length = next(float(l.get("length")) for l in ET.parse(NET).getroot().iter("lane")
                              if l.get("id") == FIRST_STAGE)
    env = dict(os.environ, SUMO_HOME=os.environ.get("SUMO_HOME", "/usr/share/sumo"))
    a.out.mkdir(parents=True, exist_ok=True)
    rows = []
    print(f"{'gap s':>5} {'step s':>6} | {'first SUMO':>10} {'platoonsim':>10} | {'second SUMO':>11} {'platoonsim':>10}")
    for gap in gaps:
        for dt in steps:
            case = a.out / f"gap{gap:g}_step{dt:g}"
            case.mkdir(exist_ok=True)
            (case / "demand.rou.xml").write_text(demand(gap))
            (case / "run.sumocfg").write_text(
                f'<configuration><input><net-file value="{NET}"/><route-files value="demand.rou.xml"/></input>'
                f'<time><begin value="0"/><end value="120"/><step-length value="{dt:g}"/></time></configuration>\n')
            subprocess.run([a.sumo, "-c", str(case / "run.sumocfg"), "--fcd-output", str(case / "sumo_fcd.xml"),
                            "--no-step-log", "--no-warnings"], check=True, stdout=subprocess.DEVNULL, env=env)
            subprocess.run([a.platoonsim, "run", str(case / "run.sumocfg"), "--fcd", "--fcd-period", f"{dt:g}",
                            "--out", str(case / "platoonsim")], check=True, stdout=subprocess.DEVNULL,
                           stderr=subprocess.DEVNULL)
            s = passed(case / "sumo_fcd.xml", first_stage_length)
            p = passed(case / "platoonsim" / "fcd.xml", first_stage_length)
            show = lambda t: f"{t:.2f}" if t is not None else "-"
            print(f"{gap:>5g} {dt:>6g} | {show(s[0]):>10} {show(p[0]):>10} | {show(s[1]):>11} {show(p[1]):>10}")
            rows.append({"gap": gap, "step": dt, "first_sumo": s[0], "first_platoonsim": p[0],
                         "second_sumo": s[1], "second_platoonsim": p[1]})
    with open(a.out / "left_turn_gaps.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print(f"\nwrote {a.out / 'left_turn_gaps.csv'}")


if __name__ == "__main__":
    main()
