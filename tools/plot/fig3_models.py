"""Paper Fig. 3: stop-bar detector measurements per car-following model, free road.
Reads models/runs.csv and models/runs/*.detector.csv."""
from common import detector_panels, main, plt, read_csv, run_file, save
import os


def draw(results):
    rows = read_csv(os.path.join(results, "models", "runs.csv"))
    series = []
    for r in rows:
        det = run_file(results, "models", int(r["run"]), "detector.csv")
        series.append((r["model"], det, {"marker": ".", "lw": 0.6, "ms": 4}))
    fig, axes = plt.subplots(2, 2, figsize=(9, 6.5))
    detector_panels(axes, series, flow_lines=(1440,))
    fig.suptitle("Stop-bar detector, free road, all ordinary vehicles (a_max 1.5 m/s²)")
    save(fig, results, "fig3_models")


if __name__ == "__main__":
    main(draw)
