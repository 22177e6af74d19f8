#!/usr/bin/env python3
"""One vehicle's speed and gap over its trip, stepped from Python and plotted (docs/python.md).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/speed_and_gap.py \
        tests/data/networks/junction.toml --vehicle 10 --png out/speed_gap.png

The vehicle is named by its id (a SUMO file's id, or the trip index of a scenario file's
generated trips). Writes the PNG and prints one line per 10 s of its trip."""
from __future__ import annotations

import argparse
import math
from typing import Dict, List

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import platoonsim  # noqa: E402


def record(scenario: str, vehicle: str, **options) -> Dict[str, List[float]]:
    """Steps the scenario until the vehicle has entered and left; its time, speed and gap per step."""
    series: Dict[str, List[float]] = {"t": [], "speed": [], "gap": []}
    with platoonsim.Simulation(scenario, **options) as sim:
        entered = False
        while not sim.done:
            sim.step()
            try:
                v = sim.vehicle(vehicle)
            except platoonsim.InputError:  # not inserted yet
                continue
            if not v["active"]:
                if entered:
                    break
                continue
            entered = True
            series["t"].append(sim.time)
            series["speed"].append(v["speed"])
            series["gap"].append(v["gap"])
    if not series["t"]:
        raise SystemExit(f"vehicle '{vehicle}' never entered the network")
    return series


def plot(series: Dict[str, List[float]], vehicle: str, png: str) -> None:
    fig, (ax_v, ax_g) = plt.subplots(2, 1, sharex=True, figsize=(8, 5))
    ax_v.plot(series["t"], series["speed"])
    ax_v.set_ylabel("speed (m/s)")
    # no leader within the look-ahead: no gap to draw
    ax_g.plot(series["t"], [g if math.isfinite(g) else float("nan") for g in series["gap"]])
    ax_g.set_ylabel("gap to leader (m)")
    ax_g.set_xlabel("t (s)")
    fig.suptitle(f"vehicle {vehicle}")
    fig.tight_layout()
    fig.savefig(png, dpi=100)
    plt.close(fig)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("scenario")
    p.add_argument("--vehicle", default="0")
    p.add_argument("--png", default="speed_gap.png")
    a = p.parse_args()
    series = record(a.scenario, a.vehicle)
    plot(series, a.vehicle, a.png)
    every = max(1, round(10.0 / (series["t"][1] - series["t"][0]))) if len(series["t"]) > 1 else 1
    for k in range(0, len(series["t"]), every):
        print(f"t {series['t'][k]:7.1f} s  speed {series['speed'][k]:5.2f} m/s  gap {series['gap'][k]:7.1f} m")
    print(f"wrote {a.png}")


if __name__ == "__main__":
    main()
