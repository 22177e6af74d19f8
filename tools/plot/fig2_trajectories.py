"""Paper Fig. 2: trajectories, speeds and accelerations of the first ten vehicles,
free road (left) and red light at 300 m (right). Reads trajectories/runs/*.trajectories.csv."""
import csv
import os

from common import main, plt, runs_matching, save


def draw(results):
    fig, axes = plt.subplots(3, 2, figsize=(9, 8), sharex=True)
    for col, downstream in enumerate(["free", "red"]):
        run = runs_matching(results, "trajectories", downstream=downstream)[0]
        path = os.path.join(results, "trajectories", "runs", "%06d.trajectories.csv" % run)
        by_vehicle = {}  # vehicle -> (t, x, v, a) lists, first ten vehicles only
        with open(path, newline="") as f:
            reader = csv.reader(f)
            head = next(reader)
            it, iv, ix, ispeed, ia = (head.index(k) for k in ("t", "vehicle", "x", "v", "a"))
            for r in reader:
                vehicle = int(r[iv])
                if vehicle < 10:
                    cols = by_vehicle.setdefault(vehicle, ([], [], [], []))
                    for c, i in zip(cols, (it, ix, ispeed, ia)):
                        c.append(float(r[i]))
        for v, (t, x, speed, a) in sorted(by_vehicle.items()):
            for row, series in enumerate([x, speed, a]):
                axes[row][col].plot(t, series, lw=0.9, label="vehicle %d" % (v + 1))
        axes[0][col].axhline(0.0, color="black", lw=1.2)
        if downstream == "red":
            axes[0][col].axhline(300.0, color="red", lw=1.0)
        axes[0][col].set_title("free road" if downstream == "free" else "red light at 300 m")
        axes[0][col].set_ylabel("position (m)")
        axes[1][col].set_ylabel("speed (m/s)")
        axes[2][col].set_ylabel("acceleration (m/s²)")
        axes[2][col].set_xlabel("time (s)")
    axes[0][0].legend(fontsize=6, ncol=2)
    save(fig, results, "fig2_trajectories")


if __name__ == "__main__":
    main(draw)
