"""Time-space diagram of the arterial's west-to-east direction at 50 % CACC, with the through
signal state at every stop line, from RESULTS/arterial_timespace.csv and
RESULTS/arterial_timespace_signals.csv."""
import os
from collections import defaultdict

from common import main, num, plt, read_csv, save

COLORS = {"G": "tab:green", "g": "tab:green", "y": "gold", "r": "tab:red"}
CLASS_COLORS = {"ordinary": "0.35", "cacc": "tab:blue", "acc": "tab:orange"}


def draw(results):
    traj = defaultdict(lambda: ([], [], None))
    for r in read_csv(os.path.join(results, "arterial_timespace.csv")):
        t, x, c = traj[r["trip"]]
        t.append(num(r["t"]))
        x.append(num(r["pos"]) / 1000.0)
        traj[r["trip"]] = (t, x, r["class"])
    fig, ax = plt.subplots(figsize=(11, 6))
    for t, x, c in traj.values():
        ax.plot(t, x, lw=0.5, color=CLASS_COLORS.get(c, "0.5"))
    # signal bars: one segment per sample, colored by state
    sig = defaultdict(list)
    for r in read_csv(os.path.join(results, "arterial_timespace_signals.csv")):
        sig[(r["node"], num(r["pos"]))].append((num(r["t"]), r["state"]))
    for (node, pos), samples in sig.items():
        start, state = samples[0]
        for t, s in samples[1:] + [(samples[-1][0] + 1.0, None)]:
            if s != state:
                ax.plot([start, t], [pos / 1000.0] * 2, color=COLORS.get(state, "0.7"), lw=3, solid_capstyle="butt")
                start, state = t, s
        ax.text(samples[0][0], pos / 1000.0 + 0.03, node, fontsize=7)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("position west to east (km)")
    ax.set_title("West-to-east trajectories at 50 % CACC (grey ordinary, blue CACC) and through signals")
    save(fig, results, "fig9_timespace")


if __name__ == "__main__":
    main(draw)
