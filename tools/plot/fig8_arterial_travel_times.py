"""Travel times on the arterial's west-to-east through route by share, from
RESULTS/arterial_trips_<equipped>_<share>_r<replicate>.csv (all replicates pooled): the
distributions behind table4.csv (drawn by run_figures.travel_time_boxes, as `platoonsim plot`)."""
import glob
import os

from common import main, num, plt, read_csv, save
from run_figures import travel_time_boxes

FROM, TO = "eb_0", "eb_13"


def draw(results):
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, eq in zip(axes, ["acc", "cacc"]):
        groups = []
        for share in [0, 25, 50, 75]:
            name = "arterial_trips_none_0_r*.csv" if share == 0 else f"arterial_trips_{eq}_{share}_r*.csv"
            rows = [r for f in sorted(glob.glob(os.path.join(results, name))) for r in read_csv(f)
                    if r["origin"] == FROM and r["destination"] == TO]
            for cls, flag in [("ordinary", "0"), ("equipped", "1")]:
                tt = [num(r["travel_time"]) for r in rows if r["equipped"] == flag]
                groups.append((f"{share}%\n{cls[:3]}", tt))
        travel_time_boxes(ax, groups, "")
        ax.set_title(f"{eq.upper()} share")
        ax.set_xlabel("share, class")
    axes[0].set_ylabel("travel time west to east (s)")
    save(fig, results, "fig8_arterial_travel_times")


if __name__ == "__main__":
    main(draw)
