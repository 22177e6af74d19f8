"""Paper Fig. 2: trajectories, speeds and accelerations of the first ten vehicles,
free road (left) and red light at 300 m (right). Reads trajectories/runs/*.trajectories.csv."""
from common import main, num, plt, read_csv, runs_matching, run_file, save


def draw(results):
    fig, axes = plt.subplots(3, 2, figsize=(9, 8), sharex=True)
    for col, downstream in enumerate(["free", "red"]):
        run = runs_matching(results, "trajectories", downstream=downstream)[0]
        rows = run_file(results, "trajectories", run, "trajectories.csv")
        by_vehicle = {}
        for r in rows:
            v = int(r["vehicle"])
            if v < 10:
                by_vehicle.setdefault(v, []).append(r)
        for v, rs in sorted(by_vehicle.items()):
            t = [num(r["t"]) for r in rs]
            for row, key in enumerate(["x", "v", "a"]):
                axes[row][col].plot(t, [num(r[key]) for r in rs], lw=0.9, label="vehicle %d" % (v + 1))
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
