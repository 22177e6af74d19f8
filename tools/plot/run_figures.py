"""Figures of any run's outputs (docs/plots.md), and the drawing code that the figures of
`platoonsim reproduce` share with them:

- timespace(ax, trajectories, signals): trajectories along a path by class, with the signal
  state of every stop line on it (fig. 9 of reproduce; `platoonsim plot` for a run's own path);
- path_record(fcd, network, links): the time-space record along a chosen path of links, from a
  run's fcd.npz and network.json;
- travel_time_boxes(ax, groups): travel-time distributions (fig. 8; by class and origin-destination);
- platoon_sizes(ax, rows): platoons of each size over time (fig. 10).

    /usr/bin/python3 tools/plot/run_figures.py RUN_DIR OUT_DIR [--path L1,L2,...] [--ods N]

writes OUT_DIR/plot_timespace, plot_travel_times and plot_platoon_sizes (.png and .svg), those the
run's files allow, and prints one line per figure.
"""
import argparse
import json
import os
import sys
from collections import Counter, defaultdict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from common import num, plt, read_csv  # noqa: E402

STATE_COLORS = {"G": "tab:green", "g": "yellowgreen", "y": "gold", "Y": "gold", "r": "tab:red", "R": "tab:red"}
CLASS_COLORS = {"ordinary": "0.35", "cacc": "tab:blue", "acc": "tab:orange", "truck": "tab:brown"}


def timespace(ax, trajectories, signals, title=""):
    """trajectories: {key: (t list, pos list (m), class)}; signals: {(label, pos (m)): [(t, state)]}."""
    seen = set()
    for t, x, c in trajectories.values():
        label = c if c not in seen else None
        seen.add(c)
        ax.plot(t, [p / 1000.0 for p in x], lw=0.5, color=CLASS_COLORS.get(c, "tab:purple"), label=label)
    for (label, pos), samples in signals.items():
        if not samples:
            continue
        start, state = samples[0]
        for t, s in samples[1:] + [(samples[-1][0] + 1.0, None)]:
            if s != state:
                ax.plot([start, t], [pos / 1000.0] * 2, color=STATE_COLORS.get(state, "0.7"), lw=3,
                        solid_capstyle="butt")
                start, state = t, s
        ax.text(samples[0][0], pos / 1000.0 + 0.01, label, fontsize=7)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("position along the path (km)")
    if title:
        ax.set_title(title)
    if seen:
        ax.legend(fontsize=7, loc="upper left")


def record_from_csv(trajectories_csv, signals_csv):
    """The time-space record a scenario's own path wrote (trajectories.csv, signals.csv)."""
    traj = defaultdict(lambda: ([], [], None))
    for r in read_csv(trajectories_csv):
        t, x, _ = traj[r["trip"]]
        t.append(num(r["t"]))
        x.append(num(r["pos"]))
        traj[r["trip"]] = (t, x, r["class"])
    sig = defaultdict(list)
    for r in read_csv(signals_csv):
        sig[(r["node"], num(r["pos"]))].append((num(r["t"]), r["state"]))
    return traj, sig


def path_record(fcd, network, links):
    """Trajectories and signal states along `links` (link ids, in order) from fcd.npz and
    network.json: position along the path is each link's offset plus the position on its lane;
    a junction lane between two links of the path lies between them (the longest such lane sets
    the junction's length on the path)."""
    lanes = network["lanes"]
    link_of = [lane["link"] for lane in lanes]
    # a scenario file's link with a turn pocket is two links in the network: L, then L.pocket
    known = set(link_of)
    links = [piece for link in links for piece in ([link, link + ".pocket"] if link + ".pocket" in known else [link])]
    index = {link: k for k, link in enumerate(links)}
    length = {}
    for lane in lanes:
        if lane["link"] in index:
            length[lane["link"]] = max(length.get(lane["link"], 0.0), lane["length"])
    missing = [link for link in links if link not in length]
    if missing:
        raise SystemExit(f"--path: no link {', '.join(missing)} in network.json")
    # junction lanes from link k to link k + 1 of the path, and the junction's length
    junction = {}
    gap = [0.0] * len(links)
    for q, lane in enumerate(lanes):
        if lane.get("internal") and "from" in lane and "to" in lane:
            a, b = link_of[lane["from"]], link_of[lane["to"]]
            if a in index and b in index and index[b] == index[a] + 1:
                junction[q] = index[a]
                gap[index[a]] = max(gap[index[a]], lane["length"])
    offset, at = [], 0.0
    for k, link in enumerate(links):
        offset.append(at)
        at += length[link] + gap[k]
    lane_offset, lane_scale = {}, {}
    for q, lane in enumerate(lanes):
        if not lane.get("internal") and lane["link"] in index:
            lane_offset[q], lane_scale[q] = offset[index[lane["link"]]], 1.0
        elif q in junction:
            k = junction[q]
            lane_offset[q] = offset[k] + length[links[k]]
            lane_scale[q] = gap[k] / lane["length"] if lane["length"] > 0 else 0.0
    traj = defaultdict(lambda: ([], [], None))
    names = fcd["class_names"]
    for r in range(fcd["t"].size):
        q = int(fcd["lane"][r])
        if q not in lane_offset:
            continue
        v = int(fcd["vehicle"][r])
        t, x, _ = traj[v]
        t.append(float(fcd["t"][r]))
        x.append(lane_offset[q] + lane_scale[q] * float(fcd["pos"][r]))
        traj[v] = (t, x, str(names[fcd["class"][r]]))
    # the stop lines of the movements along the path, their states from the signal changes
    sig = {}
    for s in network["stop_lines"]:
        a, b = link_of[s["lane"]], link_of[s["to"]] if "to" in s else None
        if a in index and b in index and index[b] == index[a] + 1:
            pos = offset[index[a]] + length[a]
            label = network["signals"][s["signal"]]
            samples = [(float(t), str(st)[s["link_index"]]) for t, i, st in
                       zip(fcd["signal_t"], fcd["signal_id"], fcd["signal_state"]) if i == s["signal"]]
            sig.setdefault((label, pos), samples)
    return traj, sig


def travel_time_boxes(ax, groups, ylabel="travel time (s)"):
    """groups: [(label, travel times)]: one box each, the mean marked."""
    groups = [(label, tt) for label, tt in groups if tt]
    if not groups:
        return
    ax.boxplot([tt for _, tt in groups], labels=[label for label, _ in groups], showmeans=True)
    ax.set_ylabel(ylabel)
    ax.tick_params(axis="x", labelsize=7)


def platoon_sizes(ax, rows, title=""):
    """rows of platoon_sizes.csv: t, size_1, size_2, ... (platoons of each size)."""
    cols = [c for c in rows[0].keys() if c.startswith("size_") and c != "size_1"] if rows else []
    t = [num(r["t"]) for r in rows]
    for col in cols:
        ax.plot(t, [num(r[col]) for r in rows], lw=0.7, label=col.replace("size_", "size "))
    ax.set_xlabel("time (s)")
    ax.set_ylabel("platoons")
    if cols:
        ax.legend(fontsize=7, ncol=2)
    if title:
        ax.set_title(title)


def save_to(fig, out_dir, name):
    fig.tight_layout()
    written = []
    for ext in ("png", "svg"):
        path = os.path.join(out_dir, f"{name}.{ext}")
        fig.savefig(path)
        written.append(path)
    plt.close(fig)
    print(f"{name}: " + ", ".join(os.path.basename(p) for p in written))


def plot_run(run, out, path=None, ods=6):
    os.makedirs(out, exist_ok=True)
    summary = {}
    if os.path.exists(os.path.join(run, "summary.json")):
        with open(os.path.join(run, "summary.json")) as f:
            summary = json.load(f)
    name = summary.get("scenario", os.path.basename(os.path.normpath(run)))

    # the time-space diagram: of --path from the FCD, else of the scenario's own path
    if path:
        if not os.path.exists(os.path.join(run, "fcd.npz")):
            raise SystemExit(f"--path needs the FCD output: {run}/fcd.npz not found (run with --fcd)")
        import numpy as np
        with np.load(os.path.join(run, "fcd.npz")) as fcd, open(os.path.join(run, "network.json")) as f:
            traj, sig = path_record({k: fcd[k] for k in fcd.files}, json.load(f), path)
        title = f"{name}: " + " → ".join(path)
    elif os.path.exists(os.path.join(run, "trajectories.csv")):
        traj, sig = record_from_csv(os.path.join(run, "trajectories.csv"), os.path.join(run, "signals.csv"))
        title = f"{name}: the scenario's time-space path"
    else:
        traj, title = None, ""
        print("timespace: not drawn (no trajectories.csv; give --path with a run recorded with --fcd)")
    if traj is not None:
        fig, ax = plt.subplots(figsize=(11, 6))
        timespace(ax, traj, sig, title)
        save_to(fig, out, "plot_timespace")

    # travel times by class, and by origin-destination for the most frequent pairs
    trips = read_csv(os.path.join(run, "trips.csv"))
    if trips:
        fig, axes = plt.subplots(1, 2, figsize=(13, 4.5), gridspec_kw={"width_ratios": [1, 3]})
        by_class = defaultdict(list)
        for r in trips:
            by_class[r["class"]].append(num(r["travel_time"]))
        travel_time_boxes(axes[0], sorted(by_class.items()))
        axes[0].set_title("by class")
        top = [od for od, _ in Counter((r["origin"], r["destination"]) for r in trips).most_common(ods)]
        groups = []
        for od in top:
            for cls in sorted(by_class):
                tt = [num(r["travel_time"]) for r in trips if (r["origin"], r["destination"]) == od and r["class"] == cls]
                groups.append((f"{od[0]}→{od[1]}\n{cls}", tt))
        travel_time_boxes(axes[1], groups)
        axes[1].set_title(f"by origin-destination (the {len(top)} most frequent) and class")
        fig.suptitle(f"{name}: travel times of {len(trips)} arrived trips")
        save_to(fig, out, "plot_travel_times")
    else:
        print("travel_times: not drawn (no arrived trips)")

    if os.path.exists(os.path.join(run, "platoon_sizes.csv")):
        fig, ax = plt.subplots(figsize=(9, 4))
        platoon_sizes(ax, read_csv(os.path.join(run, "platoon_sizes.csv")), f"{name}: platoons by size")
        save_to(fig, out, "plot_platoon_sizes")
    else:
        print("platoon_sizes: not drawn (platoons were off)")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run")
    ap.add_argument("out")
    ap.add_argument("--path", help="links of the time-space diagram, comma-separated, in driving order")
    ap.add_argument("--ods", type=int, default=6)
    args = ap.parse_args()
    if not os.path.exists(os.path.join(args.run, "trips.csv")):
        raise SystemExit(f"{args.run}: no trips.csv; give the --out folder of `platoonsim run`")
    plot_run(args.run, args.out, args.path.split(",") if args.path else None, args.ods)


if __name__ == "__main__":
    main()
