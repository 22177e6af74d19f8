"""Paper Fig. 7: vehicles per minute against the ACC / CACC share, free road and red light:
median and quartiles of the random queues under both presets, with the equilibrium curve
of eqs. 15-16. Reads mixed_queues.csv and equilibrium_curves.csv."""
import os

from common import main, num, plt, read_csv, save


def draw(results):
    cases = read_csv(os.path.join(results, "mixed_queues.csv"))
    curves = read_csv(os.path.join(results, "equilibrium_curves.csv"))
    fig, axes = plt.subplots(2, 2, figsize=(9, 7), sharex=True)
    for row, equipped in enumerate(["acc", "cacc"]):
        for col, downstream in enumerate(["free", "red"]):
            ax = axes[row][col]
            eq = [c for c in curves if c["equipped"] == equipped]
            key = "free_veh_min" if downstream == "free" else "red_veh_min"
            ax.plot([100 * num(c["lambda"]) for c in eq], [num(c[key]) for c in eq], color="red", lw=1,
                    label="equilibrium (eq. %s)" % ("15" if downstream == "free" else "16"))
            for preset, style in (("paper-table", {"color": "black", "marker": "o"}),
                                  ("paper-printed", {"color": "tab:gray", "marker": "s", "ls": "--"})):
                rows = [c for c in cases if c["equipped"] == equipped and c["downstream"] == downstream
                        and c["preset"] == preset]
                rows.sort(key=lambda c: num(c["penetration"]))
                x = [num(c["penetration"]) for c in rows]
                med = [num(c["median"]) for c in rows]
                lo = [m - num(c["q1"]) for m, c in zip(med, rows)]
                hi = [num(c["q3"]) - m for m, c in zip(med, rows)]
                ax.errorbar(x, med, yerr=[lo, hi], capsize=3, ms=4, lw=1, label="median, " + preset, **style)
            ax.set_title("%s, %s" % (equipped.upper(), "free road" if downstream == "free" else "red light at 300 m"))
            ax.set_ylabel("vehicles in the first minute")
            if row == 1:
                ax.set_xlabel("share of equipped vehicles (%)")
    axes[0][0].legend(fontsize=7)
    save(fig, results, "fig7_throughput")


if __name__ == "__main__":
    main(draw)
