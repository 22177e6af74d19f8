"""Time-space diagram of the arterial's west-to-east direction at 50 % CACC, with the through
signal state at every stop line, from RESULTS/arterial_timespace.csv and
RESULTS/arterial_timespace_signals.csv (drawn by run_figures.timespace, as `platoonsim plot`)."""
import os

from common import main, plt, save
from run_figures import record_from_csv, timespace


def draw(results):
    traj, sig = record_from_csv(os.path.join(results, "arterial_timespace.csv"),
                                os.path.join(results, "arterial_timespace_signals.csv"))
    fig, ax = plt.subplots(figsize=(11, 6))
    timespace(ax, traj, sig, "West-to-east trajectories at 50 % CACC and the through signals")
    ax.set_ylabel("position west to east (km)")
    save(fig, results, "fig9_timespace")


if __name__ == "__main__":
    main(draw)
