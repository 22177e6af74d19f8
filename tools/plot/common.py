"""Shared helpers for the figure scripts: read platoonsim's CSV files, save PNG + SVG.

Every figure is drawn from the CSV files under a results directory alone
(plots read only CSV).
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

plt.rcParams.update({"figure.dpi": 110, "font.size": 9, "axes.grid": True, "grid.alpha": 0.3})


def read_csv(path):
    """Rows of a CSV file as dicts of strings."""
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(value):
    """A CSV field as float (empty = NaN)."""
    return float(value) if value != "" else float("nan")


def runs_matching(results, sweep, **want):
    """Run indices of sweep `sweep` whose parameters equal `want` (text comparison)."""
    rows = read_csv(os.path.join(results, sweep, "runs.csv"))
    out = []
    for r in rows:
        if all(_same(r[k], v) for k, v in want.items()):
            out.append(int(r["run"]))
    return out


def _same(field, value):
    try:
        return float(field) == float(value)
    except ValueError:
        return field == str(value)


def run_file(results, sweep, run, name):
    """Rows of a per-run output file, e.g. detector.csv of run 3."""
    return read_csv(os.path.join(results, sweep, "runs", "%06d.%s" % (run, name)))


def column(rows, key):
    return [num(r[key]) for r in rows]


def save(fig, results, name):
    """Write figures/<name>.png and .svg."""
    folder = os.path.join(results, "figures")
    os.makedirs(folder, exist_ok=True)
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(folder, name + "." + ext))
    plt.close(fig)


DETECTOR_PANELS = [
    ("flow", "flow (veh/h)"),
    ("gap", "gap to leader (m)"),
    ("speed", "speed (m/s)"),
    ("accel", "acceleration (m/s²)"),
]


def detector_panels(axes, series, flow_lines=()):
    """Four stop-bar panels (flow, gap, speed, acceleration against crossing time);
    `series` is a list of (label, detector rows, style dict)."""
    for ax, (key, label) in zip(axes.flat, DETECTOR_PANELS):
        for name, rows, style in series:
            ax.plot(column(rows, "t"), column(rows, key), label=name, **style)
        ax.set_xlabel("time of crossing (s)")
        ax.set_ylabel(label)
        if key == "flow":
            for level in flow_lines:
                ax.axhline(level, color="red", lw=0.8)
    axes.flat[0].legend(fontsize=7)


def main(draw):
    """Entry point of a figure script: python3 fig_x.py RESULTS_DIR."""
    if len(sys.argv) != 2:
        sys.exit("usage: %s RESULTS_DIR" % sys.argv[0])
    draw(sys.argv[1])
