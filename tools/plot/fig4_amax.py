"""Paper Fig. 4: stop-bar flows for a_max 0.8, 1.5 and 2.5 m/s^2, free road (left) and red
light (right), preset paper-table. Reads table2/runs.csv and its detector files."""
from common import column, main, plt, runs_matching, run_file, save


def draw(results):
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6), sharey=True)
    for ax, downstream in zip(axes, ["free", "red"]):
        for a_max in (0.8, 1.5, 2.5):
            run = runs_matching(results, "table2", preset="paper-table", a_max=a_max, downstream=downstream)[0]
            det = run_file(results, "table2", run, "detector.csv")
            ax.plot(column(det, "t"), column(det, "flow"), marker=".", lw=0.8, label="a_max = %g m/s²" % a_max)
        ax.axhline(1440, color="red", lw=0.8)
        ax.set_title("free road" if downstream == "free" else "red light at 300 m")
        ax.set_xlabel("time of crossing (s)")
    axes[0].set_ylabel("flow (veh/h)")
    axes[0].legend(fontsize=7)
    save(fig, results, "fig4_amax")


if __name__ == "__main__":
    main(draw)
