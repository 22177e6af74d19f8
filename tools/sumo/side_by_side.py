#!/usr/bin/env python3
"""Run one SUMO configuration in SUMO and in platoonsim at several step sizes, side by side.

    tools/sumo/side_by_side.py CONFIG.sumocfg --out DIR [--steps 1,0.5,0.1] [--end S]
                               [--classes FILE] [--platoonsim BIN] [--sumo BIN] [--movements N]
                               [--internal] [--no-edges]

For every step size the configuration is copied into DIR/step_<dt>/ with that step length (the
input files are referred to where they are: nothing is written beside them), then
  sumo -c DIR/step_<dt>/run.sumocfg         -> DIR/step_<dt>/sumo/       (tripinfo.xml, fcd.xml)
  platoonsim run DIR/step_<dt>/run.sumocfg  -> DIR/step_<dt>/platoonsim/ (tripinfo.xml, fcd.xml)
Both simulators read the same files. The table (docs/sumo.md, "Side by side at several step
sizes") gives per simulator and step: arrivals, mean duration, departDelay, waiting time and
time loss over the trips that arrived, collisions and teleports; then the N busiest movements
(first edge -> last edge) with their mean durations, the N origins (first edges) whose
arrivals differ most from SUMO's at the same step, with their mean departDelay, and per edge the
mean time from a vehicle's first FCD record on it to its first record on the next edge (internal edges, ':...',
are edges of their own, listed with --internal; both simulators record every --fcd-period s,
default 1); last, per step, how closely the per-edge times agree (edge_agreement) and the
edges that differ most. Everything is also written to DIR/side_by_side.csv.
Needs only the Python standard library, sumo and platoonsim.
"""
import argparse
import collections
import csv
import json
import math
import shutil
import statistics
import subprocess
import sys
import time
import xml.etree.ElementTree as ET
from pathlib import Path


def fail(msg):
    sys.exit(f"side_by_side.py: {msg}")


def run(cmd, log):
    start = time.monotonic()
    with open(log, "w") as f:
        r = subprocess.run([str(c) for c in cmd], stdout=f, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        fail(f"{' '.join(map(str, cmd))} failed (exit {r.returncode}), see {log}")
    return time.monotonic() - start


def step_config(cfg, dt, end, out):
    """A copy of the configuration with step-length dt (and end), input paths made absolute."""
    root = ET.parse(cfg).getroot()
    for opt in root.iterfind("input/*"):
        if opt.get("value") is not None:
            opt.set("value", ",".join(str((cfg.parent / p.strip()).resolve())
                                      for p in opt.get("value").split(",") if p.strip()))
    time_sec = root.find("time")
    if time_sec is None:
        time_sec = ET.SubElement(root, "time")
    for key, val in (("step-length", dt), ("end", end)):
        if val is None:
            continue
        e = time_sec.find(key)
        if e is None:
            e = ET.SubElement(time_sec, key)
        e.set("value", str(val))
    # the outputs are the tool's own; sumo-gui's settings file (Bologna's) is looked for by
    # sumo too, where the copy is
    for sec in ("output", "report", "gui_only"):
        for e in root.findall(sec):
            root.remove(e)
    out.mkdir(parents=True, exist_ok=True)
    path = out / "run.sumocfg"
    ET.ElementTree(root).write(path)
    return path


def edge_of(lane):
    return lane.rsplit("_", 1)[0]


def tripinfos(path):
    rows = []
    for t in ET.parse(path).getroot().iter("tripinfo"):
        rows.append({
            "id": t.get("id"),
            "from": edge_of(t.get("departLane", "")),
            "to": edge_of(t.get("arrivalLane", "")),
            **{k: float(t.get(k, "nan")) for k in ("duration", "departDelay", "waitingTime", "timeLoss")},
        })
    return rows


def sumo_counts(log):
    """Collisions and teleports from SUMO's log."""
    text = Path(log).read_text(errors="replace")
    coll = text.count("collision with vehicle")
    tele = text.count("Teleporting vehicle")
    return coll, tele


def edge_times(path):
    """Mean time per edge from a vehicle's first FCD record on it to its first on the next edge."""
    last = {}  # vehicle -> (edge, time of its first record there)
    sums = collections.defaultdict(lambda: [0.0, 0])
    t = 0.0
    for _, e in ET.iterparse(path, events=("start",)):
        if e.tag == "timestep":
            t = float(e.get("time"))
        elif e.tag == "vehicle":
            v, edge = e.get("id"), edge_of(e.get("lane", ""))
            prev = last.get(v)
            if prev is None or prev[0] != edge:
                if prev is not None:
                    acc = sums[prev[0]]
                    acc[0] += t - prev[1]
                    acc[1] += 1
                last[v] = (edge, t)
        e.clear()
    return {k: s / n for k, (s, n) in sums.items() if n > 0}


def mean(xs):
    return statistics.fmean(xs) if xs else float("nan")


MIN_EDGE_TIME = 5.0  # s: shorter mean edge times are mostly rounding to the FCD period


def edge_agreement(ref, ours, min_time=MIN_EDGE_TIME, worst=5):
    """How closely per-edge times agree: the mean of |ln(ours / ref)| over the normal edges (not
    ':...') that both timed, SUMO's mean above min_time s, and the `worst` edges by absolute
    difference as (edge, ref s, ours s). An all-trip mean can agree by cancellation; this number
    cannot."""
    common = [e for e in ref if not e.startswith(":") and e in ours and ref[e] > min_time and ours[e] > 0.0]
    score = mean([abs(math.log(ours[e] / ref[e])) for e in common])
    largest = sorted(common, key=lambda e: -abs(ours[e] - ref[e]))[:worst]
    return len(common), score, [(e, ref[e], ours[e]) for e in largest]


def origin_differences(ref, ours, worst):
    """Per origin (a trip's first edge): the `worst` origins whose arrivals differ most between
    two lists of trips (tripinfos), as (edge, arrived in ref, arrived in ours, mean departDelay in
    ref, in ours), largest difference first (ties by edge). Entries held back at the origin show
    here, where an all-trip count or mean would spread them."""
    def delays_by_origin(trips):  # an origin's arrivals are the length of its list
        delay = collections.defaultdict(list)
        for x in trips:
            delay[x["from"]].append(x["departDelay"])
        return delay
    d_ref, d_ours = delays_by_origin(ref), delays_by_origin(ours)
    origins = sorted(set(d_ref) | set(d_ours), key=lambda e: (-abs(len(d_ours[e]) - len(d_ref[e])), e))[:worst]
    return [(e, len(d_ref[e]), len(d_ours[e]), mean(d_ref[e]), mean(d_ours[e])) for e in origins]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("config", type=Path)
    ap.add_argument("--out", required=True, type=Path)
    ap.add_argument("--steps", default="1,0.5,0.1", help="step lengths in s, comma-separated")
    ap.add_argument("--end", type=float, default=None, help="end of the run, s (default: the configuration's)")
    ap.add_argument("--platoonsim", default="build/platoonsim")
    ap.add_argument("--classes", help="class file for platoonsim (the classes a vType names by platoonsim.class)")
    ap.add_argument("--sumo", default="sumo")
    ap.add_argument("--movements", type=int, default=6,
                    help="how many of the busiest movements, and of the origins that differ most, to list")
    ap.add_argument("--fcd-period", default="1", help="s between two FCD records (both simulators)")
    ap.add_argument("--internal", action="store_true",
                    help="list the junctions' internal edges (':...') in the per-edge table too")
    ap.add_argument("--no-edges", action="store_true",
                    help="no FCD output and no per-edge table (a city's FCD takes longer to read than to run)")
    a = ap.parse_args()
    if shutil.which(a.sumo) is None:
        print(f"side_by_side.py: {a.sumo} is not installed (scripts/install_deps.sh installs Debian's sumo)")
        sys.exit(77)
    if not a.config.is_file():
        fail(f"{a.config}: no such configuration")
    try:
        steps = [float(s) for s in a.steps.split(",")]
    except ValueError:
        fail(f"--steps {a.steps}: not a list of numbers")
    if not steps or any(not (0.0 < s <= 10.0) for s in steps):
        fail(f"--steps {a.steps}: each step must be in (0, 10] s")

    results = {}  # (sim, dt) -> dict
    for dt in steps:
        d = a.out / f"step_{dt:g}"
        cfg = step_config(a.config, dt, a.end, d)
        (d / "sumo").mkdir(exist_ok=True)
        wall_s = run([a.sumo, "-c", cfg, "--tripinfo-output", d / "sumo" / "tripinfo.xml",
                      *([] if a.no_edges else ["--fcd-output", d / "sumo" / "fcd.xml", "--device.fcd.period", a.fcd_period]),
                      "--no-step-log", "true", "--duration-log.statistics", "true"], d / "sumo" / "log.txt")
        coll, tele = sumo_counts(d / "sumo" / "log.txt")
        results[("SUMO", dt)] = {"wall": wall_s, "trips": tripinfos(d / "sumo" / "tripinfo.xml"),
                                 "collisions": coll, "teleports": tele,
                                 "edges": {} if a.no_edges else edge_times(d / "sumo" / "fcd.xml")}
        ps_out = d / "platoonsim"
        shutil.rmtree(ps_out, ignore_errors=True)  # this script's own output folder, from an earlier call
        wall_p = run([a.platoonsim, "run", cfg, "--out", ps_out, "--json"]
                     + ([] if a.no_edges else ["--fcd", "--fcd-period", a.fcd_period])
                     + (["--classes", a.classes] if a.classes else []),
                     d / "platoonsim.log")
        summary = json.loads((ps_out / "summary.json").read_text())
        # what platoonsim does not simulate as written (a vType run as one of its classes is
        # a different car-following model than SUMO's): once, before the table
        warned = (ps_out / "warnings.txt").read_text().strip() if (ps_out / "warnings.txt").is_file() else ""
        if warned and dt == steps[0]:
            print(f"platoonsim warnings (also in {ps_out / 'warnings.txt'}):\n{warned}\n", file=sys.stderr)
        results[("platoonsim", dt)] = {"wall": wall_p, "trips": tripinfos(ps_out / "tripinfo.xml"),
                                       "collisions": summary.get("collisions", 0),
                                       "teleports": summary.get("teleports", 0),
                                       "edges": {} if a.no_edges else edge_times(ps_out / "fcd.xml")}

    rows = []
    print(f"{'simulator':<11} {'step s':>6} {'wall s':>7} {'arrived':>7} {'duration':>9} {'departDelay':>11} "
          f"{'waiting':>8} {'timeLoss':>8} {'collisions':>10} {'teleports':>9}")
    for (sim, dt), r in results.items():
        t = r["trips"]
        row = {"simulator": sim, "step": dt, "wall_s": round(r["wall"], 3), "arrived": len(t),
               "duration": mean([x["duration"] for x in t]), "departDelay": mean([x["departDelay"] for x in t]),
               "waitingTime": mean([x["waitingTime"] for x in t]), "timeLoss": mean([x["timeLoss"] for x in t]),
               "collisions": r["collisions"], "teleports": r["teleports"]}
        rows.append({"table": "all", "movement": "", **row})
        print(f"{sim:<11} {dt:>6g} {row['wall_s']:>7.2f} {row['arrived']:>7} {row['duration']:>9.2f} "
              f"{row['departDelay']:>11.2f} {row['waitingTime']:>8.2f} {row['timeLoss']:>8.2f} "
              f"{row['collisions']:>10} {row['teleports']:>9}")

    # the busiest movements, by SUMO's trips at the first step
    ref = results[("SUMO", steps[0])]["trips"]
    busiest = [m for m, _ in collections.Counter((x["from"], x["to"]) for x in ref).most_common(a.movements)]
    print("\nmean duration per movement (trips that arrived), s")
    head = " ".join(f"{s}@{dt:g}".rjust(14) for (s, dt) in results)
    print(f"{'movement':<28} {head}")
    for m in busiest:
        cells = []
        for (sim, dt), r in results.items():
            ds = [x["duration"] for x in r["trips"] if (x["from"], x["to"]) == m]
            v = mean(ds)
            cells.append(f"{v:8.1f} ({len(ds):>4})")
            rows.append({"table": "movement", "movement": f"{m[0]}->{m[1]}", "simulator": sim, "step": dt,
                         "arrived": len(ds), "duration": v})
        print(f"{m[0] + '->' + m[1]:<28} {' '.join(c.rjust(14) for c in cells)}")

    # the origins whose arrivals differ most from SUMO's, per step
    print("\norigins whose arrivals differ most from SUMO's: arrived and mean departDelay (s), SUMO / platoonsim")
    for dt in steps:
        diffs = origin_differences(results[("SUMO", dt)]["trips"], results[("platoonsim", dt)]["trips"], a.movements)
        for e, n_ref, n_ours, d_ref, d_ours in diffs:
            for sim, n, d in (("SUMO", n_ref, d_ref), ("platoonsim", n_ours, d_ours)):
                rows.append({"table": "origin", "movement": e, "simulator": sim, "step": dt, "arrived": n,
                             "departDelay": d})
        print(f"step {dt:g} s: " + ", ".join(f"{e} {n_ref} / {n_ours} ({d_ref:.1f} / {d_ours:.1f} s)"
                                            for e, n_ref, n_ours, d_ref, d_ours in diffs))

    edges = sorted(set().union(*(r["edges"].keys() for r in results.values())))
    if edges:
        print("\nmean time per edge, s (FCD: first record on the edge to the first on the next)")
    for e in edges:
        if e.startswith(":") and not a.internal:
            continue
        cells = []
        for (sim, dt), r in results.items():
            v = r["edges"].get(e, float("nan"))
            cells.append(f"{v:14.1f}")
            rows.append({"table": "edge", "movement": e, "simulator": sim, "step": dt, "duration": v})
        print(f"{e:<28} {' '.join(cells)}")

    # per-edge agreement with SUMO at the same step
    if edges:
        print("\nper-edge agreement with SUMO at the same step: mean |ln(platoonsim / SUMO)| over the edges"
              f" SUMO takes more than {MIN_EDGE_TIME:g} s on, and the largest differences (SUMO / platoonsim, s)")
        for dt in steps:
            n, score, largest = edge_agreement(results[("SUMO", dt)]["edges"], results[("platoonsim", dt)]["edges"])
            rows.append({"table": "edge_agreement", "movement": "", "simulator": "platoonsim", "step": dt,
                         "edges": n, "agreement": score})
            worst = ", ".join(f"{e} {r:.1f} / {o:.1f}" for e, r, o in largest)
            print(f"step {dt:g} s: {n} edges, {score:.3f}; {worst}")

    keys = ["table", "movement", "simulator", "step", "wall_s", "arrived", "duration", "departDelay",
            "waitingTime", "timeLoss", "collisions", "teleports", "edges", "agreement"]
    with open(a.out / "side_by_side.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    print(f"\nwrote {a.out / 'side_by_side.csv'}")


if __name__ == "__main__":
    main()
