"""Platoon management (docs/platoons.md), from RESULTS/platoon_queues.csv, RESULTS/platoon_events.csv
and RESULTS/arterial_platoon_sizes.csv."""
import os
from collections import Counter

from common import main, num, plt, read_csv, save
from run_figures import platoon_sizes


def draw(results):
    fig, axes = plt.subplots(1, 3, figsize=(15, 4))
    # queue discharge: CACC law vs platoons, by share
    rows = read_csv(os.path.join(results, "platoon_queues.csv"))
    ax = axes[0]
    for down, style in [("free", "-"), ("red", "--")]:
        for plat, marker in [("off", "o"), ("on", "s")]:
            pts = sorted((num(r["penetration"]), num(r["median"])) for r in rows
                         if r["downstream"] == down and r["platoons"] == plat)
            ax.plot([p for p, _ in pts], [m for _, m in pts], style, marker=marker,
                    label=f"{down}, {'platoons' if plat == 'on' else 'CACC law'}")
    ax.set_xlabel("CACC share (%)")
    ax.set_ylabel("vehicles through the stop bar in 60 s (median)")
    ax.legend(fontsize=7)
    ax.set_title("queue discharge")
    # events by kind and cause, per share
    events = read_csv(os.path.join(results, "platoon_events.csv"))
    kinds = sorted({(e["event"], e["cause"]) for e in events})
    shares = sorted({num(e["share"]) for e in events})
    ax = axes[1]
    width = 0.8 / max(1, len(shares))
    for i, share in enumerate(shares):
        c = Counter((e["event"], e["cause"]) for e in events if num(e["share"]) == share)
        ax.bar([k + i * width for k in range(len(kinds))], [c[k] for k in kinds], width, label=f"{share:g} %")
    ax.set_xticks([k + 0.4 - width / 2 for k in range(len(kinds))])
    ax.set_xticklabels([f"{a}\n{b}" if b else a for a, b in kinds], fontsize=7)
    ax.set_ylabel("events in the run")
    ax.legend(fontsize=7)
    ax.set_title("arterial: platoon events")
    # sizes over time (drawn as `platoonsim plot` draws them)
    platoon_sizes(axes[2], read_csv(os.path.join(results, "arterial_platoon_sizes.csv")),
                  "arterial at 50 % CACC: platoons by size")
    save(fig, results, "fig10_platoons")


if __name__ == "__main__":
    main(draw)
